// rtf/detail/euler.hpp: the Euler-angle math behind Rotation::from_euler and to_euler: axis
// rotations, and the solver that stays exact near gimbal lock.
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>

#include "rtf/detail/so2.hpp"
#include "rtf/detail/so3.hpp"
#include "rtf/euler.hpp"

namespace rtf::detail {

/// R = R_i(a) R_j(b) R_k(c) (intrinsic order), i != j != k.
template <class Scalar>
Eigen::Matrix<Scalar, 3, 3> intrinsic_matrix(int i, int j, int k, Scalar a, Scalar b, Scalar c) {
  return axis_rotation(i, a) * axis_rotation(j, b) * axis_rotation(k, c);
}

/// Solves R = R_i(a) R_j(b) R_k(c) for (a, b, c). In lock, `zero_first` selects which of
/// a and c is set to 0 (the extrinsic caller zeros its own third angle, which is a).
///
/// b comes from the row i of R (well conditioned: an atan2 of a component and the norm
/// of the other two). a comes from R's column k, the image of e_k, which is
/// R_i(a) R_j(b) e_k: the angle about e_i between R_j(b) e_k and R e_k. c is then
/// computed from a, not from R's ill-conditioned entries: M = R_j(b)^T R_i(a)^T R is
/// R_k(c). So R is reproduced to rounding even where a alone is ill-conditioned (near
/// lock), which is what makes round trips exact near the singularity.
template <class Scalar>
EulerAngles<Scalar> solve_intrinsic(int i, int j, int k, const Eigen::Matrix<Scalar, 3, 3>& r, bool zero_first) {
  using std::atan2;
  using std::sqrt;
  const Scalar pi = pi_v<Scalar>();
  const bool proper = (i == k);
  const int m = 3 - i - j;  // the axis that is neither i nor j
  // Middle angle and how far it is from lock.
  Scalar b, distance_to_lock;
  if (proper) {
    // Row i of R: (R_j(b))[i, i] = cos b; the other two entries have norm |sin b|.
    const Scalar sin_b = sqrt(r(i, j) * r(i, j) + r(i, m) * r(i, m));
    b = atan2(sin_b, r(i, i));
    distance_to_lock = sin_b;
  } else {
    // Row i of R: R[i, k] = s sin b with s the sign of R_j(b)[i, k]; |cos b| = the rest.
    const Scalar s = ((j + 1) % 3 == k) ? Scalar(1) : Scalar(-1);
    const Scalar cos_b = sqrt(r(i, i) * r(i, i) + r(i, j) * r(i, j));
    b = atan2(s * r(i, k), cos_b);
    distance_to_lock = cos_b;
  }
  const Eigen::Matrix<Scalar, 3, 3> rj = axis_rotation(j, b);
  const bool lock = !(distance_to_lock > Scalar(64) * std::numeric_limits<Scalar>::epsilon());

  EulerAngles<Scalar> out{};
  Scalar a, c;
  if (lock) {
    // R = R_i(a) R_j(b) R_k(c) with R_j(b) e_k = sigma e_i: R_j(b) R_k(c) = R_i(sigma c) R_j(b),
    // so R R_j(b)^T = R_i(a + sigma c) and only a + sigma c is determined.
    const Scalar sigma = rj(i, k) > Scalar(0) ? Scalar(1) : Scalar(-1);
    const Scalar combined = axis_rotation_angle(i, Eigen::Matrix<Scalar, 3, 3>(r * rj.transpose()));
    if (zero_first) {
      a = Scalar(0);
      c = wrap_angle(sigma * combined);
    } else {
      a = wrap_angle(combined);
      c = Scalar(0);
    }
    out.lock = sigma > Scalar(0) ? EulerLock::sum : EulerLock::difference;
  } else {
    const Eigen::Matrix<Scalar, 3, 1> u = rj.col(k);
    const Eigen::Matrix<Scalar, 3, 1> v = r.col(k);
    // Components perpendicular to e_i only: near lock u and v are nearly +-e_i and
    // u.v - u_i v_i would cancel catastrophically.
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    const Scalar cross_i = u(i1) * v(i2) - u(i2) * v(i1);
    const Scalar dot_perp = u(i1) * v(i1) + u(i2) * v(i2);
    a = atan2(cross_i, dot_perp);
    const Eigen::Matrix<Scalar, 3, 3> rest = rj.transpose() * axis_rotation(i, a).transpose() * r;
    c = axis_rotation_angle(k, rest);
    a = wrap_angle(a);
    c = wrap_angle(c);
    out.lock = EulerLock::none;
  }
  out.angles = {a, b, c};
  out.gimbal_lock = lock;
  if (lock) {
    out.alternate = out.angles;
  } else {
    const Scalar b2 = proper ? -b : wrap_angle(pi - b);
    out.alternate = {wrap_angle(a + pi), b2, wrap_angle(c + pi)};
  }
  return out;
}

template <class Seq>
constexpr int seq_axis(int n) {
  return static_cast<int>(Seq::axes[static_cast<std::size_t>(n)]);
}

/// R for the angles of sequence Seq, in the sequence's own angle order.
template <class Seq, class Scalar>
Eigen::Matrix<Scalar, 3, 3> euler_matrix(Scalar a1, Scalar a2, Scalar a3) {
  constexpr int first = seq_axis<Seq>(0), second = seq_axis<Seq>(1), third = seq_axis<Seq>(2);
  if constexpr (Seq::is_intrinsic) {
    return intrinsic_matrix(first, second, third, a1, a2, a3);
  } else {
    return intrinsic_matrix(third, second, first, a3, a2, a1);
  }
}

/// Euler angles of R for sequence Seq (see EulerAngles).
template <class Seq, class Scalar>
EulerAngles<Scalar> euler_from_matrix(const Eigen::Matrix<Scalar, 3, 3>& r) {
  constexpr int first = seq_axis<Seq>(0), second = seq_axis<Seq>(1), third = seq_axis<Seq>(2);
  if constexpr (Seq::is_intrinsic) {
    return solve_intrinsic(first, second, third, r, false);
  } else {
    // extrinsic (a1, a2, a3) = intrinsic reversed (a3, a2, a1); in lock zero a1's twin, a3.
    EulerAngles<Scalar> e = solve_intrinsic(third, second, first, r, true);
    std::swap(e.angles[0], e.angles[2]);
    std::swap(e.alternate[0], e.alternate[2]);
    return e;
  }
}

}  // namespace rtf::detail
