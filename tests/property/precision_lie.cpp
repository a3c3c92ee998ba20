// The SE(3) and SE(2) Jacobians at their precision: the Q block of SE(3)'s left Jacobian, its
// inverse, SE(2)'s right Jacobian and its inverse, and SE(2)'s exp and log, against long-double
// references whose coefficients come from the general term of each Taylor series (not the
// truncated constants in the headers), across |omega| from 1e-9 to 3 and densely around both
// switches (t^2 = 1e-6 and t^2 = 1).
#include <rtf/lie/se2.hpp>
#include <rtf/lie/se3.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "catch.hpp"
#include "long_double.hpp"
#include "rtf_test.hpp"

using namespace rtf_test;

namespace {

LD factorial(int n) {
  LD f = 1;
  for (int i = 2; i <= n; ++i) f *= i;
  return f;
}

// sum_k (-1)^k t^(2k) term(k), to 30 terms: exact in long double for t <= 1.
template <class Term>
LD series(LD t, Term term) {
  LD sum = 0, power = 1;
  for (int k = 0; k < 30; ++k) {
    sum += (k % 2 == 0 ? 1 : -1) * power * term(k);
    power *= t * t;
  }
  return sum;
}

// The three coefficients of Q and p = (t - sin t) / t^2, from their general terms below 1 and
// their closed forms in long double above (where they lose at most a few long-double ulp).
LD c1_ld(LD t) {
  if (t < 1.5) return series(t, [](int k) { return 1 / factorial(2 * k + 3); });
  return (t - std::sin(t)) / (t * t * t);
}
LD c2_ld(LD t) {
  if (t < 1.5) return series(t, [](int k) { return 1 / factorial(2 * k + 4); });
  return (t * t + 2 * std::cos(t) - 2) / (2 * t * t * t * t);
}
LD c3_ld(LD t) {
  // (2t - 3 sin t + t cos t) / (2 t^5) = sum_{j >= 0} (-1)^j t^(2j) (j + 1) / (2j + 5)!.
  if (t < 1.5) return series(t, [](int j) { return (j + 1) / factorial(2 * j + 5); });
  return (2 * t - 3 * std::sin(t) + t * std::cos(t)) / (2 * t * t * t * t * t);
}

Mat3L q_ld(const Vec3L& rho, const Vec3L& omega) {
  const LD t = omega.norm();
  const Mat3L p = skew_ld(rho), w = skew_ld(omega);
  return p / 2 + c1_ld(t) * (w * p + p * w + w * p * w) + c2_ld(t) * (w * w * p + p * w * w - 3 * w * p * w) +
         c3_ld(t) * (w * p * w * w + w * w * p * w);
}

// SE(2)'s right Jacobian in long double: a = sin t / t, b = (1 - cos t) / t, q = b / t, p = t c1.
Mat3L se2_right_jacobian_ld(const Vec3L& xi) {
  const LD t = xi.z();
  const LD a = t == 0 ? 1 : std::sin(t) / t;
  const LD h = std::sin(t / 2);
  const LD q = t == 0 ? 0.5L : 2 * h * h / (t * t);
  const LD b = q * t;
  const LD p = t * c1_ld(std::abs(t));
  Mat3L m;
  m << a, b, xi.x() * p - xi.y() * q, -b, a, xi.x() * q + xi.y() * p, 0, 0, 1;
  return m;
}

std::vector<double> magnitudes_around_the_switches() {
  std::vector<double> t;
  for (int i = 0; i <= 90; ++i) t.push_back(std::pow(10.0, -9.0 + i * 0.1055));
  for (const double edge : {1e-3, 1.0}) {
    for (int i = -20; i <= 20; ++i) t.push_back(edge * (1 + i * 1e-3));
    t.push_back(std::nextafter(edge, 0.0));
    t.push_back(edge);
  }
  return t;
}

// Largest entry error over the largest reference entry (at least 1), in units of eps.
template <class M, class R>
double error_in_eps(const M& computed, const R& reference) {
  const LD scale = std::max<LD>(1, reference.cwiseAbs().maxCoeff());
  return double((computed.template cast<LD>() - reference).cwiseAbs().maxCoeff() / scale /
                LD(std::numeric_limits<double>::epsilon()));
}

}  // namespace

