// Tests for rtf/rotation2.hpp: SO(2), its angle, composition, checks and application.
#include <rtf/interpolation.hpp>
#include <rtf/rotation2.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <sstream>
#include <type_traits>

#include "catch.hpp"
#include "rtf_test.hpp"

using namespace rtf_test;
using Catch::Matchers::ContainsSubstring;
using R2 = rtf::Rotation2<World, Body>;

namespace {
Eigen::Matrix2d lecture_r2(double t) {
  Eigen::Matrix2d m;
  m << std::cos(t), -std::sin(t), std::sin(t), std::cos(t);
  return m;
}
}  // namespace

TEST_CASE("rotation2: from_angle is the lecture's R_theta and angle() inverts it") {
  for (double t : {0.0, 1e-12, 0.3, pi / 2, 2.0, pi - 1e-9, pi, -pi / 3, -pi + 1e-9}) {
    const R2 r = R2::from_angle(t);
    CHECK(max_abs_diff(r.matrix(), lecture_r2(t)) == 0.0);
    CHECK(std::abs(r.angle() - t) < 1e-15);
    CHECK(R2::exp(r.angle()) == r);
  }
  // Angles wrap into (-pi, pi].
  CHECK(R2::from_angle(3 * pi / 2).angle() == Approx(-pi / 2));
  CHECK(R2::from_angle(-pi).angle() == Approx(pi));
  CHECK(R2::from_angle(-pi).angle() > 0);
}

TEST_CASE("rotation2: composition adds the angles, inverse negates them") {
  Random random;
  for (int i = 0; i < 1000; ++i) {
    const double a = random.angle(), b = random.angle();
    const rtf::Rotation2<World, Camera> ab = R2::from_angle(a) * rtf::Rotation2<Body, Camera>::from_angle(b);
    CHECK(std::abs(std::remainder(ab.angle() - (a + b), 2 * pi)) < 1e-14);
    CHECK(max_abs_diff(ab.matrix(), lecture_r2(a) * lecture_r2(b)) < 1e-15);
    const rtf::Rotation2<Body, World> inv = R2::from_angle(a).inverse();
    CHECK(std::abs(std::remainder(inv.angle() + a, 2 * pi)) < 1e-15);
    CHECK((R2::from_angle(a) * inv).is_approx(rtf::Rotation2<World, World>(), 1e-15));
  }
}

TEST_CASE("rotation2: it rotates plane vectors and points counter-clockwise") {
  const R2 quarter = R2::from_angle(pi / 2);
  const rtf::Vector2<World> v = quarter * rtf::Vector2<Body>(1, 0);
  CHECK(v.is_approx(rtf::Vector2<World>(0, 1), 1e-16));
  const rtf::Point2<World> p = quarter * rtf::Point2<Body>(2, 1);
  CHECK(p.is_approx(rtf::Point2<World>(-1, 2), 1e-15));
}

TEST_CASE("rotation2: checked construction rejects non-rotations with the defect named") {
  CHECK(R2::from_matrix(lecture_r2(0.4)).matrix() == lecture_r2(0.4));
  Eigen::Matrix2d reflection;
  reflection << 1, 0, 0, -1;
  CHECK_THROWS_WITH(R2::from_matrix(reflection), ContainsSubstring("reflection"));
  Eigen::Matrix2d scaled = 1.01 * lecture_r2(0.4);
  CHECK_THROWS_WITH(R2::from_matrix(scaled), ContainsSubstring("not orthonormal"));
  CHECK_FALSE(R2::try_from_matrix(scaled).has_value());
  Eigen::Matrix2d with_nan = lecture_r2(0.4);
  with_nan(0, 1) = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(R2::from_matrix(with_nan), ContainsSubstring("NaN or Inf"));
  CHECK_THROWS_AS(R2::from_angle(std::numeric_limits<double>::infinity()), rtf::InvalidArgument);
  CHECK(std::isnan(R2::exp(std::numeric_limits<double>::quiet_NaN()).matrix()(0, 0)));
  // nearest() repairs, and refuses a matrix with no rotation part.
  CHECK(R2::nearest(scaled).is_approx(R2::from_angle(0.4), 1e-15));
  CHECK_THROWS_AS(R2::nearest(Eigen::Matrix2d::Zero()), rtf::InvalidArgument);
}

TEST_CASE("rotation2: slerp follows the shorter arc") {
  const R2 a = R2::from_angle(3.0), b = R2::from_angle(-3.0);  // 0.28 rad apart across pi
  CHECK(std::abs(std::remainder(rtf::slerp(a, b, 0.5).angle() - pi, 2 * pi)) < 1e-14);
  CHECK(rtf::slerp(a, b, 0.0).is_approx(a, 1e-15));
  CHECK(rtf::slerp(a, b, 1.0).is_approx(b, 1e-14));
  CHECK_THROWS_AS(rtf::slerp(a, b, std::numeric_limits<double>::quiet_NaN()), rtf::InvalidArgument);
}

TEST_CASE("rotation2: conversions, relabel, cast, printing, size") {
  const R2 r = R2::from_angle(0.25);
  CHECK(static_cast<Eigen::Rotation2Dd>(r).angle() == Approx(0.25));
  CHECK(R2(Eigen::Rotation2Dd(0.25)).is_approx(r, 1e-16));
  CHECK(r.relabel<Camera, Link>().matrix() == r.matrix());
  CHECK(r.cast<float>().angle() == Approx(0.25f));
  CHECK(r.normalized().is_approx(r, 1e-16));
  std::ostringstream os;
  os << r;
  CHECK(os.str() == "Rotation2<World, Body>(0.25 rad)");
  STATIC_REQUIRE(sizeof(R2) == sizeof(Eigen::Matrix2d));
}

TEST_CASE("rotation2: plane vectors and points follow the 3-D rules") {
  const rtf::Point2<World> p(1, 2), q(4, 6);
  const rtf::Vector2<World> d = q - p;
  STATIC_REQUIRE(std::is_same_v<decltype(q - p), rtf::Vector2<World>>);
  CHECK(d == rtf::Vector2<World>(3, 4));
  CHECK(d.norm() == Approx(5));
  CHECK(p + d == q);
  CHECK(d + p == q);
  CHECK(q - d == p);
  CHECK(d.cross(rtf::Vector2<World>(0, 1)) == Approx(3));
  CHECK(d.perpendicular() == rtf::Vector2<World>(-4, 3));
  CHECK(d.dot(d.perpendicular()) == 0);
  CHECK(2 * d == rtf::Vector2<World>(6, 8));
  std::ostringstream os;
  os << p << " " << d;
  CHECK(os.str() == "Point2<World>(1, 2) Vector2<World>(3, 4)");
  STATIC_REQUIRE(sizeof(rtf::Point2<World>) == sizeof(Eigen::Vector2d));
}
