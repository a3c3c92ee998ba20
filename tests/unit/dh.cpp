// Tests for rtf/dh.hpp: each convention's closed form against the product of the four basic
// motions it stands for, the published arms at their zero pose against the hand-derived
// poses, and a frame tree of DH links against the chain composed by hand.
#include <rtf/detail/sin_cos.hpp>
#include <rtf/dh.hpp>
#include <rtf/motion.hpp>
#include <rtf/tree/frame_tree.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "catch.hpp"
#include "robots.hpp"
#include "rtf_test.hpp"

using namespace rtf_test;

namespace {

/// The same link as four basic motions of one frame, in the convention's order.
Eigen::Matrix4d standard_by_motions(double theta, double d, double a, double alpha) {
  return (rtf::rot_z<L0>(theta) * rtf::trans_z<L0>(d) * rtf::trans_x<L0>(a) * rtf::rot_x<L0>(alpha)).matrix();
}
Eigen::Matrix4d modified_by_motions(double alpha, double a, double theta, double d) {
  return (rtf::rot_x<L0>(alpha) * rtf::trans_x<L0>(a) * rtf::rot_z<L0>(theta) * rtf::trans_z<L0>(d)).matrix();
}

/// |got - exact| in units of the last place of the exact value rounded to Scalar, the exact
/// value taken in long double (64 bits on x86; where long double is double, libm's own value
/// is the reference and the bound below allows for its error too).
template <class Scalar>
double ulps_from(Scalar got, long double exact) {
  const auto rounded = static_cast<Scalar>(exact);
  const Scalar ulp = std::nextafter(std::abs(rounded), std::numeric_limits<Scalar>::infinity()) - std::abs(rounded);
  return static_cast<double>(std::abs(static_cast<long double>(got) - exact) / static_cast<long double>(ulp));
}
constexpr double ulp_bound = std::numeric_limits<long double>::digits > 53 ? 1.0 : 1.5;

/// The largest error in ulps of rtf's sine and cosine over these angles.
template <class Scalar, class Angles>
std::array<double, 2> worst_sin_cos(const Angles& angles) {
  std::array<double, 2> worst = {0, 0};
  for (const Scalar x : angles) {
    const rtf::detail::SinCos<Scalar> sc = rtf::detail::sin_cos(x);
    worst[0] = std::max(worst[0], ulps_from(sc.sin, std::sin(static_cast<long double>(x))));
    worst[1] = std::max(worst[1], ulps_from(sc.cos, std::cos(static_cast<long double>(x))));
  }
  return worst;
}

}  // namespace

TEST_CASE("dh: the sine and cosine of an angle are within one ulp of the exact values") {
  // Joint angles (a few turns), then wider: the reduction by multiples of pi/2 up to 2^19 pi/2.
  std::mt19937_64 rng(35);
  for (const double range : {1e-6, 0.7, 7.0, 1e3, 8e5}) {
    std::uniform_real_distribution<double> angle(-range, range);
    std::vector<double> angles(200000);
    for (double& x : angles) x = angle(rng);
    const auto worst = worst_sin_cos<double>(angles);
    INFO("angles within " << range << ": sin " << worst[0] << " ulp, cos " << worst[1] << " ulp");
    CHECK(worst[0] < ulp_bound);
    CHECK(worst[1] < ulp_bound);
    std::vector<float> floats(angles.begin(), angles.end());
    const auto worst_float = worst_sin_cos<float>(floats);
    CHECK(worst_float[0] < ulp_bound);
    CHECK(worst_float[1] < ulp_bound);
  }
  // Next to multiples of pi/2, where the reduced angle cancels to a few bits of x and the
  // second and third steps of the reduction are taken; and at the switches of the cosine's
  // correction (|y| = 0.3, 0.78125) and of the reduction (pi/4).
  std::vector<double> hard;
  for (int k = -100000; k <= 100000; k += 7) {
    double x = k * (pi / 2);
    for (int step = 0; step < 3; ++step) x = std::nextafter(x, 0.0);
    for (int step = 0; step < 7; ++step, x = std::nextafter(x, std::numeric_limits<double>::infinity())) {
      hard.push_back(x);
    }
  }
  for (const double edge : {0.3, 0.78125, pi / 4, 3 * pi / 4}) {
    double x = std::nextafter(std::nextafter(edge, 0.0), 0.0);
    for (int step = 0; step < 5; ++step, x = std::nextafter(x, 1.0)) {
      hard.push_back(x);
      hard.push_back(-x);
    }
  }
  const auto worst = worst_sin_cos<double>(hard);
  INFO("near multiples of pi/2 and the switches: sin " << worst[0] << " ulp, cos " << worst[1] << " ulp");
  CHECK(worst[0] < ulp_bound);
  CHECK(worst[1] < ulp_bound);
  // Signed zero, and what goes to libm: beyond 2^19 pi/2, Inf and NaN.
  CHECK(std::signbit(rtf::detail::sin_cos(-0.0).sin));
  CHECK(rtf::detail::sin_cos(-0.0).cos == 1.0);
  for (const double x : {823550.0, -1e6, 1e300}) {
    CHECK(rtf::detail::sin_cos(x).sin == std::sin(x));
    CHECK(rtf::detail::sin_cos(x).cos == std::cos(x));
  }
  for (const double x : {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()}) {
    CHECK(std::isnan(rtf::detail::sin_cos(x).sin));
    CHECK(std::isnan(rtf::detail::sin_cos(x).cos));
  }
}

