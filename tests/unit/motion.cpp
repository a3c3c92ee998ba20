// Tests for rtf/motion.hpp: the basic rotations and translations and rotation about a
// line, against the lecture's matrices and coordinate equations.
#include <rtf/motion.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <string>
#include <type_traits>

#include "catch.hpp"
#include "rtf_test.hpp"

using namespace rtf_test;
using Catch::Matchers::ContainsSubstring;

TEST_CASE("motion: rot_x, rot_y, rot_z are the lecture's basic rotation matrices") {
  for (double t : {0.0, 0.1, -0.7, 1.5707963267948966, 2.9, -pi}) {
    CHECK(max_abs_diff(rtf::rot_x<World>(t).matrix(), lecture_rx(t)) == 0.0);
    CHECK(max_abs_diff(rtf::rot_y<World>(t).matrix(), lecture_ry(t)) == 0.0);
    CHECK(max_abs_diff(rtf::rot_z<World>(t).matrix(), lecture_rz(t)) == 0.0);
  }
}

TEST_CASE("motion: basic rotations follow the lecture's coordinate equations") {
  const double t = 0.8, c = std::cos(t), s = std::sin(t);
  const rtf::Point<World> p(0.3, -1.2, 2.5);
  const double x = p.x(), y = p.y(), z = p.z();
  // About x: y' = y c - z s, z' = y s + z c, x' = x.
  const auto px = rtf::rot_x<World>(t) * p;
  CHECK(px.x() == x);
  CHECK(px.y() == Approx(y * c - z * s));
  CHECK(px.z() == Approx(y * s + z * c));
  // About y: z' = z c - x s, x' = z s + x c, y' = y (the text's equations; the slide's
  // printed 4x4 is a z rotation and is wrong, see the errata).
  const auto py = rtf::rot_y<World>(t) * p;
  CHECK(py.z() == Approx(z * c - x * s));
  CHECK(py.x() == Approx(z * s + x * c));
  CHECK(py.y() == y);
  // About z: x' = x c - y s, y' = x s + y c, z' = z.
  const auto pz = rtf::rot_z<World>(t) * p;
  CHECK(pz.x() == Approx(x * c - y * s));
  CHECK(pz.y() == Approx(x * s + y * c));
  CHECK(pz.z() == z);
}

TEST_CASE("motion: the homogeneous basic transformations Rot and Trans") {
  // Lecture, "Basic Homogeneous Transformations"; its X-axis slide lacks the last column.
  const double a = 0.6;
  Eigen::Matrix4d rot_x4 = Eigen::Matrix4d::Identity();
  rot_x4.topLeftCorner<3, 3>() = lecture_rx(a);
  CHECK(max_abs_diff(rtf::Transform<World, World>(rtf::rot_x<World>(a)).matrix(), rot_x4) == 0.0);
  Eigen::Matrix4d trans_y4 = Eigen::Matrix4d::Identity();
  trans_y4(1, 3) = 2.5;
  CHECK(rtf::trans_y<World>(2.5).matrix() == trans_y4);
  CHECK(rtf::trans_x<World>(1.0).translation() == rtf::Vector<World>(1, 0, 0));
  CHECK(rtf::trans_z<World>(-3.0).translation() == rtf::Vector<World>(0, 0, -3));
  CHECK(rtf::trans<World>(Eigen::Vector3d(1, 2, 3)).translation() == rtf::Vector<World>(1, 2, 3));
  CHECK(rtf::trans(rtf::Vector<Body>(1, 2, 3)).rotation().matrix() == Eigen::Matrix3d::Identity());
}

TEST_CASE("motion: basic motions are endomorphisms of the frame they are written in") {
  STATIC_REQUIRE(std::is_same_v<decltype(rtf::rot_x<Body>(0.1)), rtf::Rotation<Body, Body>>);
  STATIC_REQUIRE(
      std::is_same_v<decltype(rtf::rot_y(0.1f)), rtf::Rotation<rtf::DefaultFrame, rtf::DefaultFrame, float>>);
  STATIC_REQUIRE(std::is_same_v<decltype(rtf::trans_z<World>(1.0)), rtf::Transform<World, World>>);
  STATIC_REQUIRE(std::is_same_v<decltype(rtf::rot(rtf::Vector<Link>(1, 0, 0), 0.2)), rtf::Rotation<Link, Link>>);
}

TEST_CASE("motion: rot(axis, angle) is the lecture's R_k,theta") {
  Random random;
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d k = random.vector().normalized();
    const double t = random.angle();
    const double c = std::cos(t), s = std::sin(t), v = 1 - c;
    Eigen::Matrix3d expected;
    // clang-format off: one matrix row per line
    expected << k.x() * k.x() * v + c, k.x() * k.y() * v - k.z() * s, k.x() * k.z() * v + k.y() * s,
        k.x() * k.y() * v + k.z() * s, k.y() * k.y() * v + c, k.y() * k.z() * v - k.x() * s,
        k.x() * k.z() * v - k.y() * s, k.y() * k.z() * v + k.x() * s, k.z() * k.z() * v + c;
    // clang-format on
    const auto r = rtf::rot<World>(k * 3.0, t);  // any length: the axis is normalized
    CHECK(max_abs_diff(r.matrix(), expected) < 1e-15);
    CHECK(max_abs_diff(r.matrix(), Eigen::AngleAxisd(t, k).toRotationMatrix()) < 1e-15);
    // The axis is fixed by the rotation.
    CHECK(max_abs_diff(r.matrix() * k, k) < 1e-15);
  }
}

