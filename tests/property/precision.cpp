// The series and closed forms of rtf/detail/so3.hpp at their precision: exp, the left
// Jacobian and its inverse, and log, against long-double references across their range and
// around the switch from series to closed form (|w|^2 = 1e-6), in double and float. The
// headers claim these are exact to a few ulp; a coefficient off in the fourth digit of a
// series term moves the result by 1e-14 near the switch, which these tests see.
#include <rtf/rotation.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

#include "catch.hpp"
#include "long_double.hpp"
#include "rtf_test.hpp"

using namespace rtf_test;

namespace {

// I + a [w]x + b [w]x^2 in long double.
Mat3L polynomial_ld(const Vec3L& w, LD a, LD b) {
  const Mat3L k = skew_ld(w);
  return Mat3L::Identity() + a * k + b * k * k;
}

// sin(t)/t and (1 - cos t)/t^2 = 2 sin^2(t/2)/t^2, with long-double sines: exact to ~1e-19.
Mat3L exp_ld(const Vec3L& w) {
  const LD t = w.norm();
  if (t == 0) return Mat3L::Identity();
  const LD h = std::sin(t / 2);
  return polynomial_ld(w, std::sin(t) / t, 2 * h * h / (t * t));
}

// (t - sin t)/t^3 by its series below 0.1 (no cancellation), directly above.
LD t_minus_sin_over_t3(LD t) {
  if (t < 0.1L) {
    const LD t2 = t * t;
    return 1.0L / 6 - t2 / 120 + t2 * t2 / 5040 - t2 * t2 * t2 / 362880 + t2 * t2 * t2 * t2 / 39916800;
  }
  return (t - std::sin(t)) / (t * t * t);
}

Mat3L left_jacobian_ld(const Vec3L& w) {
  const LD t = w.norm();
  if (t == 0) return Mat3L::Identity();
  const LD h = std::sin(t / 2);
  return polynomial_ld(w, 2 * h * h / (t * t), t_minus_sin_over_t3(t));
}

// D = 1/t^2 - (1 + cos t)/(2 t sin t), by its series below 0.1.
Mat3L left_jacobian_inverse_ld(const Vec3L& w) {
  const LD t = w.norm();
  LD d;
  if (t < 0.1L) {
    const LD t2 = t * t;
    d = 1.0L / 12 + t2 / 720 + t2 * t2 / 30240 + t2 * t2 * t2 / 1209600 + t2 * t2 * t2 * t2 / 47900160;
  } else {
    d = 1 / (t * t) - (1 + std::cos(t)) / (2 * t * std::sin(t));
  }
  return polynomial_ld(w, -0.5L, d);
}

// |w| from 1e-9 to 3, log-spaced, and densely on both sides of the series switch at 1e-3.
std::vector<double> magnitudes_around_the_switch() {
  std::vector<double> t;
  for (int i = 0; i <= 90; ++i) t.push_back(std::pow(10.0, -9.0 + i * 0.1055));
  for (int i = -20; i <= 20; ++i) t.push_back(1e-3 * (1 + i * 1e-3));
  t.push_back(std::nextafter(1e-3, 0.0));
  t.push_back(1e-3);
  return t;
}

template <class S, class F, class G>
double worst_error_in_eps(F&& function, G&& reference) {
  Random random(29);
  double worst = 0;
  for (const double t : magnitudes_around_the_switch()) {
    for (int k = 0; k < 8; ++k) {
      const Eigen::Matrix<S, 3, 1> w = (random.vector<double>(1.0).normalized() * t).template cast<S>();
      const Eigen::Matrix<S, 3, 3> computed = function(w);
      const Mat3L expected = reference(w.template cast<LD>());
      const LD error = (computed.template cast<LD>() - expected).cwiseAbs().maxCoeff();
      worst = std::max(worst, double(error / LD(std::numeric_limits<S>::epsilon())));
    }
  }
  return worst;
}

}  // namespace

TEMPLATE_TEST_CASE("precision: exp of so(3) within 2 ulp (float: 4) of the long-double Rodrigues formula", "", float,
                   double) {
  using S = TestType;
  const double worst =
      worst_error_in_eps<S>([](const Eigen::Matrix<S, 3, 1>& w) { return rtf::detail::so3_exp(w); }, exp_ld);
  INFO("worst error " << worst << " eps");
  // Double within 2 ulp; float within 4: clang's float code measures 2.8 (g++'s under 2).
  CHECK(worst <= (std::is_same_v<S, float> ? 4 : 2));
}

TEMPLATE_TEST_CASE("precision: the left Jacobian of SO(3) within 2 ulp of its long-double value", "", float, double) {
  using S = TestType;
  const double worst = worst_error_in_eps<S>(
      [](const Eigen::Matrix<S, 3, 1>& w) { return rtf::detail::so3_left_jacobian(w); }, left_jacobian_ld);
  INFO("worst error " << worst << " eps");
  CHECK(worst <= 2);
}

TEMPLATE_TEST_CASE("precision: the inverse left Jacobian of SO(3) within 2 ulp of its long-double value", "", float,
                   double) {
  using S = TestType;
  const double worst =
      worst_error_in_eps<S>([](const Eigen::Matrix<S, 3, 1>& w) { return rtf::detail::so3_left_jacobian_inverse(w); },
                            left_jacobian_inverse_ld);
  INFO("worst error " << worst << " eps");
  CHECK(worst <= 2);
}

TEMPLATE_TEST_CASE("precision: log of SO(3) near the identity, in its series branch and past it", "", float, double) {
  // For R = exp(w) rounded to S, log(R) must be within a few ulp of |w| of the exact log of
  // that rounded matrix; its long-double log is the same formulas in long double.
  using S = TestType;
  Random random(31);
  double worst = 0;
  for (const double t : magnitudes_around_the_switch()) {
    if (t > 2) continue;  // near pi the log takes its own branch, tested by the round trips
    for (int k = 0; k < 8; ++k) {
      const Eigen::Matrix<S, 3, 1> w = (random.vector<double>(1.0).normalized() * t).template cast<S>();
      const Eigen::Matrix<S, 3, 3> r = rtf::detail::so3_exp(w);
      const Mat3L rl = r.template cast<LD>();
      const Vec3L v(rl(2, 1) - rl(1, 2), rl(0, 2) - rl(2, 0), rl(1, 0) - rl(0, 1));
      const LD s = v.norm() / 2, c = (rl.trace() - 1) / 2;
      const Vec3L expected = s > 0 ? Vec3L((std::atan2(s, c) / s) * (v / 2)) : Vec3L::Zero();
      const Eigen::Matrix<S, 3, 1> computed = rtf::detail::so3_log(r);
      const LD error = (computed.template cast<LD>() - expected).cwiseAbs().maxCoeff();
      // Relative to the size of w: the log of a rotation by 1e-9 is 1e-9 long.
      worst = std::max(worst, double(error / (LD(std::numeric_limits<S>::epsilon()) * std::max(LD(t), LD(1e-30)))));
    }
  }
  INFO("worst error " << worst << " eps |w|");
  CHECK(worst <= 4);
}