TEST_CASE("dh: the standard link is Rot_z,theta Trans_z,d Trans_x,a Rot_x,alpha") {
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> angle(-pi, pi), length(-2.0, 2.0);
  for (int i = 0; i < 1000; ++i) {
    const double theta = angle(rng), d = length(rng), a = length(rng), alpha = angle(rng);
    const rtf::Transform<L0, L1> link = rtf::dh<L0, L1>(theta, d, a, alpha);
    CHECK(max_abs_diff(link.matrix(), standard_by_motions(theta, d, a, alpha)) < 16 * eps);
  }
}

TEST_CASE("dh: the modified link is Rot_x,alpha Trans_x,a Rot_z,theta Trans_z,d") {
  std::mt19937_64 rng(32);
  std::uniform_real_distribution<double> angle(-pi, pi), length(-2.0, 2.0);
  for (int i = 0; i < 1000; ++i) {
    const double alpha = angle(rng), a = length(rng), theta = angle(rng), d = length(rng);
    const rtf::Transform<L0, L1> link = rtf::modified_dh<L0, L1>(alpha, a, theta, d);
    CHECK(max_abs_diff(link.matrix(), modified_by_motions(alpha, a, theta, d)) < 16 * eps);
  }
}

TEST_CASE("dh: a quarter turn with offsets, by hand") {
  // theta = 90 degrees: x_1 is y_0, so a = 2 along x_1 is (0, 2) and d = 1 is along z_0.
  const rtf::Transform<L0, L1> link = rtf::dh<L0, L1>(half_pi, 1.0, 2.0, 0.0);
  Eigen::Matrix4d expected;
  expected << 0, -1, 0, 0,  //
      1, 0, 0, 2,           //
      0, 0, 1, 1,           //
      0, 0, 0, 1;
  CHECK(max_abs_diff(link.matrix(), expected) < 4 * eps);
  // Craig: alpha = 90 degrees turns z_1 onto -y_0, where d = 1 then points.
  const rtf::Transform<L0, L1> craig = rtf::modified_dh<L0, L1>(half_pi, 2.0, 0.0, 1.0);
  expected << 1, 0, 0, 2,  //
      0, 0, -1, -1,        //
      0, 1, 0, 0,          //
      0, 0, 0, 1;
  CHECK(max_abs_diff(craig.matrix(), expected) < 4 * eps);
}

TEST_CASE("dh: UR5 at its zero pose, by hand") {
  // Links 2 and 3 lie along x_0, links 4 and 6 along -y_0, link 5 along -z_0; the tool's
  // axes are the base's turned a quarter about x.
  const rtf::Transform<L0, L6> tool = standard_chain(ur5, Joints{});
  const Eigen::Vector3d p(-0.425 - 0.39225, -(0.10915 + 0.0823), 0.089159 - 0.09465);
  Eigen::Matrix3d r;
  r << 1, 0, 0,  //
      0, 0, -1,  //
      0, 1, 0;
  CHECK(max_abs_diff(tool.translation().eigen(), p) < 1e-15);
  CHECK(max_abs_diff(tool.rotation().matrix(), r) < 1e-15);
}

TEST_CASE("dh: PUMA 560 at its zero pose, by hand, in both conventions") {
  // Standard (Corke's p560): the wrist centre at (a2 + a3, -d3, d4), the tool's axes the base's.
  const rtf::Transform<L0, L6> standard = standard_chain(puma560, Joints{});
  CHECK(max_abs_diff(standard.translation().eigen(), Eigen::Vector3d(0.4318 + 0.0203, -0.15005, 0.4318)) < 1e-15);
  CHECK(max_abs_diff(standard.rotation().matrix(), Eigen::Matrix3d::Identity()) < 1e-15);
  // Modified (Craig's table): the shoulder offset d2 + d3 along +y_0, the forearm d4 up.
  const rtf::Transform<L0, L6> modified = modified_chain(puma560_modified, Joints{});
  CHECK(max_abs_diff(modified.translation().eigen(), Eigen::Vector3d(0.4318 - 0.0203, 0.2435 - 0.0934, 0.4331)) <
        1e-15);
  CHECK(max_abs_diff(modified.rotation().matrix(), Eigen::Matrix3d::Identity()) < 1e-15);
}

