// Tests for rtf/camera/wide_angle.hpp: the unified, enhanced unified, double sphere and
// field-of-view models against their papers' formulas (tests/data/generate_wide_angle.py), their
// Jacobians, their closed-form inverses on grids, and their parameters' checks.
#include <rtf/camera/camera.hpp>
#include <rtf/camera/wide_angle.hpp>

#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "catch.hpp"
#include "reference_data.hpp"
#include "rtf_test.hpp"

using namespace rtf_test;
using V2 = Eigen::Vector2d;

namespace {

// The model's Jacobian is the derivative, and undistort inverts distort, over normalized points
// up to `reach` (tan of the largest angle off the axis).
template <class Model>
void check_model(const Model& model, double reach) {
  CAPTURE(model);
  int checked = 0;
  for (double x = -reach; x <= reach; x += reach / 8) {
    for (double y = -reach; y <= reach; y += reach / 8) {
      const V2 p(x, y);
      CAPTURE(x, y);
      const Eigen::Matrix2d j = model.jacobian(p);
      CHECK(max_abs_diff(j, numeric_lens_jacobian(model, p, 1e-6)) < 1e-8 * (1 + j.cwiseAbs().maxCoeff()));
      const V2 m = model.distort(p);
      const rtf::Undistorted<double> back = model.undistort(m);
      REQUIRE(back.converged);
      CHECK(back.iterations == 0);
      CHECK(max_abs_diff(back.point, p) < 1e-13 * (1 + p.norm()));
      // The ray the closed form gives is the point's direction.
      const Eigen::Vector3d ray = *model.unproject(m);
      CHECK(ray.normalized().isApprox(Eigen::Vector3d(x, y, 1).normalized(), 1e-14));
      ++checked;
    }
  }
  CHECK(checked == 17 * 17);
}

}  // namespace

TEST_CASE("wide angle: cameras project as the papers' formulas of the camera-frame point") {
  const auto rows = read_csv("camera_wide_angle.csv");
  REQUIRE(rows.size() == 1200);
  int per_model[4] = {};
  for (const auto& row : rows) {
    std::vector<double> v;
    for (const auto& cell : row) v.push_back(std::stod(cell));
    CAPTURE(row[0], row[1]);
    const rtf::Intrinsics<double> k(v[2], v[3], v[4], v[5]);
    const rtf::Transform<Camera, World> identity;
    const rtf::Point<World> point(v[8], v[9], v[10]);
    const rtf::Pixel<double> expected(v[11], v[12]);
    const V2 truth(v[8] / v[10], v[9] / v[10]);
    rtf::Pixel<double> px;
    rtf::Undistorted<double> back{};
    const int model = static_cast<int>(v[1]);
    ++per_model[model];
    if (model == 0) {
      const rtf::Camera camera(k, identity, rtf::Unified<double>(v[6]));
      px = camera.project(point);
      back = camera.undistort(expected);
    } else if (model == 1) {
      const rtf::Camera camera(k, identity, rtf::ExtendedUnified<double>(v[6], v[7]));
      px = camera.project(point);
      back = camera.undistort(expected);
    } else if (model == 2) {
      const rtf::Camera camera(k, identity, rtf::DoubleSphere<double>(v[6], v[7]));
      px = camera.project(point);
      back = camera.undistort(expected);
    } else {
      const rtf::Camera camera(k, identity, rtf::FieldOfView<double>(v[6]));
      px = camera.project(point);
      back = camera.undistort(expected);
    }
    CHECK(std::abs(px.u() - expected.u()) < 1e-9);
    CHECK(std::abs(px.v() - expected.v()) < 1e-9);
    REQUIRE(back.converged);
    CHECK(max_abs_diff(back.point, truth) < 1e-12 * (1 + truth.norm()));
  }
  CHECK(per_model[0] == 300);
  CHECK(per_model[1] == 300);
  CHECK(per_model[2] == 300);
  CHECK(per_model[3] == 300);
}

TEST_CASE("wide angle: Jacobians are the derivatives and the closed forms invert the models, to 80 degrees") {
  const double reach = std::tan(80 * 3.14159265358979323846 / 180);
  check_model(rtf::Unified<double>(0.8), reach);
  check_model(rtf::Unified<double>(1.6), reach);
  check_model(rtf::ExtendedUnified<double>(0.6, 1.1), reach);
  check_model(rtf::ExtendedUnified<double>(0.4, 0.7), reach);
  check_model(rtf::DoubleSphere<double>(-0.2, 0.6), reach);
  check_model(rtf::DoubleSphere<double>(0.3, 0.5), reach);
  check_model(rtf::FieldOfView<double>(0.9), reach);
  check_model(rtf::FieldOfView<double>(2.5), reach);
  check_model(rtf::FieldOfView<double>(1e-9), reach);
}

