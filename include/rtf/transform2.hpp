// rtf/transform2.hpp: Transform2<To, From>, a rigid motion of the plane (element of SE(2)),
// p_To = R p_From + d; the plane's counterpart of Transform.
#pragma once

#include <Eigen/Core>

#include <string_view>

#include "rtf/detail/so2.hpp"
#include "rtf/detail/transform_base.hpp"
#include "rtf/frame.hpp"
#include "rtf/point.hpp"
#include "rtf/rotation2.hpp"
#include "rtf/tangent2.hpp"

namespace rtf {

/// A rigid motion of the plane, element of SE(2): p_To = R p_From + d, the homogeneous
/// 3x3 matrix [R d; 0 0 1]. Equally the pose of frame From in the plane of To. Stored as
/// a Rotation2 and a Vector2 (6 scalars). Composition follows the frames exactly as for
/// Transform (rtf/detail/transform_base.hpp holds what the two share).
template <class To, class From, class Scalar>
class Transform2 : public detail::TransformBase<To, From, Scalar, 2> {
  using Base = detail::TransformBase<To, From, Scalar, 2>;

 public:
  using typename Base::rotation_type;
  using typename Base::translation_type;
  static constexpr std::string_view kind_name = "Transform2";
  /// The tangent of frame F of this group (a twist of F): for X<To, From>, tangent_type<From>
  /// perturbs it on the right, tangent_type<To> on the left.
  template <class F>
  using tangent_type = Twist2<F, Scalar>;

  /// The identity.
  Transform2() = default;
  /// Rotation R followed by translation d (in To).
  Transform2(const rotation_type& rotation, const translation_type& translation) : Base(rotation, translation) {}
  /// Unvalidated construction for rtf's own operations (see detail::trusted_t).
  Transform2(detail::trusted_t, const typename Base::rotation_matrix_type& r,
             const typename Base::translation_vector_type& d) noexcept
      : Base(detail::trusted, r, d) {}
  template <class Translation>
  RTF_ALWAYS_INLINE Transform2(detail::trusted_t, const detail::RotationFactors<Scalar, 2>& f,
                               const Translation& t) noexcept
      : Base(detail::trusted, f, t) {}
  Transform2(detail::trusted_t, const detail::RigidParts<Scalar, 2>& parts) noexcept : Base(detail::trusted, parts) {}
  /// A pure rotation (d = 0).
  explicit Transform2(const rotation_type& rotation) : Base(rotation, translation_type()) {}
  /// From a 3x3 homogeneous matrix, checked like from_matrix (throws rtf::InvalidArgument).
  template <class Derived>
  explicit Transform2(const Eigen::MatrixBase<Derived>& h) : Transform2(Base::from_matrix(h)) {}
  /// Transforms of other frames or scalars never convert implicitly; this overload exists
  /// to say why (use inverse(), relabel<>() or cast<>()).
  template <class OtherTo, class OtherFrom, class OtherScalar>
  Transform2(const Transform2<OtherTo, OtherFrom, OtherScalar>& other) : Base(other) {}

  /// exp of se(2) for a motion of frame F (Transform2<F, F>): for the twist (rho, omega),
  /// the rotation by omega and the translation V(omega) rho, V = [[a, -b], [b, a]] with
  /// a = sin(omega) / omega, b = (1 - cos omega) / omega (Sola, Deray & Atchuthan, A micro Lie
  /// theory, the SE(2) appendix; Taylor series near 0). Unchecked: NaN propagates. Transform2<A, B>::exp
  /// with A != B, or of a twist of another frame, does not compile. Same as rtf::exp(xi).
  template <class F>
  static Transform2 exp(const Twist2<F, Scalar>& xi) {
    if constexpr (detail::exp_must_give_motion_of_its_frame<To, From, F>::value) {
      return from_exp_coordinates(xi.eigen());
    } else {
      return Transform2();
    }
  }
  /// log of se(2) for a motion Transform2<F, F>: the twist (rho, omega) of F with omega the
  /// angle in (-pi, pi] and rho = V(omega)^-1 d. Same as rtf::log(T).
  // (A template, so that an explicit instantiation of a pose's class leaves it out.)
  template <int Deferred = 0>
  Twist2<To, Scalar> log() const {
    if constexpr (detail::log_needs_a_motion<To, From>::value) {
      return Twist2<To, Scalar>(to_exp_coordinates());
    } else {
      return {};
    }
  }

