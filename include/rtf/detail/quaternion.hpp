// rtf/detail/quaternion.hpp: unit quaternions (Hamilton) to and from rotation matrices, stable
// in all four branches.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>

#include "rtf/detail/attributes.hpp"

namespace rtf::detail {

/// The rotation matrix of the quaternion q = w + x i + y j + z k (Hamilton convention, as
/// Eigen: v' = q v q* / |q|^2), given s = 2 / |q|^2: R = I + s (w [v]x + [v]x^2) with
/// v = (x, y, z) (Barfoot, State Estimation for Robotics, 6.2.4). A caller that has |q|^2
/// close to 1 passes s without normalizing q first.
template <class Scalar>
RTF_ALWAYS_INLINE Eigen::Matrix<Scalar, 3, 3> matrix_from_quaternion(const Eigen::Quaternion<Scalar>& q,
                                                                     const Scalar s) {
  const Scalar w = q.w(), x = q.x(), y = q.y(), z = q.z();
  const Scalar one(1);
  // Entry by entry: g++ -O2 calls Eigen's comma initializer out of line.
  Eigen::Matrix<Scalar, 3, 3> m;
  m(0, 0) = one - s * (y * y + z * z);
  m(0, 1) = s * (x * y - w * z);
  m(0, 2) = s * (x * z + w * y);
  m(1, 0) = s * (x * y + w * z);
  m(1, 1) = one - s * (x * x + z * z);
  m(1, 2) = s * (y * z - w * x);
  m(2, 0) = s * (x * z - w * y);
  m(2, 1) = s * (y * z + w * x);
  m(2, 2) = one - s * (x * x + y * y);
  return m;
}

/// The rotation matrix of the unit quaternion q. The caller normalizes q.
template <class Scalar>
RTF_ALWAYS_INLINE Eigen::Matrix<Scalar, 3, 3> matrix_from_unit_quaternion(const Eigen::Quaternion<Scalar>& q) {
  return matrix_from_quaternion(q, Scalar(2));
}

/// The unit quaternion of a rotation matrix in scipy's canonical form: w >= 0, and at w = 0
/// (a half turn) the first non-zero of (x, y, z) positive.
///
/// Shepperd's method (J. Guidance and Control 1(3), 1978): of 4w^2 = 1 + tr R,
/// 4x^2 = 1 + 2 R00 - tr R, 4y^2 = 1 + 2 R11 - tr R, 4z^2 = 1 + 2 R22 - tr R, take the
/// largest (so the square root is of a number >= 1 and the division below is by a
/// number >= 1/2), and get the other three from the off-diagonal sums and differences.
/// Ties (e.g. the 120 degree axis permutation, tr R = R00 = R11 = R22 = 0) are broken
/// towards the trace; any tied branch is exact.
template <class Scalar>
Eigen::Quaternion<Scalar> quaternion_from_matrix(const Eigen::Matrix<Scalar, 3, 3>& r) {
  using std::sqrt;
  const Scalar trace = r.trace();
  const Scalar quarter(0.25), one(1), two(2);
  Scalar w, x, y, z;
  if (trace >= r(0, 0) && trace >= r(1, 1) && trace >= r(2, 2)) {
    const Scalar s = two * sqrt(one + trace);  // 4w
    w = quarter * s;
    x = (r(2, 1) - r(1, 2)) / s;
    y = (r(0, 2) - r(2, 0)) / s;
    z = (r(1, 0) - r(0, 1)) / s;
  } else if (r(0, 0) >= r(1, 1) && r(0, 0) >= r(2, 2)) {
    const Scalar s = two * sqrt(one + two * r(0, 0) - trace);  // 4x
    x = quarter * s;
    w = (r(2, 1) - r(1, 2)) / s;
    y = (r(0, 1) + r(1, 0)) / s;
    z = (r(0, 2) + r(2, 0)) / s;
  } else if (r(1, 1) >= r(2, 2)) {
    const Scalar s = two * sqrt(one + two * r(1, 1) - trace);  // 4y
    y = quarter * s;
    w = (r(0, 2) - r(2, 0)) / s;
    x = (r(0, 1) + r(1, 0)) / s;
    z = (r(1, 2) + r(2, 1)) / s;
  } else {
    const Scalar s = two * sqrt(one + two * r(2, 2) - trace);  // 4z
    z = quarter * s;
    w = (r(1, 0) - r(0, 1)) / s;
    x = (r(0, 2) + r(2, 0)) / s;
    y = (r(1, 2) + r(2, 1)) / s;
  }
  Eigen::Quaternion<Scalar> q(w, x, y, z);
  bool flip = w < Scalar(0);
  if (!(w != Scalar(0))) flip = x != Scalar(0) ? x < Scalar(0) : y != Scalar(0) ? y < Scalar(0) : z < Scalar(0);
  // For R in SO(3) to rounding, |q| = 1 to rounding: no renormalization is needed.
  if (flip) q.coeffs() = -q.coeffs();
  return q;
}

}  // namespace rtf::detail