TEST_CASE("wide angle: the field-of-view model near its axis, where its series takes over") {
  // s = g atan(u) / u with u = a r, a = 2 tan(omega / 2), g = a / omega; g itself below
  // u = 1e-8, where atan(u) / u rounds to 1.
  const double omega = 1.1;
  const rtf::FieldOfView<double> fov(omega);
  const double a = 2 * std::tan(omega / 2);
  const double g = a / omega;
  for (const double u : {0.0, 1e-12, 0.99e-8, 1.01e-8, 1e-6, 1e-3}) {
    CAPTURE(u);
    const V2 p(u / a * 0.6, u / a * 0.8);
    const long double ul = static_cast<long double>(u);
    const long double expected =
        u == 0 ? static_cast<long double>(g) : static_cast<long double>(g) * std::atan(ul) / ul;
    const V2 m = fov.distort(p);
    CHECK(std::abs(static_cast<long double>(m.x()) - expected * static_cast<long double>(p.x())) <=
          4 * std::numeric_limits<double>::epsilon() * std::abs(m.x()) + 1e-300);
    // The Jacobian tends to s I, with 2 s' n n^T continuous through the switch.
    const Eigen::Matrix2d j = fov.jacobian(p);
    const double s = static_cast<double>(expected);
    const double slope = -g * a * a / 3;  // the limit of s' = ds / dr^2
    CHECK(std::abs(j(0, 0) - (s + 2 * slope * p.x() * p.x())) < 1e-12 * s);
    CHECK(std::abs(j(0, 1) - 2 * slope * p.x() * p.y()) < 1e-12 * s + 1e-9 * std::abs(2 * slope * p.x() * p.y()));
  }
  // The limit omega -> 0 is the pinhole, its ray the normalized point.
  const rtf::FieldOfView<double> pinhole;
  CHECK(pinhole.distort(V2(2, -3)) == V2(2, -3));
  CHECK(*pinhole.unproject(V2(2, -3)) == Eigen::Vector3d(2, -3, 1));
  CHECK(pinhole.omega() == 0);
}

TEST_CASE("wide angle: at their pinhole parameters the models are the identity") {
  for (const V2& p : {V2(0.3, -0.2), V2(-2, 1.5), V2(0, 0)}) {
    CHECK(rtf::Unified<double>().distort(p) == p);
    CHECK(rtf::ExtendedUnified<double>().distort(p) == p);
    CHECK(rtf::DoubleSphere<double>().distort(p) == p);
    CHECK(rtf::DoubleSphere<double>().jacobian(p).isApprox(Eigen::Matrix2d::Identity(), 1e-15));
    CHECK(rtf::FieldOfView<double>().distort(p) == p);
    CHECK(rtf::FieldOfView<double>().jacobian(p) == Eigen::Matrix2d::Identity());
  }
}

TEST_CASE("wide angle: a distorted point outside the model's image, or behind the camera plane, does not converge") {
  // EUCM with alpha > 1/2 images the half space z > 0 inside |m| < 1 / (alpha sqrt(beta)).
  const rtf::ExtendedUnified<double> eucm(0.7, 1.2);
  const rtf::Undistorted<double> outside = eucm.undistort(V2(5, 0));
  CHECK_FALSE(outside.converged);
  CHECK(outside.residual == std::numeric_limits<double>::infinity());
  // The unified model with xi > 1 images points behind the plane z = 0: their normalized point
  // does not exist.
  const rtf::Unified<double> fisheye(1.5);
  const Eigen::Vector3d behind(1, 0, -0.2);
  const V2 m = behind.head<2>() / (behind.z() + 1.5 * behind.norm());
  REQUIRE(fisheye.unproject(m));
  CHECK(fisheye.unproject(m)->normalized().isApprox(behind.normalized(), 1e-14));
  CHECK_FALSE(fisheye.undistort(m).converged);
  // The field-of-view model images the half space z > 0 inside |m| < pi / (2 omega).
  const rtf::FieldOfView<double> fov(1.2);
  CHECK_FALSE(fov.unproject(V2(1.31, 0)));
  CHECK_FALSE(fov.undistort(V2(0, -1.31)).converged);
  REQUIRE(fov.unproject(V2(1.30, 0)));
  CHECK(fov.undistort(V2(1.30, 0)).converged);
  // NaN in, not converged, residual NaN.
  CHECK(std::isnan(fisheye.undistort(V2(std::nan(""), 0)).residual));
  CHECK_THROWS_AS(fisheye.undistort(V2(0.1, 0), rtf::UndistortOptions<double>{-1, 20}), rtf::InvalidArgument);
}

