// rtf/tangent2.hpp: Twist2<F>, the tangent of the rigid motions of a frame in the plane (se(2),
// ordered (rho_x, rho_y, omega)); the plane's counterpart of Twist. SO(2)'s tangent is the
// angle itself, a scalar.
#pragma once

#include <Eigen/Core>

#include <string_view>

#include "rtf/detail/tangent_base.hpp"
#include "rtf/frame.hpp"
#include "rtf/point.hpp"

namespace rtf {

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