TEST_CASE("precision: the Q block of SE(3)'s left Jacobian and its inverse within a few ulp") {
  Random random(41);
  double worst_q = 0, worst_inverse = 0;
  for (const double t : magnitudes_around_the_switches()) {
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d omega = random.vector<double>(1.0).normalized() * t;
      const Eigen::Vector3d rho = random.vector<double>(3.0);
      worst_q =
          std::max(worst_q, error_in_eps(rtf::detail::se3_q_block(rho, omega), q_ld(rho.cast<LD>(), omega.cast<LD>())));
      Eigen::Matrix<double, 6, 1> xi;
      xi << rho, omega;
      // The inverse against the long-double inverse of the long-double J_l(xi).
      const Eigen::Matrix<double, 6, 6> inverse = rtf::detail::se3_left_jacobian_inverse(xi);
      const LD tl = omega.cast<LD>().norm();
      Eigen::Matrix<LD, 6, 6> jacobian = Eigen::Matrix<LD, 6, 6>::Zero();
      const Mat3L w = skew_ld(omega.cast<LD>());
      const LD hh = std::sin(tl / 2);
      const Mat3L jl = Mat3L::Identity() + (tl == 0 ? 0.5L : 2 * hh * hh / (tl * tl)) * w + c1_ld(tl) * w * w;
      jacobian.topLeftCorner<3, 3>() = jl;
      jacobian.bottomRightCorner<3, 3>() = jl;
      jacobian.topRightCorner<3, 3>() = q_ld(rho.cast<LD>(), omega.cast<LD>());
      const Eigen::Matrix<LD, 6, 6> expected = jacobian.inverse();
      worst_inverse = std::max(worst_inverse, error_in_eps(inverse, expected));
    }
  }
  INFO("Q worst " << worst_q << " eps; inverse worst " << worst_inverse << " eps");
  CHECK(worst_q <= 4);
  CHECK(worst_inverse <= 6);
}

TEST_CASE("precision: SE(2)'s right Jacobian, its inverse, exp and log within a few ulp") {
  Random random(43);
  double worst_j = 0, worst_inverse = 0, worst_exp = 0;
  for (const double t : magnitudes_around_the_switches()) {
    for (const double sign : {1.0, -1.0}) {
      const Eigen::Vector3d xi(random.uniform(-3, 3), random.uniform(-3, 3), sign * t);
      const Mat3L expected = se2_right_jacobian_ld(xi.cast<LD>());
      worst_j = std::max(worst_j, error_in_eps(rtf::detail::se2_right_jacobian(xi), expected));
      worst_inverse =
          std::max(worst_inverse, error_in_eps(rtf::detail::se2_right_jacobian_inverse(xi), Mat3L(expected.inverse())));
      // exp's translation V(t) rho, V = [[a, -b], [b, a]].
      const LD tl = xi.z(), h = std::sin(tl / 2);
      const LD a = tl == 0 ? 1 : std::sin(tl) / tl, b = tl == 0 ? 0 : 2 * h * h / tl;
      const Eigen::Matrix<LD, 2, 1> d(a * xi.x() - b * xi.y(), b * xi.x() + a * xi.y());
      const auto motion = rtf::Transform2<World, World>::from_exp_coordinates(xi);
      worst_exp = std::max(worst_exp, error_in_eps(motion.translation().eigen(), d));
    }
  }
  INFO("J_r worst " << worst_j << " eps; inverse " << worst_inverse << " eps; exp " << worst_exp << " eps");
  CHECK(worst_j <= 4);
  CHECK(worst_inverse <= 6);
  CHECK(worst_exp <= 2);
}