TEST_CASE("dh: a chain of links equals the chain of their basic motions") {
  std::mt19937_64 rng(33);
  std::uniform_real_distribution<double> joint(-pi, pi);
  for (int i = 0; i < 100; ++i) {
    Joints q;
    for (double& x : q) x = joint(rng);
    Eigen::Matrix4d by_motions = Eigen::Matrix4d::Identity();
    for (std::size_t k = 0; k < 6; ++k) {
      by_motions = by_motions * standard_by_motions(q[k] + ur5[k].theta_offset, ur5[k].d, ur5[k].a, ur5[k].alpha);
    }
    CHECK(max_abs_diff(standard_chain(ur5, q).matrix(), by_motions) < 1e-14);
    Eigen::Matrix4d craig = Eigen::Matrix4d::Identity();
    for (std::size_t k = 0; k < 6; ++k) {
      const ModifiedDhRow& l = puma560_modified[k];
      craig = craig * modified_by_motions(l.alpha, l.a, q[k] + l.theta_offset, l.d);
    }
    CHECK(max_abs_diff(modified_chain(puma560_modified, q).matrix(), craig) < 1e-14);
  }
}

TEST_CASE("dh: float links, and NaN parameters give a NaN transform") {
  const rtf::Transform<L0, L1, float> f = rtf::dh<L0, L1>(0.7f, 0.1f, 0.4f, -1.1f);
  const rtf::Transform<L0, L1> d = rtf::dh<L0, L1>(0.7, 0.1, 0.4, -1.1);
  CHECK(max_abs_diff(f.matrix().cast<double>(), d.matrix()) < 1e-6);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(rtf::dh<L0, L1>(nan, 0.1, 0.4, -1.1).matrix().hasNaN());
  CHECK(rtf::modified_dh<L0, L1>(0.3, 0.1, nan, 0.2).matrix().hasNaN());
  CHECK(rtf::dh<L0, L1>(0.3, nan, 0.4, -1.1).translation().eigen().hasNaN());
}

TEST_CASE("dh: a frame tree of DH links, updated from a joint vector, gives the chain") {
  using Arm = rtf::FrameTree<rtf::Edge<L0, L1>, rtf::Edge<L1, L2>, rtf::Edge<L2, L3>, rtf::Edge<L3, L4>,
                             rtf::Edge<L4, L5>, rtf::Edge<L5, L6>>;
  Arm arm;
  const Joints q = {0.1, -1.2, 0.8, -0.4, 1.3, 2.0};
  arm.set(rtf::dh<L0, L1>(q[0], ur5[0].d, ur5[0].a, ur5[0].alpha));
  arm.set(rtf::dh<L1, L2>(q[1], ur5[1].d, ur5[1].a, ur5[1].alpha));
  arm.set(rtf::dh<L2, L3>(q[2], ur5[2].d, ur5[2].a, ur5[2].alpha));
  arm.set(rtf::dh<L3, L4>(q[3], ur5[3].d, ur5[3].a, ur5[3].alpha));
  arm.set(rtf::dh<L4, L5>(q[4], ur5[4].d, ur5[4].a, ur5[4].alpha));
  arm.set(rtf::dh<L5, L6>(q[5], ur5[5].d, ur5[5].a, ur5[5].alpha));
  const rtf::Transform<L0, L6> chain = standard_chain(ur5, q);
  CHECK(max_abs_diff(arm.get<L0, L6>().matrix(), chain.matrix()) < 1e-15);
  CHECK(max_abs_diff(arm.get<L6, L0>().matrix(), chain.inverse().matrix()) < 1e-15);
  CHECK(max_abs_diff(arm.get<L2, L5>().matrix(), (arm.get<L2, L3>() * arm.get<L3, L4>() * arm.get<L4, L5>()).matrix()) <
        1e-15);
}

TEST_CASE("dh: a DhLink gives the same bits as dh and modified_dh") {
  std::mt19937_64 rng(34);
  std::uniform_real_distribution<double> angle(-pi, pi), length(-2.0, 2.0);
  for (int i = 0; i < 1000; ++i) {
    const double d = length(rng), a = length(rng), alpha = angle(rng), offset = angle(rng), q = angle(rng);
    const rtf::DhLink<L0, L1> standard(d, a, alpha, offset);
    CHECK(standard(q) == rtf::dh<L0, L1>(q + offset, d, a, alpha));
    const rtf::DhLink<L0, L1, double, rtf::DhConvention::modified> craig(d, a, alpha, offset);
    CHECK(craig(q) == rtf::modified_dh<L0, L1>(alpha, a, q + offset, d));
  }
  // The UR5 at a pose, link by link.
  const Joints q = {0.3, -1.1, 0.7, 0.2, -0.5, 1.9};
  const rtf::DhLink<L0, L1> l1(ur5[0].d, ur5[0].a, ur5[0].alpha);
  const rtf::DhLink<L1, L2> l2(ur5[1].d, ur5[1].a, ur5[1].alpha);
  const rtf::DhLink<L2, L3> l3(ur5[2].d, ur5[2].a, ur5[2].alpha);
  const rtf::DhLink<L3, L4> l4(ur5[3].d, ur5[3].a, ur5[3].alpha);
  const rtf::DhLink<L4, L5> l5(ur5[4].d, ur5[4].a, ur5[4].alpha);
  const rtf::DhLink<L5, L6> l6(ur5[5].d, ur5[5].a, ur5[5].alpha);
  CHECK(l1(q[0]) * l2(q[1]) * l3(q[2]) * l4(q[3]) * l5(q[4]) * l6(q[5]) == standard_chain(ur5, q));
}