  /// The adjoint matrix of SE(2) in the (rho, omega) order, Ad(T) = [[R, (d_y, -d_x)^T],
  /// [0, 0, 1]]: T exp(xi) T^-1 = exp(Ad(T) xi) (what T * Twist2<From> computes).
  Eigen::Matrix<Scalar, 3, 3> adjoint() const {
    Eigen::Matrix<Scalar, 3, 3> m = Eigen::Matrix<Scalar, 3, 3>::Zero();
    m.template topLeftCorner<2, 2>() = this->rotation().matrix();
    m(0, 2) = this->translation().eigen().y();
    m(1, 2) = -this->translation().eigen().x();
    m(2, 2) = Scalar(1);
    return m;
  }

  /// The transform exp(xi) for frame-free exponential coordinates xi = (rho_x, rho_y,
  /// omega), unchecked (see Transform::from_exp_coordinates for why they carry no frame).
  template <class Derived>
  static Transform2 from_exp_coordinates(const Eigen::MatrixBase<Derived>& coordinates) {
    static_assert(Derived::SizeAtCompileTime == 3,
                  "rtf: exponential coordinates of SE(2) are a 3-vector (rho_x, rho_y, omega)");
    const Eigen::Matrix<Scalar, 3, 1> xi = coordinates;
    const Eigen::Matrix<Scalar, 2, 1> ab = detail::se2_v_coefficients(xi.z());
    return Transform2(
        detail::trusted, detail::so2_exp(xi.z()),
        Eigen::Matrix<Scalar, 2, 1>(ab.x() * xi.x() - ab.y() * xi.y(), ab.y() * xi.x() + ab.x() * xi.y()));
  }
  /// The frame-free exponential coordinates (rho_x, rho_y, omega) of this transform.
  Eigen::Matrix<Scalar, 3, 1> to_exp_coordinates() const {
    const Scalar omega = detail::so2_log(this->rotation().matrix());
    const Scalar h = detail::se2_v_inverse_diagonal(omega);
    const Scalar half = omega / Scalar(2);
    const Eigen::Matrix<Scalar, 2, 1>& d = this->translation().eigen();
    return {h * d.x() + half * d.y(), -half * d.x() + h * d.y(), omega};
  }
};

/// The adjoint action: T_ab * xi_b is the Twist2<A> of xi_b, (R rho + omega (d_y, -d_x),
/// omega) = Ad(T) xi, so that T_ab exp(xi_b) = exp(T_ab * xi_b) T_ab.
template <class A, class B, class S, class F>
Twist2<A, S> operator*(const Transform2<A, B, S>& t, const Twist2<F, S>& xi) {
  if constexpr (detail::adjoint_must_accept<B, F>::value) {
    const Eigen::Matrix<S, 2, 1> rho = t.rotation().matrix() * xi.eigen().template head<2>();
    const Eigen::Matrix<S, 2, 1>& d = t.translation().eigen();
    const S omega = xi.omega();
    return Twist2<A, S>(typename Twist2<A, S>::eigen_type(rho.x() + omega * d.y(), rho.y() - omega * d.x(), omega));
  } else {
    return {};
  }
}

/// exp of se(2): the motion Transform2<F, F> of a twist of F (Transform2::exp).
template <class F, class S>
Transform2<F, F, S> exp(const Twist2<F, S>& xi) {
  return Transform2<F, F, S>::exp(xi);
}
/// log of SE(2): the twist of F of a motion Transform2<F, F> (Transform2::log).
template <class F, class S>
Twist2<F, S> log(const Transform2<F, F, S>& t) {
  return t.log();
}

/// Frame-free aliases, on rtf::DefaultFrame.
using Transform2d = Transform2<DefaultFrame, DefaultFrame, double>;
using Transform2f = Transform2<DefaultFrame, DefaultFrame, float>;

}  // namespace rtf
