// Tests for rtf/transform2.hpp and the plane motions of rtf/motion.hpp: SE(2) and the
// lecture's rotation about an arbitrary point.
#include <rtf/motion.hpp>
#include <rtf/transform2.hpp>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>

#include "catch.hpp"
#include "rtf_test.hpp"

using namespace rtf_test;
using Catch::Matchers::ContainsSubstring;
using T2 = rtf::Transform2<World, Body>;

namespace {
Eigen::Matrix3d homogeneous2(double angle, double x, double y) {
  Eigen::Matrix3d m;
  m << std::cos(angle), -std::sin(angle), x, std::sin(angle), std::cos(angle), y, 0, 0, 1;
  return m;
}
template <class To, class From>
rtf::Transform2<To, From> random_transform2(Random& random) {
  return rtf::Transform2<To, From>(rtf::Rotation2<To, From>::from_angle(random.angle()),
                                   rtf::Vector2<To>(random.uniform(-10, 10), random.uniform(-10, 10)));
}
}  // namespace

TEST_CASE("transform2: matrix() is the homogeneous R d 0 0 1 and composition multiplies the matrices") {
  Random random;
  for (int i = 0; i < 200; ++i) {
    const auto a = random_transform2<World, Body>(random);
    const auto b = random_transform2<Body, Camera>(random);
    CHECK(max_abs_diff(a.matrix(), homogeneous2(a.rotation().angle(), a.translation().x(), a.translation().y())) <
          1e-14);
    const rtf::Transform2<World, Camera> ab = a * b;
    CHECK(max_abs_diff(ab.matrix(), a.matrix() * b.matrix()) < 1e-13);
    const rtf::Point2<Camera> p(random.uniform(-5, 5), random.uniform(-5, 5));
    CHECK((ab * p).is_approx(a * (b * p), 1e-13));
  }
}

TEST_CASE("transform2: the inverse is R^T, -R^T d and undoes the map") {
  Random random;
  for (int i = 0; i < 200; ++i) {
    const auto t = random_transform2<World, Body>(random);
    const rtf::Transform2<Body, World> inv = t.inverse();
    CHECK(max_abs_diff(inv.matrix(), t.matrix().inverse()) < 1e-13);
    CHECK((t * inv).is_approx(rtf::Transform2<World, World>(), 1e-13));
  }
}

TEST_CASE("transform2: points move under translation, vectors do not") {
  const auto shift = rtf::trans<World>(1.5, -2.0);
  STATIC_REQUIRE(std::is_same_v<decltype(shift), const rtf::Transform2<World, World>>);
  CHECK(shift * rtf::Point2<World>(1, 1) == rtf::Point2<World>(2.5, -1));
  CHECK(shift * rtf::Vector2<World>(1, 1) == rtf::Vector2<World>(1, 1));
  CHECK(rtf::trans<World>(Eigen::Vector2d(1.5, -2.0)) == shift);
  CHECK(rtf::trans(rtf::Vector2<World>(1.5, -2.0)) == shift);
}

TEST_CASE("transform2: the lecture's rotation about a point, C = T_x,y R_theta T_-x,-y") {
  for (double theta : {0.0, 0.4, 2.0, -1.1}) {
    const double x = 3.0, y = -1.5, c = std::cos(theta), s = std::sin(theta);
    // The explicit product of the three lecture matrices.
    Eigen::Matrix3d t_xy = Eigen::Matrix3d::Identity(), t_back = Eigen::Matrix3d::Identity();
    t_xy.topRightCorner<2, 1>() << x, y;
    t_back.topRightCorner<2, 1>() << -x, -y;
    const Eigen::Matrix3d product = t_xy * homogeneous2(theta, 0, 0) * t_back;
    // Its closed form.
    Eigen::Matrix3d closed;
    closed << c, -s, x - c * x + s * y, s, c, y - s * x - c * y, 0, 0, 1;
    CHECK(max_abs_diff(product, closed) < 1e-15);
    // rtf as one function and as the typed product.
    const auto one = rtf::rot_about_point(rtf::Point2<World>(x, y), theta);
    CHECK(max_abs_diff(one.matrix(), closed) < 1e-15);
    const auto typed = rtf::trans<World>(x, y) * rtf::rot<World>(theta) * rtf::trans<World>(-x, -y);
    CHECK(max_abs_diff(typed.matrix(), closed) < 1e-15);
    CHECK((one * rtf::Point2<World>(x, y)).is_approx(rtf::Point2<World>(x, y), 1e-15));
  }
}

TEST_CASE("transform2: rot<F>(angle) is the lecture's R_theta") {
  const auto r = rtf::rot<World>(0.7);
  STATIC_REQUIRE(std::is_same_v<decltype(r), const rtf::Rotation2<World, World>>);
  CHECK(max_abs_diff(rtf::Transform2<World, World>(r).matrix(), homogeneous2(0.7, 0, 0)) == 0.0);
}

TEST_CASE("transform2: from_matrix rejects a bad last row, a non-rotation block and NaN") {
  CHECK(T2::from_matrix(homogeneous2(0.3, 1, 2)).matrix() == homogeneous2(0.3, 1, 2));
  Eigen::Matrix3d bad_row = homogeneous2(0.3, 1, 2);
  bad_row(2, 0) = 0.5;
  CHECK_THROWS_WITH(T2::from_matrix(bad_row), ContainsSubstring("last row"));
  Eigen::Matrix3d scaled = homogeneous2(0.3, 1, 2);
  scaled.topLeftCorner<2, 2>() *= 2;
  CHECK_THROWS_WITH(T2::from_matrix(scaled), ContainsSubstring("rotation block"));
  CHECK_FALSE(T2::try_from_matrix(scaled).has_value());
  Eigen::Matrix3d with_nan = homogeneous2(0.3, 1, 2);
  with_nan(0, 2) = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(T2::from_matrix(with_nan), ContainsSubstring("NaN or Inf"));
}

TEST_CASE("transform2: printing, relabel, cast and size") {
  std::ostringstream os;
  os << rtf::trans<World>(2.0, 0.0);
  CHECK_THAT(os.str(), ContainsSubstring("Transform2<World, World>"));
  CHECK_THAT(os.str(), ContainsSubstring("[1, 0, 2]"));
  const T2 t = rtf::rot_about_point(rtf::Point2<World>(1, 2), 0.5).relabel<World, Body>();
  CHECK(t.relabel<Camera, Link>().matrix() == t.matrix());
  CHECK(max_abs_diff(t.cast<float>().matrix().cast<double>(), t.matrix()) < 1e-6);
  CHECK(t.normalized().is_approx(t, 1e-15));
  STATIC_REQUIRE(sizeof(T2) == sizeof(Eigen::Matrix2d) + sizeof(Eigen::Vector2d));
}
