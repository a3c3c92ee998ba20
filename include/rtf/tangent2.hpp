// rtf/tangent2.hpp: the tangents of the motions of a frame in the plane: Twist2<F> (se(2),
// ordered (rho_x, rho_y, omega)), the plane's counterpart of Twist, and RotationAngle<F>
// (so(2): one angle), the plane's counterpart of RotationVector.
#pragma once

#include <Eigen/Core>

#include <string_view>

#include "rtf/detail/tangent_base.hpp"
#include "rtf/frame.hpp"
#include "rtf/point.hpp"

namespace rtf {

/// A rotation angle of frame F: an element of so(2), one coordinate, the counter-clockwise
/// angle in radians. exp of it is a motion Rotation2<F, F> (rtf::exp), and it is the tangent
/// that perturbs a plane rotation R : Rotation2<A, B> as R * exp(a_b) (right) or exp(a_a) * R
/// (left). SO(2) is commutative (Ad(R) = 1), so the two perturbations are the same number; the
/// frame is kept so that a Jacobian in it chains with the other groups' (a Jacobian<Point2<A>,
/// RotationAngle<B>> is the derivative for the right side). Rotation2::exp and angle() keep the
/// plain scalar for users who need no frame. Default: zero.
template <class F, class Scalar = double>
class RotationAngle : public detail::TangentBase<RotationAngle, F, Scalar, 1> {
  using Base = detail::TangentBase<RotationAngle, F, Scalar, 1>;

 public:
  using typename Base::eigen_type;
  static constexpr std::string_view kind_name = "RotationAngle";

  /// Zero, or from an Eigen 1-vector (explicit).
  using Base::Base;
  /// From the angle (radians, counter-clockwise), which the caller asserts is of F.
  explicit RotationAngle(Scalar angle) noexcept : Base(eigen_type(angle)) {}
  /// Angles of other frames or scalars never convert implicitly; this overload exists only
  /// to say why.
  template <class OtherF, class OtherScalar>
  RotationAngle(const RotationAngle<OtherF, OtherScalar>& other) : Base(other) {}

  /// The angle (radians, counter-clockwise).
  Scalar angle() const { return this->c_.x(); }

  /// hat: the 2x2 matrix [[0, -a], [a, 0]] of so(2), whose matrix exponential is exp(a).
  Eigen::Matrix<Scalar, 2, 2> hat() const {
    Eigen::Matrix<Scalar, 2, 2> m;
    m << Scalar(0), -this->c_.x(), this->c_.x(), Scalar(0);
    return m;
  }
  /// vee, the inverse of hat: M10 (the other entries are not read), in F.
  template <class Derived>
  static RotationAngle vee(const Eigen::MatrixBase<Derived>& m) {
    static_assert(Derived::RowsAtCompileTime == 2 && Derived::ColsAtCompileTime == 2,
                  "rtf: vee of so(2) takes a 2x2 matrix");
    return RotationAngle(Scalar(m(1, 0)));
  }
  /// The adjoint ad(a) of so(2), the 1x1 zero: so(2) is commutative.
  Eigen::Matrix<Scalar, 1, 1> ad() const { return Eigen::Matrix<Scalar, 1, 1>::Zero(); }
};

/// A twist of frame F in the plane: an element of se(2), ordered (rho_x, rho_y, omega) with
/// rho a free vector of F and omega the angle (radians, counter-clockwise). exp of it is a
/// motion Transform2<F, F> (rtf::exp): rotation by omega, translation V(omega) rho. It
/// perturbs a pose on the side whose frame is F, as Twist does. Default: zero.
template <class F, class Scalar = double>
class Twist2 : public detail::TangentBase<Twist2, F, Scalar, 3> {
  using Base = detail::TangentBase<Twist2, F, Scalar, 3>;

 public:
  using typename Base::eigen_type;
  static constexpr std::string_view kind_name = "Twist2";

  /// Zero, or from the Eigen 3-vector (rho_x, rho_y, omega) (explicit), which the caller
  /// asserts is in F.
  using Base::Base;
  /// From its translational part rho (in F) and its angle omega.
  Twist2(const Vector2<F, Scalar>& rho, Scalar omega) : Base(eigen_type(rho.x(), rho.y(), omega)) {}
  /// Twists of other frames or scalars never convert implicitly; this overload exists only
  /// to say why.
  template <class OtherF, class OtherScalar>
  Twist2(const Twist2<OtherF, OtherScalar>& other) : Base(other) {}

  /// The translational part rho, a free vector of F.
  Vector2<F, Scalar> rho() const { return Vector2<F, Scalar>(this->c_.x(), this->c_.y()); }
  /// The rotational part: the angle omega.
  Scalar omega() const { return this->c_.z(); }

  /// hat: the 3x3 matrix [[0, -omega, rho_x], [omega, 0, rho_y], [0, 0, 0]] of se(2), whose
  /// matrix exponential is exp(xi).
  Eigen::Matrix<Scalar, 3, 3> hat() const {
    Eigen::Matrix<Scalar, 3, 3> m;
    m << Scalar(0), -this->c_.z(), this->c_.x(),  //
        this->c_.z(), Scalar(0), this->c_.y(),    //
        Scalar(0), Scalar(0), Scalar(0);
    return m;
  }
  /// vee, the inverse of hat: (M02, M12, M10) (the other entries are not read), in F.
  template <class Derived>
  static Twist2 vee(const Eigen::MatrixBase<Derived>& m) {
    static_assert(Derived::RowsAtCompileTime == 3 && Derived::ColsAtCompileTime == 3,
                  "rtf: vee of se(2) takes a 3x3 matrix");
    return Twist2(eigen_type(m(0, 2), m(1, 2), m(1, 0)));
  }
  /// The adjoint ad(xi) of se(2) (3x3, (rho, omega) order): [[0, -omega, rho_y],
  /// [omega, 0, -rho_x], [0, 0, 0]]; ad(xi) eta is the Lie bracket, exp(ad xi) = Ad(exp xi).
  Eigen::Matrix<Scalar, 3, 3> ad() const {
    Eigen::Matrix<Scalar, 3, 3> m;
    m << Scalar(0), -this->c_.z(), this->c_.y(),  //
        this->c_.z(), Scalar(0), -this->c_.x(),   //
        Scalar(0), Scalar(0), Scalar(0);
    return m;
  }
};

}  // namespace rtf
