// rtf/tangent.hpp: the tangents of the motions of a frame in space: Twist<F> (se(3), ordered
// (rho, omega)) and RotationVector<F> (so(3), axis times angle).
#pragma once

#include <Eigen/Core>

#include <string_view>

#include "rtf/detail/so3.hpp"
#include "rtf/detail/tangent_base.hpp"
#include "rtf/frame.hpp"
#include "rtf/point.hpp"

namespace rtf {

/// A rotation vector of frame F: an element of so(3), the axis (in F) times the angle
/// (radians, right-hand rule). exp of it is a motion Rotation<F, F> (rtf::exp), and it is
/// the tangent that perturbs a rotation on the side whose frame is F: for R : Rotation<A, B>,
/// R * exp(w_b) (right, about the current axes) takes a RotationVector<B>, exp(w_a) * R (left,
/// about the fixed axes) a RotationVector<A>. Default: zero.
template <class F, class Scalar = double>
class RotationVector : public detail::TangentBase<RotationVector, F, Scalar, 3> {
  using Base = detail::TangentBase<RotationVector, F, Scalar, 3>;

 public:
  using typename Base::eigen_type;
  static constexpr std::string_view kind_name = "RotationVector";

  /// Zero, or from the Eigen 3-vector (explicit), which the caller asserts is in F.
  using Base::Base;
  /// From a free vector of F: the axis times the angle.
  explicit RotationVector(const Vector<F, Scalar>& w) noexcept : Base(w.eigen()) {}
  /// Rotation vectors of other frames or scalars never convert implicitly; this overload
  /// exists only to say why.
  template <class OtherF, class OtherScalar>
  RotationVector(const RotationVector<OtherF, OtherScalar>& other) : Base(other) {}

  /// The same coordinates as a free vector of F (the axis times the angle).
  Vector<F, Scalar> vector() const { return Vector<F, Scalar>(this->c_); }
  /// The rotation angle |w|.
  Scalar angle() const { return this->c_.norm(); }

  /// hat: the skew matrix [w]x of so(3), [w]x v = w x v.
  Eigen::Matrix<Scalar, 3, 3> hat() const { return detail::skew(this->c_); }
  /// vee, the inverse of hat: (M21, M02, M10) of a skew matrix M (the other entries are not
  /// read), taken to be in F.
  template <class Derived>
  static RotationVector vee(const Eigen::MatrixBase<Derived>& m) {
    static_assert(Derived::RowsAtCompileTime == 3 && Derived::ColsAtCompileTime == 3,
                  "rtf: vee of so(3) takes a 3x3 skew matrix");
    return RotationVector(eigen_type(m(2, 1), m(0, 2), m(1, 0)));
  }
  /// The adjoint ad(w) of so(3): [w]x, the same matrix as hat (ad(w) v = w x v is the Lie
  /// bracket), so that exp(ad w) = Ad(exp w) = exp(w).
  Eigen::Matrix<Scalar, 3, 3> ad() const { return detail::skew(this->c_); }
};

/// A twist of frame F: an element of se(3) in exponential coordinates, ordered (rho, omega)
/// as Sophus and manif order them (translational part first). exp of it is a motion
/// Transform<F, F> (rtf::exp): the screw motion with rotation exp(omega) and translation
/// J_l(omega) rho. It perturbs a pose on the side whose frame is F: for T : Transform<A, B>,
/// T * exp(xi_b) (right, body perturbation) takes a Twist<B>, exp(xi_a) * T (left, spatial
/// perturbation) a Twist<A>; the other pairings do not compile. Default: zero.
template <class F, class Scalar = double>
class Twist : public detail::TangentBase<Twist, F, Scalar, 6> {
  using Base = detail::TangentBase<Twist, F, Scalar, 6>;

 public:
  using typename Base::eigen_type;
  static constexpr std::string_view kind_name = "Twist";

  /// Zero, or from the Eigen 6-vector (rho, omega) (explicit), which the caller asserts is in F.
  using Base::Base;
  /// From its translational part rho and its rotational part omega, both in F.
  Twist(const Vector<F, Scalar>& rho, const Vector<F, Scalar>& omega)
      : Base(detail::stacked(rho.eigen(), omega.eigen())) {}
  /// From a rotation vector of F alone (rho = 0): the same motion as a Rotation<F, F>.
  explicit Twist(const RotationVector<F, Scalar>& omega)
      : Base(detail::stacked(Eigen::Matrix<Scalar, 3, 1>::Zero(), omega.eigen())) {}
  /// Twists of other frames or scalars never convert implicitly; this overload exists only
  /// to say why.
  template <class OtherF, class OtherScalar>
  Twist(const Twist<OtherF, OtherScalar>& other) : Base(other) {}

  /// The translational part rho (the first three coordinates), a free vector of F.
  Vector<F, Scalar> rho() const { return Vector<F, Scalar>(Eigen::Matrix<Scalar, 3, 1>(this->c_.template head<3>())); }
  /// The rotational part omega (the last three coordinates), a free vector of F.
  Vector<F, Scalar> omega() const {
    return Vector<F, Scalar>(Eigen::Matrix<Scalar, 3, 1>(this->c_.template tail<3>()));
  }
  /// The rotational part as a rotation vector of F.
  RotationVector<F, Scalar> rotation_vector() const {
    return RotationVector<F, Scalar>(Eigen::Matrix<Scalar, 3, 1>(this->c_.template tail<3>()));
  }

  /// hat: the 4x4 matrix [[omega]x rho; 0 0] of se(3), whose matrix exponential is exp(xi).
  Eigen::Matrix<Scalar, 4, 4> hat() const {
    Eigen::Matrix<Scalar, 4, 4> m = Eigen::Matrix<Scalar, 4, 4>::Zero();
    m.template topLeftCorner<3, 3>() = detail::skew(Eigen::Matrix<Scalar, 3, 1>(this->c_.template tail<3>()));
    m.template topRightCorner<3, 1>() = this->c_.template head<3>();
    return m;
  }
  /// vee, the inverse of hat: rho from the last column, omega from the skew block (its
  /// entries 21, 02, 10; the others are not read), taken to be in F.
  template <class Derived>
  static Twist vee(const Eigen::MatrixBase<Derived>& m) {
    static_assert(Derived::RowsAtCompileTime == 4 && Derived::ColsAtCompileTime == 4,
                  "rtf: vee of se(3) takes a 4x4 matrix");
    eigen_type xi;
    xi << m(0, 3), m(1, 3), m(2, 3), m(2, 1), m(0, 2), m(1, 0);
    return Twist(xi);
  }
  /// The adjoint ad(xi) = [[omega]x, [rho]x; 0, [omega]x] of se(3) (6x6, (rho, omega) order):
  /// ad(xi) eta is the Lie bracket [xi, eta], and exp(ad xi) = Ad(exp xi) (Barfoot, State
  /// Estimation for Robotics, 7.1.4).
  Eigen::Matrix<Scalar, 6, 6> ad() const {
    const Eigen::Matrix<Scalar, 3, 3> w = detail::skew(Eigen::Matrix<Scalar, 3, 1>(this->c_.template tail<3>()));
    Eigen::Matrix<Scalar, 6, 6> m = Eigen::Matrix<Scalar, 6, 6>::Zero();
    m.template topLeftCorner<3, 3>() = w;
    m.template topRightCorner<3, 3>() = detail::skew(Eigen::Matrix<Scalar, 3, 1>(this->c_.template head<3>()));
    m.template bottomRightCorner<3, 3>() = w;
    return m;
  }
};

}  // namespace rtf
