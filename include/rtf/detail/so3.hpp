// rtf/detail/so3.hpp: the SO(3) math behind Rotation: the skew matrix, Rodrigues' formula,
// exp and log exact at 0 and at pi, and the left Jacobian and its inverse.
#pragma once

#include <Eigen/Core>

#include <cmath>

#include "rtf/detail/literal.hpp"
#include "rtf/detail/scale.hpp"

namespace rtf::detail {

/// [v]x, the matrix of the cross product with v: skew(v) x = v x x.
template <class Scalar>
Eigen::Matrix<Scalar, 3, 3> skew(const Eigen::Matrix<Scalar, 3, 1>& v) {
  Eigen::Matrix<Scalar, 3, 3> m;
  m << Scalar(0), -v.z(), v.y(), v.z(), Scalar(0), -v.x(), -v.y(), v.x(), Scalar(0);
  return m;
}

/// I + a [w]x + b [w]x^2.
template <class Scalar>
Eigen::Matrix<Scalar, 3, 3> so3_polynomial(const Eigen::Matrix<Scalar, 3, 1>& w, Scalar a, Scalar b) {
  const Eigen::Matrix<Scalar, 3, 3> k = skew(w);
  return Eigen::Matrix<Scalar, 3, 3>::Identity() + a * k + b * (k * k);
}

/// The rotation about coordinate axis `axis` (0, 1, 2 for x, y, z) by `angle`: the basic
/// rotations R_x, R_y, R_z of Spong, Hutchinson & Vidyasagar, 2.2.2.
template <class Scalar>
Eigen::Matrix<Scalar, 3, 3> axis_rotation(int axis, Scalar angle) {
  using std::cos;
  using std::sin;
  const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
  Eigen::Matrix<Scalar, 3, 3> r = Eigen::Matrix<Scalar, 3, 3>::Zero();
  const Scalar c = cos(angle), s = sin(angle);
  r(axis, axis) = Scalar(1);
  r(a1, a1) = c;
  r(a2, a2) = c;
  r(a2, a1) = s;
  r(a1, a2) = -s;
  return r;
}

/// Angle of the rotation about coordinate axis `axis` that R is (to rounding).
template <class Scalar>
Scalar axis_rotation_angle(int axis, const Eigen::Matrix<Scalar, 3, 3>& r) {
  using std::atan2;
  const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
  return atan2(r(a2, a1) - r(a1, a2), r(a1, a1) + r(a2, a2));
}

/// Below this squared angle the closed forms of exp/log and their Jacobians switch to
/// Taylor series. The series used are exact to double precision there (the first
/// omitted term is below 1e-18 relative), and they avoid both the 0/0 of the closed
/// forms and the sqrt(0) that gives autodiff scalars a NaN derivative at the identity.
template <class Scalar>
Scalar series_threshold() {
  return literal<Scalar>(1e-6L);
}

/// Rodrigues' formula (Spong, Hutchinson & Vidyasagar, Robot Modeling and Control, 2.5.3):
/// R = c I + s [k]x + v k k^T with v = vers(angle) = 1 - cos(angle), written as
/// 2 sin^2(angle / 2) so that small angles keep their relative precision; s and c come
/// from the same half-angle sine and cosine (one sincos). k is unit.
template <class Scalar>
Eigen::Matrix<Scalar, 3, 3> rodrigues(const Eigen::Matrix<Scalar, 3, 1>& k, Scalar angle) {
  using std::cos;
  using std::sin;
  const Scalar sh = sin(angle / Scalar(2));
  const Scalar ch = cos(angle / Scalar(2));
  const Scalar v = Scalar(2) * sh * sh;
  const Scalar s = Scalar(2) * sh * ch;
  const Scalar c = Scalar(1) - v;
  Eigen::Matrix<Scalar, 3, 3> r;
  // clang-format off: one matrix row per line
  r << k.x() * k.x() * v + c, k.x() * k.y() * v - k.z() * s, k.x() * k.z() * v + k.y() * s,
      k.x() * k.y() * v + k.z() * s, k.y() * k.y() * v + c, k.y() * k.z() * v - k.x() * s,
      k.x() * k.z() * v - k.y() * s, k.y() * k.z() * v + k.x() * s, k.z() * k.z() * v + c;
  // clang-format on
  return r;
}

/// exp of so(3): the rotation by |w| about w / |w|,
/// R = I + A [w]x + B [w]x^2 with A = sin(t)/t, B = (1 - cos t)/t^2, t = |w|;
/// Taylor series in t^2 below series_threshold.
template <class Scalar>
Eigen::Matrix<Scalar, 3, 3> so3_exp(const Eigen::Matrix<Scalar, 3, 1>& w) {
  using std::cos;
  using std::isfinite;
  using std::sin;
  using std::sqrt;
  const Scalar t2 = w.squaredNorm();
  if (!isfinite(t2)) {
    // |w| beyond sqrt(DBL_MAX) (or a NaN or Inf entry): t^2 overflows, the unit axis and the
    // angle do not. An angle beyond DBL_MAX, or non-finite input, gives NaN.
    const Eigen::Matrix<Scalar, 3, 1> u = scaled_to_unit(w);
    const Scalar n = u.norm();
    return rodrigues(Eigen::Matrix<Scalar, 3, 1>(u / n), unit_scale(w) * n);
  }
  Scalar a, b;
  if (t2 < series_threshold<Scalar>()) {
    a = Scalar(1) - t2 / Scalar(6) + t2 * t2 / Scalar(120);
    b = Scalar(0.5) - t2 / Scalar(24) + t2 * t2 / Scalar(720);
  } else {
    // Half-angle sine and cosine: one sincos, and no 1 - cos(t) cancellation.
    const Scalar t = sqrt(t2);
    const Scalar sh = sin(t / Scalar(2));
    const Scalar ch = cos(t / Scalar(2));
    a = Scalar(2) * sh * ch / t;
    b = Scalar(2) * sh * sh / t2;
  }
  return so3_polynomial(w, a, b);
}

/// The parts of a rotation matrix that log and axis-angle share: v = vee(R - R^T) / 2
/// = sin(angle) k and c = cos(angle) = (tr R - 1) / 2, clamped to [-1, 1].
template <class Scalar>
struct So3Parts {
  Eigen::Matrix<Scalar, 3, 1> half_v;
  Scalar c;
};

template <class Scalar>
So3Parts<Scalar> so3_parts(const Eigen::Matrix<Scalar, 3, 3>& r) {
  So3Parts<Scalar> p{Eigen::Matrix<Scalar, 3, 1>(r(2, 1) - r(1, 2), r(0, 2) - r(2, 0), r(1, 0) - r(0, 1)) / Scalar(2),
                     (r.trace() - Scalar(1)) / Scalar(2)};
  if (p.c > Scalar(1)) p.c = Scalar(1);
  if (p.c < Scalar(-1)) p.c = Scalar(-1);
  return p;
}

/// Where cos(angle) <= -0.7 (sin(angle) < 0.71, near pi) the axis comes from the
/// symmetric part, R + R^T = 2 c I + 2 (1 - c) k k^T: the column of k k^T with the
/// largest diagonal, normalized, its sign fixed by v = sin(angle) k. At exactly pi the
/// sign is chosen to make the largest component of k positive.
template <class Scalar>
Eigen::Matrix<Scalar, 3, 1> axis_near_pi(const Eigen::Matrix<Scalar, 3, 3>& r, const So3Parts<Scalar>& p) {
  using std::abs;
  const Eigen::Matrix<Scalar, 3, 3> b = (r + r.transpose()) / Scalar(2) - p.c * Eigen::Matrix<Scalar, 3, 3>::Identity();
  Eigen::Index i = 0;
  if (b(1, 1) > b(i, i)) i = 1;
  if (b(2, 2) > b(i, i)) i = 2;
  Eigen::Matrix<Scalar, 3, 1> k = b.col(i);
  k /= k.norm();
  const Scalar along = k.dot(p.half_v);
  if (along < Scalar(0)) k = -k;
  if (!(along != Scalar(0))) {
    Eigen::Index largest = 0;
    for (Eigen::Index j = 1; j < 3; ++j) {
      if (abs(k(j)) > abs(k(largest))) largest = j;
    }
    if (k(largest) < Scalar(0)) k = -k;
  }
  return k;
}

/// Boundary between the two ways of finding the axis: above it v = sin(angle) k is
/// long enough (|v| > 0.71) to normalize accurately; below it the symmetric part is.
template <class Scalar>
Scalar near_pi_cosine() {
  return literal<Scalar>(-0.7L);
}

/// log of SO(3): the rotation vector w = angle * axis with angle in [0, pi].
///
/// The angle is atan2(|v|, c), accurate at every angle (the textbook
/// acos((tr R - 1) / 2) loses half the digits near 0 and near pi). Away from pi,
/// w = (angle / sin(angle)) v, the factor by its series asin(s)/s in s^2 = |v|^2 near 0
/// (no square root, so autodiff derivatives stay finite at the identity); near pi,
/// where v vanishes, w = angle * axis_near_pi (the textbook axis [R - R^T]v / (2 sin) is
/// singular at both ends).
template <class Scalar>
Eigen::Matrix<Scalar, 3, 1> so3_log(const Eigen::Matrix<Scalar, 3, 3>& r) {
  using std::atan2;
  using std::sqrt;
  const So3Parts<Scalar> p = so3_parts(r);
  const Scalar s2 = p.half_v.squaredNorm();
  if (p.c > near_pi_cosine<Scalar>()) {
    if (s2 < series_threshold<Scalar>() && p.c > Scalar(0)) {
      // angle / sin(angle) = asin(s) / s = 1 + s^2/6 + 3 s^4/40 + 5 s^6/112 + ...
      const Scalar factor =
          Scalar(1) + s2 / Scalar(6) + Scalar(3) * s2 * s2 / Scalar(40) + Scalar(5) * s2 * s2 * s2 / Scalar(112);
      return factor * p.half_v;
    }
    const Scalar s = sqrt(s2);
    return (atan2(s, p.c) / s) * p.half_v;
  }
  return atan2(sqrt(s2), p.c) * axis_near_pi(r, p);
}

/// Axis and angle of a rotation matrix, angle = atan2(|v|, c) in [0, pi] (see so3_log). At
/// angle 0 the axis is undetermined and reported as (1, 0, 0); near pi it is axis_near_pi.
template <class Scalar>
void so3_axis_angle(const Eigen::Matrix<Scalar, 3, 3>& r, Eigen::Matrix<Scalar, 3, 1>& axis, Scalar& angle) {
  using std::atan2;
  using std::sqrt;
  const So3Parts<Scalar> p = so3_parts(r);
  const Scalar s = sqrt(p.half_v.squaredNorm());
  angle = atan2(s, p.c);
  if (!(p.c > near_pi_cosine<Scalar>())) {
    axis = axis_near_pi(r, p);
  } else if (s > Scalar(0)) {
    axis = p.half_v / s;
  } else {
    axis = Eigen::Matrix<Scalar, 3, 1>::UnitX();
  }
}

/// The coefficients (A, B) of I + A [w]x + B [w]x^2 in the left Jacobian and in its
/// inverse share one preamble: t^2 = |w|^2 and whether the series applies.
template <class Scalar>
struct So3Angle {
  Scalar t2;
  bool series;
};
template <class Derived>
So3Angle<typename Derived::Scalar> so3_angle(const Eigen::MatrixBase<Derived>& w) {
  using Scalar = typename Derived::Scalar;
  const Scalar t2 = w.squaredNorm();
  return {t2, t2 < series_threshold<Scalar>()};
}

/// The left Jacobian of SO(3), J_l(w) = I + B [w]x + C [w]x^2 with B = (1 - cos t)/t^2,
/// C = (t - sin t)/t^3, t = |w| (Barfoot, State Estimation for Robotics, eq. 7.77).
template <class Scalar>
Eigen::Matrix<Scalar, 3, 3> so3_left_jacobian(const Eigen::Matrix<Scalar, 3, 1>& w) {
  using std::sin;
  using std::sqrt;
  const So3Angle<Scalar> angle = so3_angle(w);
  const Scalar t2 = angle.t2;
  if (angle.series) {
    return so3_polynomial(w, Scalar(0.5) - t2 / Scalar(24) + t2 * t2 / Scalar(720),
                          Scalar(1) / Scalar(6) - t2 / Scalar(120) + t2 * t2 / Scalar(5040));
  }
  const Scalar t = sqrt(t2);
  const Scalar half = sin(t / Scalar(2));
  return so3_polynomial(w, Scalar(2) * half * half / t2, (t - sin(t)) / (t2 * t));
}

/// J_l^-1(w) = I - [w]x / 2 + D [w]x^2 with D = (1 - t sin t / (2 (1 - cos t))) / t^2.
/// Finite for |w| < 2 pi, which covers every rotation vector log returns (|w| <= pi).
template <class Scalar>
Eigen::Matrix<Scalar, 3, 3> so3_left_jacobian_inverse(const Eigen::Matrix<Scalar, 3, 1>& w) {
  using std::sin;
  using std::sqrt;
  const So3Angle<Scalar> angle = so3_angle(w);
  const Scalar t2 = angle.t2;
  if (angle.series) {
    return so3_polynomial(w, Scalar(-0.5), Scalar(1) / Scalar(12) + t2 / Scalar(720) + t2 * t2 / Scalar(30240));
  }
  const Scalar t = sqrt(t2);
  const Scalar half = sin(t / Scalar(2));
  return so3_polynomial(w, Scalar(-0.5), (Scalar(1) - t * sin(t) / (Scalar(4) * half * half)) / t2);
}

}  // namespace rtf::detail
