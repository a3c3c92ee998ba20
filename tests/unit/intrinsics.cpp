// Tests for rtf/camera/intrinsics.hpp and rtf/camera/pixel.hpp.
#include <rtf/camera/intrinsics.hpp>

#include <cmath>
#include <limits>
#include <sstream>

#include "catch.hpp"
#include "rtf_test.hpp"

using namespace rtf_test;
using Catch::Matchers::ContainsSubstring;
using K = rtf::Intrinsics<double>;

TEST_CASE("intrinsics: from_focal is the lecture's K with f k on the diagonal and x0, y0 the principal point") {
  const double f = 8.0, k = 100.0, x0 = 320.0, y0 = 240.0;  // 8 mm, 100 px/mm
  const K intrinsics = K::from_focal(f, k, x0, y0);
  Eigen::Matrix3d expected;
  expected << f * k, 0, x0, 0, f * k, y0, 0, 0, 1;
  CHECK(intrinsics.matrix() == expected);
  // Mapping 3: x = k u + x0 with u = f X^c / Z^c (mapping 2).
  const double xc = 0.3, yc = -0.2, zc = 2.0;
  const double u = f * xc / zc, v = f * yc / zc;
  const rtf::Pixel<double> p = intrinsics.to_pixel(xc / zc, yc / zc);
  CHECK(p.u() == Approx(k * u + x0));
  CHECK(p.v() == Approx(k * v + y0));
}

TEST_CASE("intrinsics: the closed-form inverse is K^-1, skew included") {
  Random random;
  for (int i = 0; i < 100; ++i) {
    const K k(random.uniform(100, 2000), random.uniform(100, 2000), random.uniform(0, 1000), random.uniform(0, 1000),
              random.uniform(-10, 10));
    CHECK(max_abs_diff(k.inverse_matrix() * k.matrix(), Eigen::Matrix3d::Identity()) < 1e-14);
    const rtf::Pixel<double> px(random.uniform(0, 1000), random.uniform(0, 1000));
    const Eigen::Vector2d n = k.to_normalized(px);
    CHECK(k.to_pixel(n.x(), n.y()).is_approx(px, 1e-10));
    const Eigen::Vector3d h = k.inverse_matrix() * Eigen::Vector3d(px.u(), px.v(), 1);
    CHECK(max_abs_diff(h.head<2>(), n) < 1e-15);
  }
}

TEST_CASE("intrinsics: degenerate parameters are rejected") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(K(0, 500, 320, 240), ContainsSubstring("focal lengths must be positive"));
  CHECK_THROWS_WITH(K(500, -1, 320, 240), ContainsSubstring("fy = -1"));
  CHECK_THROWS_AS(K(nan, 500, 320, 240), rtf::InvalidArgument);
  CHECK_THROWS_AS(K(500, 500, std::numeric_limits<double>::infinity(), 240), rtf::InvalidArgument);
  CHECK_THROWS_AS(K::from_focal(8, 0, 320, 240), rtf::InvalidArgument);
  Eigen::Matrix3d not_upper = K(500, 500, 320, 240).matrix();
  not_upper(1, 0) = 3;
  CHECK_THROWS_WITH(K::from_matrix(not_upper), ContainsSubstring("upper triangular"));
  CHECK(K::from_matrix(K(500, 600, 320, 240, 2).matrix()).is_approx(K(500, 600, 320, 240, 2)));
}

TEST_CASE("pixel: coordinates, validity and printing") {
  const rtf::Pixel<double> p(12.5, 7.0);
  CHECK(p.u() == 12.5);
  CHECK(p.v() == 7.0);
  CHECK(p.is_valid());
  CHECK_FALSE(rtf::Pixel<double>::invalid().is_valid());
  std::ostringstream os;
  os << p;
  CHECK(os.str() == "Pixel(12.5, 7)");
}

TEST_CASE("intrinsics: cast to float and back, equality") {
  const K k(500.5, 501.25, 320.125, 240.5, 0.75);
  const rtf::Intrinsics<float> f = k.cast<float>();
  CHECK(f.fx() == 500.5f);
  CHECK(f.skew() == 0.75f);
  CHECK(f.cast<double>() == k);
  CHECK(k != K(500.5, 501.25, 320.125, 240.5));
}
