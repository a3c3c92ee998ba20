// rtf/detail/lie_coefficients.hpp: the scalar coefficients of the SE(2) and SE(3) Jacobians
// whose closed forms cancel near 0, each with the series that replaces it there.
#pragma once

#include <cmath>

namespace rtf::detail {

// Below this squared angle the three coefficients take their Taylor series. The closed forms
// lose digits as the angle shrinks ((t - sin t) / t^3 about 6 eps / t^2 relative,
// (2t - 3 sin t + t cos t) / (2 t^5) about 60 eps / t^4), and what they multiply in a Jacobian
// shrinks only as t: from t = 1 up they give the Jacobians within 4 ulp (tests/property/
// precision_lie.cpp). The series, to t^20, are exact to double precision below it (the first
// omitted term is below 1e-22).
template <class Scalar>
Scalar jacobian_series_threshold() {
  return Scalar(1);
}

/// (t - sin t) / t^3 = sum_k (-1)^k t^2k / (2k + 3)! = 1/6 - t^2/120 + t^4/5040 - ...
template <class Scalar>
Scalar one_minus_sinc_over_square(Scalar t, Scalar t2) {
  using std::sin;
  if (t2 < jacobian_series_threshold<Scalar>()) {
    return Scalar(1) / Scalar(6.0) -
           t2 *
               (Scalar(1) / Scalar(120.0) -
                t2 *
                    (Scalar(1) / Scalar(5040.0) -
                     t2 *
                         (Scalar(1) / Scalar(362880.0) -
                          t2 * (Scalar(1) / Scalar(39916800.0) -
                                t2 * (Scalar(1) / Scalar(6227020800.0) -
                                      t2 * (Scalar(1) / Scalar(1307674368000.0) -
                                            t2 * (Scalar(1) / Scalar(355687428096000.0) -
                                                  t2 * (Scalar(1) / Scalar(1.21645100408832e+17) -
                                                        t2 * (Scalar(1) / Scalar(5.109094217170944e+19) -
                                                              t2 * (Scalar(1) / Scalar(2.585201673888498e+22)))))))))));
  }
  return (t - sin(t)) / (t2 * t);
}

/// (t^2 + 2 cos t - 2) / (2 t^4) = sum_k (-1)^k t^2k / (2k + 4)! = 1/24 - t^2/720 + ...
template <class Scalar>
Scalar q_second_coefficient(Scalar t, Scalar t2) {
  using std::sin;
  if (t2 < jacobian_series_threshold<Scalar>()) {
    return Scalar(1) / Scalar(24.0) -
           t2 *
               (Scalar(1) / Scalar(720.0) -
                t2 *
                    (Scalar(1) / Scalar(40320.0) -
                     t2 *
                         (Scalar(1) / Scalar(3628800.0) -
                          t2 * (Scalar(1) / Scalar(479001600.0) -
                                t2 * (Scalar(1) / Scalar(87178291200.0) -
                                      t2 * (Scalar(1) / Scalar(20922789888000.0) -
                                            t2 * (Scalar(1) / Scalar(6402373705728000.0) -
                                                  t2 * (Scalar(1) / Scalar(2.43290200817664e+18) -
                                                        t2 * (Scalar(1) / Scalar(1.1240007277776077e+21) -
                                                              t2 * (Scalar(1) / Scalar(6.204484017332394e+23)))))))))));
  }
  // 2 cos t - 2 = -4 sin^2(t / 2), without the cancellation of cos t against 1.
  const Scalar half = sin(t / Scalar(2));
  return (t2 - Scalar(4) * half * half) / (Scalar(2) * t2 * t2);
}

/// (2 t - 3 sin t + t cos t) / (2 t^5) = sum_k (-1)^k t^2k (k + 1) / (2k + 5)!
/// = 1/120 - t^2/2520 + t^4/120960 - ...
template <class Scalar>
Scalar q_third_coefficient(Scalar t, Scalar t2) {
  using std::cos;
  using std::sin;
  if (t2 < jacobian_series_threshold<Scalar>()) {
    return Scalar(1) / Scalar(120.0) -
           t2 * (Scalar(1) / Scalar(2520.0) -
                 t2 * (Scalar(1) / Scalar(120960.0) -
                       t2 * (Scalar(1) / Scalar(9979200.0) -
                             t2 * (Scalar(1) / Scalar(1245404160.0) -
                                   t2 * (Scalar(1) / Scalar(217945728000.0) -
                                         t2 * (Scalar(1) / Scalar(50812489728000.0) -
                                               t2 * (Scalar(1) / Scalar(1.5205637551104e+16) -
                                                     t2 * (Scalar(1) / Scalar(5.67677135241216e+18) -
                                                           t2 * (Scalar(1) / Scalar(2.5852016738884974e+21) -
                                                                 t2 * (Scalar(1) /
                                                                       Scalar(1.4101100039391806e+24)))))))))));
  }
  return (Scalar(2) * t - Scalar(3) * sin(t) + t * cos(t)) / (Scalar(2) * t2 * t2 * t);
}

}  // namespace rtf::detail
