// rtf/motion.hpp: the basic motions (rotations about axes and lines, translations), each
// an endomorphism Rotation<F, F> or Transform<F, F> of the frame F it is expressed in.
#pragma once

#include <Eigen/Core>

#include <type_traits>

#include "rtf/detail/so3.hpp"
#include "rtf/frame.hpp"
#include "rtf/point.hpp"
#include "rtf/rotation.hpp"
#include "rtf/rotation2.hpp"
#include "rtf/transform.hpp"
#include "rtf/transform2.hpp"

namespace rtf {

// A motion expressed in frame F maps F to itself. Pre-multiplied onto a pose
// Transform<F, Body> it acts about the fixed axes of F; post-multiplied onto a pose
// Transform<World, F> it acts about the current axes of F. Written without a frame
// (`rot_x(a)`), a motion carries rtf::DefaultFrame, for compose(current(...), fixed(...)).
//
// The axis rotations below take any angle and never throw: a NaN or Inf angle gives a
// NaN matrix (documented propagation, as std::cos does). rot() and rot_about_line()
// validate their axis and angle and throw rtf::InvalidArgument.

namespace detail {
template <class Scalar>
constexpr void check_angle_type() {
  static_assert(!std::is_integral_v<Scalar>,
                "rtf: an angle must be a floating-point (or autodiff) scalar; write 1.0, not 1");
}

}  // namespace detail

/// Rotation by `angle` (radians) about the x axis of F: [[1,0,0],[0,c,-s],[0,s,c]].
template <class F = DefaultFrame, class Scalar>
Rotation<F, F, Scalar> rot_x(Scalar angle) {
  detail::check_angle_type<Scalar>();
  return Rotation<F, F, Scalar>(detail::trusted, detail::axis_rotation(0, angle));
}

/// Rotation by `angle` about the y axis of F: [[c,0,s],[0,1,0],[-s,0,c]]
/// (z' = z c - x s, x' = z s + x c; Spong et al., 2.2.2).
template <class F = DefaultFrame, class Scalar>
Rotation<F, F, Scalar> rot_y(Scalar angle) {
  detail::check_angle_type<Scalar>();
  return Rotation<F, F, Scalar>(detail::trusted, detail::axis_rotation(1, angle));
}

/// Rotation by `angle` about the z axis of F: [[c,-s,0],[s,c,0],[0,0,1]].
template <class F = DefaultFrame, class Scalar>
Rotation<F, F, Scalar> rot_z(Scalar angle) {
  detail::check_angle_type<Scalar>();
  return Rotation<F, F, Scalar>(detail::trusted, detail::axis_rotation(2, angle));
}

/// Rotation by `angle` about `axis` (through the origin of F, any non-zero length;
/// right-hand rule), by Rodrigues' formula (Rotation::from_axis_angle). Throws rtf::InvalidArgument for a zero or
/// non-finite axis, or a NaN or Inf angle.
template <class F, class Scalar>
Rotation<F, F, Scalar> rot(const Vector<F, Scalar>& axis, typename Vector<F, Scalar>::scalar_type angle) {
  detail::check_angle_type<Scalar>();
  return Rotation<F, F, Scalar>::from_axis_angle(axis.eigen(), angle);
}
/// As above, with the axis given as Eigen coordinates in F.
template <class F = DefaultFrame, class Derived>
Rotation<F, F, typename Derived::Scalar> rot(const Eigen::MatrixBase<Derived>& axis, typename Derived::Scalar angle) {
  using Scalar = typename Derived::Scalar;
  return rot(Vector<F, Scalar>(Eigen::Matrix<Scalar, 3, 1>(axis)), angle);
}

/// Translation of F by the vector v (in F).
template <class F, class Scalar>
Transform<F, F, Scalar> trans(const Vector<F, Scalar>& v) {
  return Transform<F, F, Scalar>::from_translation(v);
}
/// Translation of the plane F by the vector v (in F): a Transform2<F, F>.
template <class F, class Scalar>
Transform2<F, F, Scalar> trans(const Vector2<F, Scalar>& v) {
  return Transform2<F, F, Scalar>::from_translation(v);
}
/// Translation of the plane F by (x, y): a Transform2<F, F>.
template <class F = DefaultFrame, class Scalar>
Transform2<F, F, Scalar> trans(Scalar x, typename Vector2<F, Scalar>::scalar_type y) {
  return trans(Vector2<F, Scalar>(x, y));
}
/// As above, with v given as Eigen coordinates in F: a 3-vector gives a Transform<F, F>,
/// a 2-vector a Transform2<F, F>.
template <class F = DefaultFrame, class Derived>
auto trans(const Eigen::MatrixBase<Derived>& v) {
  using Scalar = typename Derived::Scalar;
  static_assert(Derived::SizeAtCompileTime == 2 || Derived::SizeAtCompileTime == 3,
                "rtf: trans() takes a 2-vector (plane) or a 3-vector (space)");
  if constexpr (Derived::SizeAtCompileTime == 3) {
    return trans(Vector<F, Scalar>(Eigen::Matrix<Scalar, 3, 1>(v)));
  } else {
    return trans(Vector2<F, Scalar>(Eigen::Matrix<Scalar, 2, 1>(v)));
  }
}

/// Translation by d along the x axis of F (Spong et al.'s Trans_x,d, 2.7).
template <class F = DefaultFrame, class Scalar>
Transform<F, F, Scalar> trans_x(Scalar d) {
  return trans(Vector<F, Scalar>(d, Scalar(0), Scalar(0)));
}
/// Translation by d along the y axis of F.
template <class F = DefaultFrame, class Scalar>
Transform<F, F, Scalar> trans_y(Scalar d) {
  return trans(Vector<F, Scalar>(Scalar(0), d, Scalar(0)));
}
/// Translation by d along the z axis of F.
template <class F = DefaultFrame, class Scalar>
Transform<F, F, Scalar> trans_z(Scalar d) {
  return trans(Vector<F, Scalar>(Scalar(0), Scalar(0), d));
}

/// Rotation by `angle` about the line through `point` along `direction` (right-hand rule
/// about direction): translate the line to the origin, rotate, translate back,
/// Trans(p) Rot(k, angle) Trans(-p) = [R, p - R p]. Throws rtf::InvalidArgument for a
/// zero or non-finite direction, or a NaN or Inf angle.
template <class F, class Scalar>
Transform<F, F, Scalar> rot_about_line(const Point<F, Scalar>& point, const Vector<F, Scalar>& direction,
                                       typename Vector<F, Scalar>::scalar_type angle) {
  const Rotation<F, F, Scalar> r = rot(direction, angle);
  return Transform<F, F, Scalar>(r, point - r * point);
}
/// As above, with point and direction given as Eigen coordinates in F.
template <class F = DefaultFrame, class D1, class D2>
Transform<F, F, typename D1::Scalar> rot_about_line(const Eigen::MatrixBase<D1>& point,
                                                    const Eigen::MatrixBase<D2>& direction, typename D1::Scalar angle) {
  using Scalar = typename D1::Scalar;
  return rot_about_line(Point<F, Scalar>(Eigen::Matrix<Scalar, 3, 1>(point)),
                        Vector<F, Scalar>(Eigen::Matrix<Scalar, 3, 1>(direction)), angle);
}

/// Rotation of the plane F by `angle` (radians, counter-clockwise) about its origin. Like
/// rot_x, it never throws (a NaN angle gives a NaN matrix).
template <class F = DefaultFrame, class Scalar>
Rotation2<F, F, Scalar> rot(Scalar angle) {
  detail::check_angle_type<Scalar>();
  return Rotation2<F, F, Scalar>::exp(angle);
}

/// Rotation of the plane F by `angle` about the point p: T(p) R(angle) T(-p) = [R, p - R p].
template <class F, class Scalar>
Transform2<F, F, Scalar> rot_about_point(const Point2<F, Scalar>& p, typename Point2<F, Scalar>::scalar_type angle) {
  const Rotation2<F, F, Scalar> r = rot<F>(angle);
  return Transform2<F, F, Scalar>(r, p - r * p);
}

}  // namespace rtf
