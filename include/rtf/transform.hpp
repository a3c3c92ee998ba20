// rtf/transform.hpp: Transform<To, From>, a rigid motion (element of SE(3)), p_To = R p_From + d,
// with exp and log along the screw.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string_view>

#include "rtf/detail/so3.hpp"
#include "rtf/detail/tangent_base.hpp"
#include "rtf/detail/transform_base.hpp"
#include "rtf/frame.hpp"
#include "rtf/point.hpp"
#include "rtf/rotation.hpp"
#include "rtf/tangent.hpp"

namespace rtf {

/// A rigid motion, element of SE(3) = R^3 x SO(3), mapping coordinates in `From` to
/// coordinates in `To`: p_To = R p_From + d, the homogeneous transformation
/// H_From^To = [R d; 0 1] (Spong, Hutchinson & Vidyasagar, Robot Modeling and Control,
/// 2.7). Equally, the pose of frame From in To: rotation() holds From's axes in To (the
/// n, s, a of Spong et al.) and translation() the position of From's origin in To.
///
/// Stored as a Rotation and a translation Vector, nothing else: sizeof is 12 scalars.
/// Composition follows the frames, `Transform<A, B> * Transform<B, C> -> Transform<A, C>`,
/// so a motion about the current (body) frame, Transform<Body, Body>, can only be
/// post-multiplied onto a pose Transform<World, Body>, and one about the fixed frame,
/// Transform<World, World>, only pre-multiplied (rtf/detail/transform_base.hpp holds what
/// Transform shares with Transform2).
template <class To, class From, class Scalar>
class Transform : public detail::TransformBase<To, From, Scalar, 3> {
  using Base = detail::TransformBase<To, From, Scalar, 3>;

 public:
  using typename Base::rotation_type;
  using typename Base::translation_type;
  using isometry_type = Eigen::Transform<Scalar, 3, Eigen::Isometry>;
  /// Exponential coordinates are ordered (rho, omega): translational part first.
  using twist_type = Eigen::Matrix<Scalar, 6, 1>;
  static constexpr std::string_view kind_name = "Transform";
  /// The tangent of frame F of this group (a twist of F): for X<To, From>, tangent_type<From>
  /// perturbs it on the right, tangent_type<To> on the left.
  template <class F>
  using tangent_type = Twist<F, Scalar>;

  /// The identity.
  Transform() = default;
  /// Rotation R followed by translation d (in To): p_To = R p_From + d.
  Transform(const rotation_type& rotation, const translation_type& translation) : Base(rotation, translation) {}
  /// Unvalidated construction for rtf's own operations (see detail::trusted_t).
  Transform(detail::trusted_t, const typename Base::rotation_matrix_type& r,
            const typename Base::translation_vector_type& d) noexcept
      : Base(detail::trusted, r, d) {}
  template <class Translation>
  RTF_ALWAYS_INLINE Transform(detail::trusted_t, const detail::RotationFactors<Scalar, 3>& f,
                              const Translation& t) noexcept
      : Base(detail::trusted, f, t) {}
  Transform(detail::trusted_t, const detail::RigidParts<Scalar, 3>& parts) noexcept : Base(detail::trusted, parts) {}
  /// A pure rotation (d = 0).
  explicit Transform(const rotation_type& rotation) : Base(rotation, translation_type()) {}
  /// From a 4x4 homogeneous matrix, checked like `from_matrix` (throws rtf::InvalidArgument).
  template <class Derived>
  explicit Transform(const Eigen::MatrixBase<Derived>& h) : Transform(Base::from_matrix(h)) {}
  /// From an Eigen isometry, checked like `from_matrix`: Eigen's Isometry type does not
  /// guarantee that its linear part is a rotation.
  explicit Transform(const isometry_type& isometry) : Transform(Base::from_matrix(isometry.matrix())) {}
  /// Transforms of other frames or scalars never convert implicitly; this overload exists
  /// to say why (use inverse(), relabel<>() or cast<>()).
  template <class OtherTo, class OtherFrom, class OtherScalar>
  Transform(const Transform<OtherTo, OtherFrom, OtherScalar>& other) : Base(other) {}

  /// exp of se(3) for a motion of frame F (Transform<F, F>): for the twist (rho, omega),
  /// R = exp(omega) and d = J_l(omega) rho with J_l the left Jacobian of SO(3) (Taylor series
  /// near 0): the screw motion, rotation by |omega| about the axis omega with translation
  /// (Barfoot, State Estimation for Robotics, 7.1.3). Unchecked, for optimizers: NaN or Inf
  /// components propagate as NaN. Transform<A, B>::exp with A != B, or of a twist of another
  /// frame, does not compile. Same as rtf::exp(xi).
  template <class F>
  static Transform exp(const Twist<F, Scalar>& xi) {
    if constexpr (detail::exp_must_give_motion_of_its_frame<To, From, F>::value) {
      return from_exp_coordinates(xi.eigen());
    } else {
      return Transform();
    }
  }
  /// log of se(3) for a motion Transform<F, F>: the twist (rho, omega) of F with omega =
  /// log(R) (|omega| in [0, pi], exact near 0 and pi) and rho = J_l(omega)^-1 d. Same as
  /// rtf::log(T). A pose between two frames has no twist of either (see to_exp_coordinates).
  // (A template, so that an explicit instantiation of a pose's class leaves it out.)
  template <int Deferred = 0>
  Twist<To, Scalar> log() const {
    if constexpr (detail::log_needs_a_motion<To, From>::value) {
      return Twist<To, Scalar>(to_exp_coordinates());
    } else {
      return {};
    }
  }