TEST_CASE("wide angle: parameters outside the models' ranges are refused, by name") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(rtf::Unified<double>(-0.1), "rtf::Unified: xi must be finite and >= 0");
  CHECK_THROWS_WITH(rtf::Unified<double>(nan), "rtf::Unified: xi must be finite and >= 0");
  CHECK_THROWS_WITH((rtf::ExtendedUnified<double>(1.5, 1)), "rtf::ExtendedUnified: alpha must be in [0, 1]");
  CHECK_THROWS_WITH((rtf::ExtendedUnified<double>(0.5, 0)), "rtf::ExtendedUnified: beta must be finite and > 0");
  CHECK_THROWS_WITH((rtf::DoubleSphere<double>(1, 0.5)), "rtf::DoubleSphere: xi must be in (-1, 1)");
  CHECK_THROWS_WITH((rtf::DoubleSphere<double>(0, -0.1)), "rtf::DoubleSphere: alpha must be in [0, 1]");
  CHECK_FALSE(rtf::DoubleSphere<double>::try_from_coefficients(0, nan));
  CHECK(rtf::DoubleSphere<double>::try_from_coefficients(-0.2, 0.6) == rtf::DoubleSphere<double>(-0.2, 0.6));
  CHECK(rtf::ExtendedUnified<double>::try_from_coefficients(0.6, 1.1) == rtf::ExtendedUnified<double>(0.6, 1.1));
  CHECK(rtf::Unified<double>::try_from_coefficients(0.9) != rtf::Unified<double>(0.8));
  CHECK_THROWS_WITH(rtf::FieldOfView<double>(-0.1), "rtf::FieldOfView: omega must be finite and in [0, pi)");
  CHECK_THROWS_WITH(rtf::FieldOfView<double>(3.1416), "rtf::FieldOfView: omega must be finite and in [0, pi)");
  CHECK_THROWS_WITH(rtf::FieldOfView<double>(nan), "rtf::FieldOfView: omega must be finite and in [0, pi)");
  CHECK(rtf::FieldOfView<double>::try_from_coefficients(3.14159) == rtf::FieldOfView<double>(3.14159));
  CHECK_FALSE(rtf::FieldOfView<double>::try_from_coefficients(std::numeric_limits<double>::infinity()));
  CHECK(rtf::FieldOfView<double>(0.9).coefficients() == std::array<double, 1>{0.9});
}

TEST_CASE("wide angle: models print, cast, and name the camera's type") {
  std::ostringstream os;
  os << rtf::Unified<double>(0.9) << "; " << rtf::ExtendedUnified<double>(0.6, 1.1) << "; "
     << rtf::DoubleSphere<double>(-0.2, 0.6) << "; " << rtf::FieldOfView<double>(0.9);
  CHECK(os.str() ==
        "Unified(xi 0.9); ExtendedUnified(alpha 0.6, beta 1.1); DoubleSphere(xi -0.2, alpha 0.6); FieldOfView(omega "
        "0.9)");
  CHECK(rtf::FieldOfView<double>(0.9).cast<float>() == rtf::FieldOfView<float>(0.9f));
  const rtf::Camera camera(rtf::Intrinsics<double>(400, 400, 320, 240), rtf::Transform<Camera, World>(),
                           rtf::DoubleSphere<double>(-0.2, 0.6));
  STATIC_REQUIRE(std::is_same_v<decltype(camera), const rtf::Camera<Camera, World, rtf::DoubleSphere<double>>>);
  const auto small = camera.cast<float>();
  STATIC_REQUIRE(std::is_same_v<decltype(small), const rtf::Camera<Camera, World, rtf::DoubleSphere<float>>>);
  CHECK(small.distortion().alpha == 0.6f);
  CHECK(small.project(rtf::Point<World, float>(0.5f, 0.2f, 1))
            .cast<double>()
            .is_approx(camera.project(rtf::Point<World>(0.5, 0.2, 1)), 1e-5));
  // A point 80 degrees off the axis projects, and its ray comes back.
  const rtf::Point<World> wide(std::sin(1.4), 0, std::cos(1.4));
  const rtf::Ray<World> ray = camera.ray(camera.project(wide));
  CHECK(ray.direction.is_approx(wide - rtf::Point<World>(0, 0, 0), 1e-12));
}
