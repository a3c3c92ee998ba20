// rtf/detail/sin_cos.hpp: the sine and cosine of one angle together, inline, for the links of
// a kinematic chain (rtf/dh.hpp).
//
// A chain's forward kinematics takes a sine and a cosine per joint; through libm each pair is
// a call (sincos, about 10 ns on the bench's Zen 5 machine) that the compiler cannot overlap
// with the link products around it. Inline, the six pairs of a six-joint arm run side by side
// with them (the bench's UR5: 103-105 ns -> 94-100 ns; BENCH.md, "Frame trees and DH chains").
//
// The method is Sun's fdlibm (k_sin.c, k_cos.c, e_rem_pio2.c; Cody & Waite, Software Manual
// for the Elementary Functions, 1980, ch. 8): x = n pi/2 + (y0 + y1), the reduced argument
// y0 + y1 in [-pi/4, pi/4] carried to 85 bits, or 118 and 151 bits when y0 loses that many to
// cancellation (x near a multiple of pi/2), with pi/2 split into 33-bit pieces so that each
// n * piece is exact; then fdlibm's minimax polynomials of degree 13 (sine) and 14 (cosine),
// each within 2^-58 of the function on [-pi/4, pi/4], with y1's first-order term. The
// quadrant n mod 4 then picks and signs the pair without a branch. Within 1 ulp of the
// exact values (0.84 ulp measured by tests/unit/dh.cpp against long double), like glibc's
// own, which is not correctly rounded either; the bits may differ from std::sin's in the
// last place. |x| beyond 2^19 pi/2, Inf and NaN go to std::sin and std::cos (the
// reduction's n * piece would no longer be exact).
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "rtf/detail/attributes.hpp"

namespace rtf::detail {

/// sin(x) and cos(x) of one angle.
template <class Scalar>
struct SinCos {
  Scalar sin, cos;
};

/// The biased exponent of a double (its bits 52-62).
inline int biased_exponent(double x) noexcept {
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  return static_cast<int>((bits >> 52) & 0x7ff);
}

/// sin(x) and cos(x) in double, within 1 ulp (see the top of this file). Always inline: a
/// call, as to libm's, would keep the joints of a chain from overlapping.
RTF_ALWAYS_INLINE SinCos<double> sin_cos_double(double x) noexcept {
  // Beyond 2^19 pi/2 the quadrant n passes 2^20 and n * pio2_1 (33 bits) is no longer exact.
  if (!(std::abs(x) <= 823549.6)) return {std::sin(x), std::cos(x)};
  // pi/2 as 33-bit pieces and their tails (fdlibm's pio2_1, pio2_1t, ...).
  constexpr double pio2_1 = 1.57079632673412561417e+00, pio2_1t = 6.07710050650619224932e-11;
  constexpr double pio2_2 = 6.07710050630396597660e-11, pio2_2t = 2.02226624879595063154e-21;
  constexpr double pio2_3 = 2.02226624871116645580e-21, pio2_3t = 8.47842766036889956997e-32;
  // n = x 2/pi rounded half away from zero, by truncation (one conversion instruction).
  const auto n = static_cast<std::int64_t>(x * 6.36619772367581382433e-01 + (x < 0 ? -0.5 : 0.5));
  const auto fn = static_cast<double>(n);
  double r = x - fn * pio2_1;
  double w = fn * pio2_1t;
  double y0 = r - w;
  const int exponent = biased_exponent(x);
  // Cancellation: y0 lost more than 16 bits against x, so its 85 bits are not enough.
  if (exponent - biased_exponent(y0) > 16) {
    double t = r;
    w = fn * pio2_2;
    r = t - w;
    w = fn * pio2_2t - ((t - r) - w);
    y0 = r - w;
    if (exponent - biased_exponent(y0) > 49) {
      t = r;
      w = fn * pio2_3;
      r = t - w;
      w = fn * pio2_3t - ((t - r) - w);
      y0 = r - w;
    }
  }
  const double y1 = (r - y0) - w;
  const double z = y0 * y0;

  // sin(y0 + y1) ~ y0 + y0^3 S(z) + y1 (1 - z / 2) (fdlibm's __kernel_sin).
  constexpr double s1 = -1.66666666666666324348e-01, s2 = 8.33333333332248946124e-03, s3 = -1.98412698298579493134e-04,
                   s4 = 2.75573137070700676789e-06, s5 = -2.50507602534068634195e-08, s6 = 1.58969099521155010221e-10;
  const double y0_cubed = z * y0;
  const double sin_tail = s2 + z * (s3 + z * (s4 + z * (s5 + z * s6)));
  const double sine = y0 - ((z * (0.5 * y1 - y0_cubed * sin_tail) - y1) - y0_cubed * s1);

  // cos(y0 + y1) ~ 1 - z / 2 + z^2 C(z) - y0 y1 (fdlibm's __kernel_cos). Above |y0| = 0.3,
  // 1 - z / 2 loses bits; there it is computed as (1 - q) - (z / 2 - q) with q a quarter of
  // |y0| cut to a multiple of 2^-24 (fdlibm cuts it to 21 bits; 0.28125 above 0.78125), so
  // that 1 - q is exact.
  constexpr double c1 = 4.16666666666666019037e-02, c2 = -1.38888888888741095749e-03, c3 = 2.48015872894767294178e-05,
                   c4 = -2.75573143513906633035e-07, c5 = 2.08757232129817482790e-09, c6 = -1.13596475577881948265e-11;
  const double cos_tail = z * (c1 + z * (c2 + z * (c3 + z * (c4 + z * (c5 + z * c6)))));
  const double magnitude = std::abs(y0);
  const double quarter = static_cast<double>(static_cast<std::int64_t>(magnitude * 0x1p22)) * 0x1p-24;
  const double q = magnitude < 0.3 ? 0.0 : (magnitude > 0.78125 ? 0.28125 : quarter);
  const double cosine = (1.0 - q) - ((0.5 * z - q) - (z * cos_tail - y0 * y1));

  // Quadrant n mod 4: (sin, cos) = (s, c), (c, -s), (-s, -c), (-c, s); the signs as exact
  // products by -1 or 1.
  const bool odd = (n & 1) != 0;
  const double sin_sign = (n & 2) != 0 ? -1.0 : 1.0;
  const double cos_sign = ((n + 1) & 2) != 0 ? -1.0 : 1.0;
  return {sin_sign * (odd ? cosine : sine), cos_sign * (odd ? sine : cosine)};
}

/// sin(x) and cos(x): inline for double (sin_cos_double) and float (the same in double,
/// rounded once to float), by argument-dependent lookup of sin and cos for any other scalar
/// (long double, autodiff types such as ceres::Jet).
template <class Scalar>
RTF_ALWAYS_INLINE SinCos<Scalar> sin_cos(const Scalar& x) {
  if constexpr (std::is_same_v<Scalar, double>) {
    return sin_cos_double(x);
  } else if constexpr (std::is_same_v<Scalar, float>) {
    const SinCos<double> wide = sin_cos_double(static_cast<double>(x));
    return {static_cast<float>(wide.sin), static_cast<float>(wide.cos)};
  } else {
    using std::cos;
    using std::sin;
    return {sin(x), cos(x)};
  }
}

}  // namespace rtf::detail