TEST_CASE("motion: R_k,theta equals the lecture's Rz,a Ry,b Rz,theta Ry,-b Rz,-a") {
  const Eigen::Vector3d k = Eigen::Vector3d(1, -2, 3).normalized();
  const double t = 1.1;
  // sin a = ky / sqrt(kx^2 + ky^2), cos a = kx / sqrt(..), sin b = sqrt(kx^2 + ky^2), cos b = kz.
  const double a = std::atan2(k.y(), k.x());
  const double b = std::atan2(std::hypot(k.x(), k.y()), k.z());
  const Eigen::Matrix3d expected = lecture_rz(a) * lecture_ry(b) * lecture_rz(t) * lecture_ry(-b) * lecture_rz(-a);
  CHECK(max_abs_diff(rtf::rot<World>(k, t).matrix(), expected) < 1e-15);
}

TEST_CASE("motion: rot about a coordinate axis is the basic rotation") {
  CHECK(max_abs_diff(rtf::rot<World>(Eigen::Vector3d::UnitX(), 0.4).matrix(), lecture_rx(0.4)) < 1e-16);
  CHECK(max_abs_diff(rtf::rot<World>(Eigen::Vector3d::UnitY(), 0.4).matrix(), lecture_ry(0.4)) < 1e-16);
  CHECK(max_abs_diff(rtf::rot<World>(Eigen::Vector3d::UnitZ(), 0.4).matrix(), lecture_rz(0.4)) < 1e-16);
}

TEST_CASE("motion: a small angle keeps its relative precision") {
  // 1 - cos(1e-9) underflows to 0 in double; 2 sin^2(t/2) does not.
  const double t = 1e-9;
  const auto r = rtf::rot<World>(Eigen::Vector3d(1, 1, 0), t);
  const double expected_xx = 1 - 0.5 * t * t * 0.5;  // kx^2 v + c with kx^2 = 1/2
  CHECK(r.matrix()(0, 0) == Approx(expected_xx).epsilon(1e-15));
  CHECK(r.matrix()(0, 1) == Approx(0.5 * t * t * 0.5).epsilon(1e-6));
}

TEST_CASE("motion: rot rejects a zero or non-finite axis and a NaN or Inf angle") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(rtf::rot<World>(Eigen::Vector3d::Zero(), 0.5), ContainsSubstring("axis is zero"));
  CHECK_THROWS_AS(rtf::rot<World>(Eigen::Vector3d(nan, 0, 1), 0.5), rtf::InvalidArgument);
  CHECK_THROWS_AS(rtf::rot<World>(Eigen::Vector3d(inf, 0, 1), 0.5), rtf::InvalidArgument);
  CHECK_THROWS_WITH(rtf::rot<World>(Eigen::Vector3d::UnitX(), nan), ContainsSubstring("angle is NaN or Inf"));
  CHECK_THROWS_AS(rtf::rot<World>(Eigen::Vector3d::UnitX(), inf), rtf::InvalidArgument);
  CHECK_THROWS_AS(rtf::rot_about_line<World>(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 1.0),
                  rtf::InvalidArgument);
}

TEST_CASE("motion: the axis rotations propagate a NaN angle, as documented") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(rtf::rot_x<World>(nan).matrix().array().isNaN().any());
  CHECK(rtf::rot_y<World>(nan).matrix().array().isNaN().any());
  CHECK(rtf::rot_z<World>(nan).matrix().array().isNaN().any());
}

TEST_CASE("motion: rotation about a point in the plane, done in 3-D about a parallel axis") {
  // Lecture, "Why Homogeneous Coordinates?": C = T_x,y R_theta T_-x,-y. In 3-D: rotate
  // about the line through (x, y, 0) parallel to z.
  const double x = 2.0, y = -1.0, t = 0.7, c = std::cos(t), s = std::sin(t);
  const auto about_point = rtf::rot_about_line<World>(rtf::Point<World>(x, y, 0), rtf::Vector<World>(0, 0, 1), t);
  Eigen::Matrix4d expected;
  // clang-format off: one matrix row per line
  expected << c, -s, 0, x - c * x + s * y, s, c, 0, y - s * x - c * y, 0, 0, 1, 0, 0, 0, 0, 1;
  // clang-format on
  CHECK(max_abs_diff(about_point.matrix(), expected) < 1e-15);
  // The explicit product of the three steps.
  const auto steps = rtf::trans<World>(Eigen::Vector3d(x, y, 0)) * rtf::rot_z<World>(t) *
                     rtf::trans<World>(Eigen::Vector3d(-x, -y, 0));
  CHECK(max_abs_diff(steps.matrix(), expected) < 1e-15);
  // The pivot stays where it is.
  CHECK((about_point * rtf::Point<World>(x, y, 5)).is_approx(rtf::Point<World>(x, y, 5), 1e-15));
}

TEST_CASE("motion: rotation about an arbitrary line is translate, rotate, translate back") {
  Random random;
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d p = random.vector(), k = random.vector();
    const double t = random.angle();
    const auto h = rtf::rot_about_line<World>(p, k, t);
    const auto steps = rtf::trans<World>(p) * rtf::rot<World>(k, t) * rtf::trans<World>(Eigen::Vector3d(-p));
    CHECK(h.is_approx(steps, 1e-13));
    // Every point of the line is fixed; points off it keep their distance to it.
    const rtf::Point<World> on_line(Eigen::Vector3d(p + 0.37 * k));
    CHECK((h * on_line).is_approx(on_line, 1e-12));
    const rtf::Point<World> q(random.vector());
    const auto distance = [&](const rtf::Point<World>& x) { return (x.eigen() - p).cross(k.normalized()).norm(); };
    CHECK(distance(h * q) == Approx(distance(q)).epsilon(1e-12));
  }
}