  /// The transform exp(xi) for frame-free exponential coordinates xi = (rho, omega), the
  /// formula of exp, unchecked. For a pose T_ab = exp(xi), Ad(T_ab) xi = xi: the coordinates
  /// are the same read in A or in B, and they perturb nothing, which is why they carry no
  /// frame. For a motion of a frame, exp(Twist<F>).
  template <class Derived>
  static Transform from_exp_coordinates(const Eigen::MatrixBase<Derived>& coordinates) {
    static_assert(Derived::SizeAtCompileTime == 6, "rtf: exponential coordinates of SE(3) are a 6-vector (rho, omega)");
    const twist_type xi = coordinates;
    const Eigen::Matrix<Scalar, 3, 1> rho = xi.template head<3>();
    const Eigen::Matrix<Scalar, 3, 1> omega = xi.template tail<3>();
    return Transform(detail::trusted, detail::so3_exp(omega),
                     Eigen::Matrix<Scalar, 3, 1>(detail::so3_left_jacobian(omega) * rho));
  }
  /// The frame-free exponential coordinates (rho, omega) of this transform: the formula of
  /// log, for a pose between two frames (see from_exp_coordinates).
  twist_type to_exp_coordinates() const {
    const Eigen::Matrix<Scalar, 3, 1> omega = detail::so3_log(this->rotation().matrix());
    return twist_type(detail::stacked(detail::so3_left_jacobian_inverse(omega) * this->translation().eigen(), omega));
  }

  /// The adjoint matrix of SE(3) in the (rho, omega) order, Ad(T) = [[R, [d]x R], [0, R]]:
  /// T exp(xi) T^-1 = exp(Ad(T) xi), the twist xi of From carried into To (what
  /// T * Twist<From> computes; Barfoot, State Estimation for Robotics, 7.1.4).
  Eigen::Matrix<Scalar, 6, 6> adjoint() const {
    const Eigen::Matrix<Scalar, 3, 3>& r = this->rotation().matrix();
    Eigen::Matrix<Scalar, 6, 6> m = Eigen::Matrix<Scalar, 6, 6>::Zero();
    m.template topLeftCorner<3, 3>() = r;
    m.template topRightCorner<3, 3>() = detail::skew(this->translation().eigen()) * r;
    m.template bottomRightCorner<3, 3>() = r;
    return m;
  }

  /// The top 3x4 block [R d].
  Eigen::Matrix<Scalar, 3, 4> matrix3x4() const {
    Eigen::Matrix<Scalar, 3, 4> m;
    m << this->rotation().matrix(), this->translation().eigen();
    return m;
  }

  /// From's axes written in To: the n, s, a columns of H.
  Vector<To, Scalar> x_axis() const { return this->rotation().x_axis(); }
  Vector<To, Scalar> y_axis() const { return this->rotation().y_axis(); }
  Vector<To, Scalar> z_axis() const { return this->rotation().z_axis(); }

  /// Eigen's isometry with the same matrix.
  explicit operator isometry_type() const { return to_isometry(); }
  isometry_type to_isometry() const {
    isometry_type iso = isometry_type::Identity();
    iso.linear() = this->rotation().matrix();
    iso.translation() = this->translation().eigen();
    return iso;
  }
};

/// The adjoint action: T_ab * xi_b is the Twist<A> of xi_b, (R rho + d x R omega, R omega)
/// = Ad(T) xi, so that T_ab exp(xi_b) = exp(T_ab * xi_b) T_ab: a right (body) perturbation
/// turned into a left (spatial) one. Any other frame stops at adjoint_must_accept.
template <class A, class B, class S, class F>
Twist<A, S> operator*(const Transform<A, B, S>& t, const Twist<F, S>& xi) {
  if constexpr (detail::adjoint_must_accept<B, F>::value) {
    const Eigen::Matrix<S, 3, 3>& r = t.rotation().matrix();
    const Eigen::Matrix<S, 3, 1> omega = r * xi.eigen().template tail<3>();
    const Eigen::Matrix<S, 3, 1> rho = r * xi.eigen().template head<3>() + t.translation().eigen().cross(omega);
    return Twist<A, S>(detail::stacked(rho, omega));
  } else {
    return {};
  }
}

/// exp of se(3): the motion Transform<F, F> of a twist of F (Transform::exp).
template <class F, class S>
Transform<F, F, S> exp(const Twist<F, S>& xi) {
  return Transform<F, F, S>::exp(xi);
}
/// log of SE(3): the twist of F of a motion Transform<F, F> (Transform::log).
template <class F, class S>
Twist<F, S> log(const Transform<F, F, S>& t) {
  return t.log();
}

/// Frame-free aliases, all on rtf::DefaultFrame.
using Transform3d = Transform<DefaultFrame, DefaultFrame, double>;
using Transform3f = Transform<DefaultFrame, DefaultFrame, float>;

}  // namespace rtf
