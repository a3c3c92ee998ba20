// Tests for rtf/projective/homogeneous.hpp: (x, y, w) <-> (x/w, y/w) and points at infinity.
#include <rtf/projective/homogeneous.hpp>

#include <cmath>
#include <limits>

#include "catch.hpp"
#include "rtf_test.hpp"

using namespace rtf_test;
using Catch::Matchers::ContainsSubstring;
using H2 = rtf::Homogeneous2<World>;
using H3 = rtf::Homogeneous3<World>;

TEST_CASE("homogeneous: (x, y, w) <-> (x/w, y/w)") {
  const H2 h(Eigen::Vector3d(6, -4, 2));
  CHECK(h.to_point() == rtf::Point2<World>(3, -2));
  CHECK(h.w() == 2);
  CHECK(H2(rtf::Point2<World>(3, -2)).eigen() == Eigen::Vector3d(3, -2, 1));
  // Any non-zero multiple is the same point.
  CHECK(H2(Eigen::Vector3d(-3, 2, -1)).is_approx(h));
  CHECK(H3(Eigen::Vector4d(2, 4, 6, 2)).to_point() == rtf::Point<World>(1, 2, 3));
  CHECK(H3().to_point() == rtf::Point<World>(0, 0, 0));
}

TEST_CASE("homogeneous: w = 0 is a point at infinity, with no Cartesian coordinates") {
  const H2 far = H2::at_infinity(rtf::Vector2<World>(1, 2));
  CHECK(far.is_at_infinity());
  CHECK(far.direction() == rtf::Vector2<World>(1, 2));
  CHECK_THROWS_WITH(far.to_point(), ContainsSubstring("at infinity"));
  CHECK_FALSE(far.try_to_point().has_value());
  CHECK(H2(Eigen::Vector3d(1, 1, 1)).try_to_point().has_value());
  // Nearly at infinity, within a tolerance.
  CHECK(H2(Eigen::Vector3d(1, 1, 1e-14)).is_at_infinity(1e-12));
  CHECK_FALSE(H2(Eigen::Vector3d(1, 1, 1e-14)).is_at_infinity());
}

TEST_CASE("homogeneous: the zero vector and NaN are rejected") {
  CHECK_THROWS_WITH(H2(Eigen::Vector3d::Zero()), ContainsSubstring("not a point"));
  CHECK_THROWS_AS(H2::at_infinity(rtf::Vector2<World>(0, 0)), rtf::InvalidArgument);
  CHECK_THROWS_WITH(H3(Eigen::Vector4d(1, std::numeric_limits<double>::quiet_NaN(), 0, 1)), ContainsSubstring("NaN"));
}

TEST_CASE("homogeneous: normalized() is a canonical representative") {
  const H2 n = H2(Eigen::Vector3d(-3, 4, -12)).normalized();
  CHECK(n.eigen().norm() == Approx(1));
  CHECK(n.w() > 0);
  CHECK(n.to_point().is_approx(rtf::Point2<World>(0.25, -1.0 / 3), 1e-15));
  CHECK(H2::at_infinity(rtf::Vector2<World>(-2, 0)).normalized().eigen() == Eigen::Vector3d(1, 0, 0));
}

TEST_CASE("homogeneous: cast and equality, exact while is_approx is up to scale") {
  const H2 h(Eigen::Vector3d(1, 2, 1));
  const H2 twice(Eigen::Vector3d(2, 4, 2));
  CHECK(h != twice);
  CHECK(h.is_approx(twice));
  CHECK(h.cast<float>().cast<double>() == h);
  CHECK(H3(Eigen::Vector4d(1, 2, 3, 0)).cast<float>().eigen() == Eigen::Vector4f(1, 2, 3, 0));
}
