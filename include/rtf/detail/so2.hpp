// rtf/detail/so2.hpp: the plane-rotation math every angle uses: pi, wrapping into (-pi, pi],
// and exp/log of SO(2).
#pragma once

#include <Eigen/Core>

#include <cmath>

namespace rtf::detail {

/// pi in the scalar type, rounded once from a long double literal.
template <class Scalar>
Scalar pi_v() {
  return Scalar(3.141592653589793238462643383279502884L);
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

}  // namespace rtf::detail
