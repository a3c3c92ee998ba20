// rtf/detail/so2.hpp: the plane-rotation math every angle uses: pi, wrapping into (-pi, pi],
// exp/log of SO(2) and the V matrix of SE(2)'s exp.
#pragma once

#include <Eigen/Core>

#include <cmath>

#include "rtf/detail/literal.hpp"

namespace rtf::detail {

/// pi in the scalar type, rounded once from a long double literal (an autodiff scalar gets
/// its value type's nearest to pi).
template <class Scalar>
Scalar pi_v() {
  return literal<Scalar>(3.141592653589793238462643383279502884L);
}

/// Wraps an angle into (-pi, pi]. Exact for inputs in (-3 pi, 3 pi], which is every sum or
/// difference of two wrapped angles (the only inputs rtf gives it).
template <class Scalar>
Scalar wrap_angle(Scalar a) {
  const Scalar pi = pi_v<Scalar>();
  if (a > pi) a -= Scalar(2) * pi;
  if (a <= -pi) a += Scalar(2) * pi;
  return a;
}

/// exp of so(2): [[cos a, -sin a], [sin a, cos a]], the counter-clockwise rotation by a.
template <class Scalar>
Eigen::Matrix<Scalar, 2, 2> so2_exp(Scalar angle) {
  using std::cos;
  using std::sin;
  const Scalar c = cos(angle), s = sin(angle);
  Eigen::Matrix<Scalar, 2, 2> m;
  m << c, -s, s, c;
  return m;
}

/// log of SO(2): atan2(R10 - R01, R00 + R11) in (-pi, pi]. For R in SO(2) this is the
/// angle; for any 2x2 matrix it is the angle of its nearest rotation (the polar factor).
template <class Derived>
typename Derived::Scalar so2_log(const Eigen::MatrixBase<Derived>& r) {
  using std::atan2;
  return wrap_angle(atan2(r(1, 0) - r(0, 1), r(0, 0) + r(1, 1)));
}

/// The matrix V(theta) = [[a, -b], [b, a]] of SE(2)'s exp, translation = V(omega) rho, as
/// (a, b) = (sin t / t, (1 - cos t) / t) (Sola, Deray & Atchuthan, A micro Lie theory, the
/// SE(2) appendix), from the half-angle sine and cosine; Taylor series in t^2 below 1e-6
/// (exact to double precision there, and finite derivatives for autodiff scalars at 0).
template <class Scalar>
Eigen::Matrix<Scalar, 2, 1> se2_v_coefficients(Scalar t) {
  using std::cos;
  using std::sin;
  const Scalar t2 = t * t;
  if (t2 < literal<Scalar>(1e-6L)) {
    return {Scalar(1) - t2 / Scalar(6) + t2 * t2 / Scalar(120),
            t * (Scalar(0.5) - t2 / Scalar(24) + t2 * t2 / Scalar(720))};
  }
  const Scalar sh = sin(t / Scalar(2)), ch = cos(t / Scalar(2));
  return {Scalar(2) * sh * ch / t, Scalar(2) * sh * sh / t};
}

/// V(t)^-1 = [[h, t / 2], [-t / 2, h]] with h = (t / 2) cot(t / 2), finite for |t| < 2 pi
/// (every angle log gives, (-pi, pi]); h by its Taylor series in t^2 below 1e-6.
template <class Scalar>
Scalar se2_v_inverse_diagonal(Scalar t) {
  using std::cos;
  using std::sin;
  const Scalar t2 = t * t;
  if (t2 < literal<Scalar>(1e-6L)) return Scalar(1) - t2 / Scalar(12) - t2 * t2 / Scalar(720);
  const Scalar half = t / Scalar(2);
  return half * cos(half) / sin(half);
}

}  // namespace rtf::detail
