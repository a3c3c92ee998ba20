// examples/lecture_formulas.hpp: the lecture's closed-form inverse solutions for
// Euler z-y-z and roll-pitch-yaw angles, formula by formula, for checking and teaching.
#pragma once

#include <Eigen/Core>

#include <cmath>

namespace rtf::lecture {

// These transcribe the lecture's "Euler Angles Representation" and "Yaw-Pitch-Roll
// Representation" slides literally. They are exact away from the singularities and are
// what Rotation::to_euler<euler_zyz>() and to_euler<rpy>() are tested against; to_euler
// itself is the robust general method (it stays exact near gimbal lock, where these
// lose digits). r_ij below is r(i-1, j-1).

/// Lecture z-y-z angles (phi, theta, psi), R = Rz(phi) Ry(theta) Rz(psi).
template <class Scalar>
struct ZyzAngles {
  Scalar phi, theta, psi;
};

/// The two branches for r13, r23 not both 0:
/// first (sin theta > 0): phi = atan2(r23, r13), theta = atan2(sqrt(r13^2 + r23^2), r33),
///                        psi = atan2(r32, -r31);
/// second (sin theta < 0): phi = atan2(-r23, -r13), theta = atan2(-sqrt(r13^2 + r23^2), r33),
///                         psi = atan2(-r32, r31).
template <class Scalar>
struct ZyzBranches {
  ZyzAngles<Scalar> positive_sin_theta;
  ZyzAngles<Scalar> negative_sin_theta;
};

template <class Derived>
ZyzBranches<typename Derived::Scalar> zyz_inverse(const Eigen::MatrixBase<Derived>& r) {
  using std::atan2;
  using std::sqrt;
  const auto r13 = r(0, 2), r23 = r(1, 2), r31 = r(2, 0), r32 = r(2, 1), r33 = r(2, 2);
  const auto root = sqrt(r13 * r13 + r23 * r23);
  return {{atan2(r23, r13), atan2(root, r33), atan2(r32, -r31)},
          {atan2(-r23, -r13), atan2(-root, r33), atan2(-r32, r31)}};
}

/// theta = 0 (r33 = +1): only phi + psi = atan2(r21, r11) is determined.
template <class Derived>
typename Derived::Scalar zyz_sum_at_theta_zero(const Eigen::MatrixBase<Derived>& r) {
  using std::atan2;
  return atan2(r(1, 0), r(0, 0));
}

/// theta = pi (r33 = -1): only phi - psi = atan2(-r12, -r11) is determined. (The slide's
/// alternative "= atan2(r21, r22)" and its printed matrix have a sign slip: at theta = pi,
/// r21 = -sin(phi - psi), so the alternative is atan2(-r21, r22).)
template <class Derived>
typename Derived::Scalar zyz_difference_at_theta_pi(const Eigen::MatrixBase<Derived>& r) {
  using std::atan2;
  return atan2(-r(0, 1), -r(0, 0));
}

/// Roll-pitch-yaw about the fixed axes, R = Rz(phi) Ry(theta) Rx(psi) (the lecture's
/// names: psi about x_0, theta about y_0, phi about z_0), for cos theta > 0:
/// theta = atan2(-r31, sqrt(r11^2 + r21^2)), phi = atan2(r21, r11), psi = atan2(r32, r33),
/// read off the lecture's R_XYZ: r11 = c_phi c_theta, r21 = s_phi c_theta, r31 = -s_theta,
/// r32 = c_theta s_psi, r33 = c_theta c_psi.
template <class Scalar>
struct RpyAngles {
  Scalar psi_about_x, theta_about_y, phi_about_z;
};

template <class Derived>
RpyAngles<typename Derived::Scalar> rpy_inverse(const Eigen::MatrixBase<Derived>& r) {
  using std::atan2;
  using std::sqrt;
  return {atan2(r(2, 1), r(2, 2)), atan2(-r(2, 0), sqrt(r(0, 0) * r(0, 0) + r(1, 0) * r(1, 0))),
          atan2(r(1, 0), r(0, 0))};
}

}  // namespace rtf::lecture
