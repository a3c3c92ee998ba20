// Tests for rtf/camera/distortion.hpp and distorted cameras: OpenCV's radial-tangential and
// fisheye models, their Jacobians, their inverses over the image, and OpenCV's own numbers.
#include <rtf/camera/camera.hpp>
#include <rtf/camera/distortion.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <type_traits>
#include <vector>

#include "catch.hpp"
#include "reference_data.hpp"
#include "rtf_test.hpp"

using Catch::Matchers::ContainsSubstring;
using namespace rtf_test;
using V2 = Eigen::Vector2d;

namespace {
rtf::RadialTangential<double> sample_radtan() { return {-0.28, 0.07, 8e-4, -5e-4, -0.006}; }
rtf::Fisheye<double> sample_fisheye() { return {0.03, -0.012, 0.004, -0.001}; }
}  // namespace

TEST_CASE("distortion: radial-tangential is OpenCV's formula") {
  const auto m = sample_radtan();
  const double x = 0.31, y = -0.22, r2 = x * x + y * y;
  const double radial = 1 + m.k1 * r2 + m.k2 * r2 * r2 + m.k3 * r2 * r2 * r2;
  const V2 expected(x * radial + 2 * m.p1 * x * y + m.p2 * (r2 + 2 * x * x),
                    y * radial + m.p1 * (r2 + 2 * y * y) + 2 * m.p2 * x * y);
  CHECK(max_abs_diff(m.distort(V2(x, y)), expected) < 1e-16);
  CHECK(rtf::RadialTangential<double>{}.distort(V2(x, y)) == V2(x, y));
}

TEST_CASE("distortion: radial-tangential errs by at most 2.5 units of 2^-53 over the unit square (3.5 without FMA)") {
  // The grouping around the factor x' and y' share (detail::radial_tangential_distort) against
  // OpenCV's formula in long double, with these coefficients over 2e6 random points: 1.7-2.1
  // units with fused multiply-add (OpenCV's grouping, rounded the same way, 1.3-1.8; the shared
  // factor adds one rounding), 2.3-3.0 without (2.1-2.7); OpenCV's own evaluation errs by up
  // to 3.6.
#if defined(__FMA__) || defined(__ARM_FEATURE_FMA)
  const double bound = 2.5;
#else
  const double bound = 3.5;
#endif
  const rtf::RadialTangential<double> lenses[] = {
      sample_radtan(), {0.1, -0.25, 0.01, -0.02, 0.05}, {-0.4, 0.2, 0.002, 0.001, -0.05}};
  Random random;
  double worst = 0;
  for (const auto& m : lenses) {
    for (int i = 0; i < 20000; ++i) {
      const double x = random.uniform(-1, 1), y = random.uniform(-1, 1);
      using LD = long double;
      const LD lx = x, ly = y, r2 = lx * lx + ly * ly;
      const LD radial = 1 + r2 * (m.k1 + r2 * (m.k2 + r2 * m.k3));
      const LD exact_x = lx * radial + 2 * m.p1 * lx * ly + m.p2 * (r2 + 2 * lx * lx);
      const LD exact_y = ly * radial + m.p1 * (r2 + 2 * ly * ly) + 2 * m.p2 * lx * ly;
      const V2 d = m.distort(V2(x, y));
      const LD error = std::max(std::fabs(d.x() - exact_x), std::fabs(d.y() - exact_y));
      worst = std::max(worst, static_cast<double>(error / std::ldexp(LD(1), -53)));
    }
  }
  CAPTURE(worst);
  CHECK(worst <= bound);
  CHECK(worst > 0.5);  // the exact values are not all doubles: the comparison measures something
}

TEST_CASE("distortion: fisheye is OpenCV's equidistant formula") {
  const auto m = sample_fisheye();
  const V2 p(0.8, -0.5);
  const double r = p.norm(), t = std::atan(r);
  const double td = t * (1 + m.k1 * t * t + m.k2 * std::pow(t, 4) + m.k3 * std::pow(t, 6) + m.k4 * std::pow(t, 8));
  CHECK(max_abs_diff(m.distort(p), p * (td / r)) < 1e-15);
  CHECK(max_abs_diff(m.distort(V2(1e-12, 0)), V2(1e-12, 0)) < 1e-28);
  CHECK(m.distort(V2::Zero()) == V2::Zero());
}

TEST_CASE("distortion: analytic Jacobians match central differences") {
  Random random;
  for (int i = 0; i < 200; ++i) {
    const V2 x(random.uniform(-0.6, 0.6), random.uniform(-0.6, 0.6));
    CHECK(max_abs_diff(sample_radtan().jacobian(x), numeric_lens_jacobian(sample_radtan(), x, 1e-7)) < 1e-8);
    const V2 wide(random.uniform(-1.5, 1.5), random.uniform(-1.5, 1.5));
    CHECK(max_abs_diff(sample_fisheye().jacobian(wide), numeric_lens_jacobian(sample_fisheye(), wide, 1e-7)) < 1e-8);
  }
  CHECK(max_abs_diff(sample_fisheye().jacobian(V2::Zero()), Eigen::Matrix2d::Identity()) == 0.0);
}

TEST_CASE("distortion: undistortion inverts distortion within 1e-10 px over the whole image") {
  const rtf::Intrinsics<double> k(900, 880, 640, 360, 1.5);
  const rtf::Camera<Camera, World, rtf::RadialTangential<double>> radtan(k, rtf::Transform<Camera, World>(),
                                                                         sample_radtan());
  const rtf::Camera<Camera, World, rtf::Fisheye<double>> fisheye(k, rtf::Transform<Camera, World>(), sample_fisheye());
  double worst_radtan = 0, worst_fisheye = 0;
  for (double u = 0; u <= 1280; u += 40) {
    for (double v = 0; v <= 720; v += 40) {
      const rtf::Pixel<double> px(u, v);
      for (int model = 0; model < 2; ++model) {
        const auto n = model == 0 ? radtan.undistort(px) : fisheye.undistort(px);
        CAPTURE(u, v, model);
        REQUIRE(n.converged);
        const V2 d = model == 0 ? sample_radtan().distort(n.point) : sample_fisheye().distort(n.point);
        const double error = (k.to_pixel(d.x(), d.y()).eigen() - px.eigen()).cwiseAbs().maxCoeff();
        (model == 0 ? worst_radtan : worst_fisheye) = std::max(model == 0 ? worst_radtan : worst_fisheye, error);
      }
    }
  }
  CHECK(worst_radtan < 1e-10);
  CHECK(worst_fisheye < 1e-10);
}

TEST_CASE("distortion: when the iteration fails it says so and returns the best iterate") {
  // A strong barrel model folds over: r (1 - r^2 / 2) peaks at 0.544 (r = 0.816). Beyond
  // that the only solutions lie past the fold, where the model is not a lens; they are
  // rejected (the Jacobian there is orientation-reversing).
  const rtf::RadialTangential<double> folded{-0.5, 0, 0, 0, 0};
  const auto result = folded.undistort(V2(3.0, 0.0));
  CHECK_FALSE(result.converged);
  CHECK(result.point.allFinite());
  // What Newton found solves the equation but lies past the fold, on the far side.
  CHECK(result.point.x() < -0.816);
  CHECK(result.iterations <= rtf::UndistortOptions<double>{}.max_iterations);
  // Fisheye: no angle below 90 degrees reaches this radius.
  const rtf::Fisheye<double> shrinking{-0.3, 0, 0, 0};
  CHECK_FALSE(shrinking.undistort(V2(5.0, 0.0)).converged);
  // Back-projection refuses such a pixel rather than return a wrong point.
  const rtf::Camera<Camera, World, rtf::RadialTangential<double>> camera(rtf::Intrinsics<double>(100, 100, 0, 0),
                                                                         rtf::Transform<Camera, World>(), folded);
  CHECK_THROWS_AS(camera.backproject(rtf::Pixel<double>(300, 0), 1.0), rtf::InvalidArgument);
  CHECK_THROWS_AS(camera.ray(rtf::Pixel<double>(300, 0)), rtf::InvalidArgument);
}

TEST_CASE("distortion: NaN and Inf never undistort successfully, and meaningless options are rejected") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const rtf::NoDistortion<double> none;
  const auto radtan = sample_radtan();
  const auto fisheye = sample_fisheye();
  for (const V2& bad : {V2(nan, 0), V2(0, nan), V2(inf, 0), V2(-inf, 1), V2(nan, nan)}) {
    INFO("target " << bad.transpose());
    for (const auto& result : {none.undistort(bad), radtan.undistort(bad), fisheye.undistort(bad)}) {
      CHECK_FALSE(result.converged);
      CHECK(std::isnan(result.residual));
    }
  }
  // The centre is a fixed point of every model with finite coefficients, not of one with NaN
  // (which the constructors refuse, naming the coefficient; a member can still be set to it).
  CHECK(fisheye.undistort(V2(0, 0)).converged);
  CHECK(fisheye.undistort(V2(0, 0)).residual == 0);
  CHECK_THROWS_WITH((rtf::Fisheye<double>{nan, 0, 0, 0}),
                    "rtf::Fisheye: k1 is NaN or Inf; every coefficient must be finite");
  CHECK_THROWS_WITH((rtf::RadialTangential<double>{0, nan, 0, 0, 0}),
                    "rtf::RadialTangential: k2 is NaN or Inf; every coefficient must be finite");
  rtf::Fisheye<double> broken;
  broken.k1 = nan;
  CHECK_FALSE(broken.undistort(V2(0, 0)).converged);
  CHECK_FALSE(broken.undistort(V2(0.1, 0)).converged);
  rtf::RadialTangential<double> broken_radtan;
  broken_radtan.k2 = nan;
  CHECK_FALSE(broken_radtan.undistort(V2(0.1, 0.2)).converged);

  // No residual meets a negative or NaN tolerance, and an infinite one says nothing.
  for (const double tolerance : {-1e-12, -inf, nan, inf}) {
    INFO("tolerance " << tolerance);
    const rtf::UndistortOptions<double> options{tolerance, 20};
    CHECK_THROWS_WITH(none.undistort(V2(0.1, 0.2), options),
                      ContainsSubstring("rtf::NoDistortion::undistort: tolerance is"));
    CHECK_THROWS_WITH(radtan.undistort(V2(0.1, 0.2), options),
                      ContainsSubstring("rtf::RadialTangential::undistort: tolerance is"));
    CHECK_THROWS_WITH(fisheye.undistort(V2(0, 0), options), ContainsSubstring("must be finite and >= 0"));
  }
  CHECK_THROWS_WITH(fisheye.undistort(V2(0.1, 0.2), rtf::UndistortOptions<double>{1e-14, -1}),
                    ContainsSubstring("rtf::Fisheye::undistort: max_iterations is -1; it must be >= 0"));
  // Zero is strict but meaningful: met exactly at the centre, and no iterations is allowed.
  CHECK(radtan.undistort(V2(0, 0), rtf::UndistortOptions<double>{0, 20}).converged);
  const auto none_run = radtan.undistort(V2(0.3, 0.2), rtf::UndistortOptions<double>{1e-14, 0});
  CHECK(none_run.iterations == 0);
  CHECK_FALSE(none_run.converged);
}

TEST_CASE("distortion: distorted cameras agree with cv2.projectPoints and its inverses") {
  const auto rows = read_csv("camera_distortion.csv");
  REQUIRE(rows.size() == 1000);
  int undistort_checked = 0;
  for (const auto& row : rows) {
    std::vector<double> v;
    for (std::size_t i = 1; i < row.size(); ++i) v.push_back(std::stod(row[i]));
    const bool is_fisheye = v[0] == 1.0;
    const rtf::Intrinsics<double> k(v[1], v[2], v[3], v[4], v[5]);
    const rtf::Transform<Camera, World> extrinsics(
        rtf::Rotation<Camera, World>::from_rotation_vector(Eigen::Vector3d(v[11], v[12], v[13])),
        rtf::Vector<Camera>(v[14], v[15], v[16]));
    const rtf::Point<World> point(v[17], v[18], v[19]);
    const rtf::Pixel<double> expected(v[20], v[21]);
    const V2 cv_undistorted(v[22], v[23]), truth(v[24], v[25]);
    CAPTURE(row[0], is_fisheye);
    rtf::Pixel<double> px;
    rtf::Undistorted<double> n{};
    if (is_fisheye) {
      const rtf::Camera<Camera, World, rtf::Fisheye<double>> camera(k, extrinsics, {v[6], v[7], v[8], v[9]});
      px = camera.project(point);
      n = camera.undistort(expected);
    } else {
      const rtf::Camera<Camera, World, rtf::RadialTangential<double>> camera(k, extrinsics,
                                                                             {v[6], v[7], v[8], v[9], v[10]});
      px = camera.project(point);
      n = camera.undistort(expected);
    }
    CHECK(std::abs(px.u() - expected.u()) < 1e-9);
    CHECK(std::abs(px.v() - expected.v()) < 1e-9);
    REQUIRE(n.converged);
    CHECK(max_abs_diff(n.point, truth) < 1e-12);
    if (cv_undistorted.allFinite()) {
      CHECK(max_abs_diff(n.point, cv_undistorted) < 1e-12);
      ++undistort_checked;
    }
  }
  CHECK(undistort_checked == 750);
}

TEST_CASE(
    "distortion: the rational thin-prism lens agrees with cv2.projectPoints (8, 12, 14 coefficients), its "
    "Jacobian and cv2.undistortPoints") {
  const auto rows = read_csv("camera_rational_thin_prism.csv");
  REQUIRE(rows.size() == 900);
  int counts[15] = {};
  for (const auto& row : rows) {
    std::vector<double> v;
    for (std::size_t i = 0; i < row.size(); ++i) v.push_back(std::stod(row[i]));
    CAPTURE(row[0], row[1]);
    ++counts[static_cast<int>(v[1])];
    const rtf::Intrinsics<double> k(v[2], v[3], v[4], v[5]);
    const rtf::RationalThinPrism<double> lens(v[6], v[7], v[8], v[9], v[10], v[11], v[12], v[13], v[14], v[15], v[16],
                                              v[17]);
    const rtf::Transform<Camera, World> extrinsics(
        rtf::Rotation<Camera, World>::from_rotation_vector(Eigen::Vector3d(v[18], v[19], v[20])),
        rtf::Vector<Camera>(v[21], v[22], v[23]));
    const rtf::Camera camera(k, extrinsics, lens);
    const rtf::Point<World> point(v[24], v[25], v[26]);
    const rtf::Pixel<double> px = camera.project(point);
    CHECK(std::abs(px.u() - v[27]) < 1e-9);
    CHECK(std::abs(px.v() - v[28]) < 1e-9);
    // OpenCV's d pixel / d tvec is d pixel / d X_cam = J_pixel_point R^T.
    Eigen::Matrix<double, 2, 3> d_tvec;
    d_tvec << v[29], v[30], v[31], v[32], v[33], v[34];
    const Eigen::Matrix<double, 2, 3> ours =
        camera.project_with_jacobians(point).J_pixel_point.matrix() * extrinsics.rotation().matrix().transpose();
    CHECK(max_abs_diff(ours, d_tvec) < 1e-9 * d_tvec.cwiseAbs().maxCoeff());
    const rtf::Undistorted<double> n = camera.undistort(px);
    REQUIRE(n.converged);
    CHECK(max_abs_diff(n.point, V2(v[37], v[38])) < 1e-12);
    CHECK(max_abs_diff(n.point, V2(v[35], v[36])) < 1e-12);
  }
  CHECK(counts[8] == 300);
  CHECK(counts[12] == 300);
  CHECK(counts[14] == 300);
}

TEST_CASE("distortion: the rational thin-prism lens without its extra terms is RadialTangential, to the bit") {
  const rtf::RadialTangential<double> radtan = sample_radtan();
  const rtf::RationalThinPrism<double> same(radtan);
  CHECK(same == rtf::RationalThinPrism<double>(-0.28, 0.07, 8e-4, -5e-4, -0.006, 0, 0, 0));
  for (double x = -0.8; x <= 0.8; x += 0.05) {
    for (double y = -0.6; y <= 0.6; y += 0.05) {
      const V2 p(x, y);
      CHECK(same.distort(p) == radtan.distort(p));
      CHECK(same.jacobian(p) == radtan.jacobian(p));
    }
  }
}

TEST_CASE("distortion: the rational thin-prism Jacobian is the derivative, and undistort inverts distort on a grid") {
  const rtf::RationalThinPrism<double> lens(-0.25, 0.08, 8e-4, -5e-4, -0.006, 0.12, -0.03, 0.004, 1.5e-3, -2e-4, -1e-3,
                                            3e-4);
  const double h = 1e-6;
  for (double x = -0.6; x <= 0.6; x += 0.1) {
    for (double y = -0.45; y <= 0.45; y += 0.09) {
      const V2 p(x, y);
      CAPTURE(x, y);
      Eigen::Matrix2d numeric;
      for (int c = 0; c < 2; ++c) {
        const V2 e = V2::Unit(c) * h;
        numeric.col(c) = (lens.distort(p + e) - lens.distort(p - e)) / (2 * h);
      }
      CHECK(max_abs_diff(lens.jacobian(p), numeric) < 1e-8);
      const rtf::Undistorted<double> back = lens.undistort(lens.distort(p));
      CHECK(back.converged);
      CHECK(max_abs_diff(back.point, p) < 1e-13);
    }
  }
  // The prisms make the Jacobian unsymmetric: s1 and s3 differ.
  const Eigen::Matrix2d j = lens.jacobian(V2(0.3, 0.2));
  CHECK(std::abs(j(0, 1) - j(1, 0)) > 1e-4);
  CHECK_THROWS_WITH((rtf::RationalThinPrism<double>(0, 0, 0, 0, 0, 0, std::numeric_limits<double>::quiet_NaN(), 0)),
                    "rtf::RationalThinPrism: k5 is NaN or Inf; every coefficient must be finite");
  CHECK_FALSE(rtf::RationalThinPrism<double>::try_from_coefficients(0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
                                                                    std::numeric_limits<double>::infinity()));
  std::ostringstream os;
  os << rtf::RationalThinPrism<double>(rtf::RadialTangential<double>(-0.28, 0.07, 0.001, -0.002, 0.01));
  CHECK(os.str() ==
        "RationalThinPrism(k1 -0.28, k2 0.07, p1 0.001, p2 -0.002, k3 0.01, k4 0, k5 0, k6 0, s1 0, s2 0, s3 0, s4 0)");
  CHECK(lens.cast<float>().cast<double>() != lens);
  CHECK(lens.cast<double>() == lens);
}

TEMPLATE_TEST_CASE("distortion: the fisheye's atan is within 1 ulp of the correctly rounded atan", "", float, double) {
  // detail::atan_of_nonnegative (Fisheye::distort's, and the batched kernel's): against
  // std::atan in long double rounded to the scalar, over 2^-40 .. 2^41 and at its switches.
  using S = TestType;
  const auto ulps = [](S mine, S reference) {
    const S next = std::nextafter(std::fabs(reference), std::numeric_limits<S>::infinity());
    return static_cast<double>(std::fabs(static_cast<long double>(mine) - static_cast<long double>(reference)) /
                               static_cast<long double>(next - std::fabs(reference)));
  };
  const auto atan_of = [](S x) { return rtf::detail::atan_of_nonnegative<rtf::detail::ScalarLane<S>, S>(x); };
  Random random;
  double worst = 0;
  for (int e = -40; e <= 40; ++e) {
    for (int i = 0; i < 500; ++i) {
      const S x = static_cast<S>(std::ldexp(random.uniform(0.5, 1.0), e));
      worst = std::max(worst, ulps(atan_of(x), static_cast<S>(std::atan(static_cast<long double>(x)))));
    }
  }
  const S switches[] = {S(0.66),
                        std::nextafter(S(0.66), S(1)),
                        S(2.4142135623730950488L),
                        std::nextafter(S(2.4142135623730950488L), S(3)),
                        S(1),
                        std::numeric_limits<S>::max(),
                        std::numeric_limits<S>::denorm_min()};
  for (const S x : switches) {
    worst = std::max(worst, ulps(atan_of(x), static_cast<S>(std::atan(static_cast<long double>(x)))));
  }
  CHECK(worst <= 1.0);
  CHECK(atan_of(S(0)) == S(0));
  CHECK(atan_of(std::numeric_limits<S>::infinity()) == static_cast<S>(std::atan(static_cast<long double>(INFINITY))));
  CHECK(std::isnan(atan_of(std::numeric_limits<S>::quiet_NaN())));
}

TEST_CASE("distortion: models compare, print and cast") {
  const rtf::RadialTangential<double> rt{-0.28, 0.07, 0.001, -0.002, 0.01};
  CHECK(rt == rtf::RadialTangential<double>{-0.28, 0.07, 0.001, -0.002, 0.01});
  CHECK(rt != rtf::RadialTangential<double>{-0.28, 0.07, 0.001, -0.002, 0.0});
  CHECK(rt.cast<float>().k1 == -0.28f);
  const rtf::Fisheye<double> fe{0.1, -0.01, 0.001, 0.0001};
  CHECK(fe.cast<float>().cast<double>() != fe);  // 0.1 is not a float
  CHECK(fe.cast<double>() == fe);
  std::ostringstream os;
  os << rt << "; " << fe << "; " << rtf::NoDistortion<double>();
  CHECK(os.str() ==
        "RadialTangential(k1 -0.28, k2 0.07, p1 0.001, p2 -0.002, k3 0.01); "
        "Fisheye(k1 0.1, k2 -0.01, k3 0.001, k4 0.0001); NoDistortion");
}

TEST_CASE("camera: cast to float keeps the model and projects alike; equality") {
  const rtf::Camera<Camera, World, rtf::RadialTangential<double>> camera(
      rtf::Intrinsics<double>(500, 500, 320, 240), rtf::Transform<Camera, World>(),
      rtf::RadialTangential<double>{-0.1, 0.01, 0, 0, 0});
  const auto small = camera.cast<float>();
  STATIC_REQUIRE(std::is_same_v<decltype(small), const rtf::Camera<Camera, World, rtf::RadialTangential<float>>>);
  const rtf::Pixel<double> px = camera.project(rtf::Point<World>(0.1, 0.2, 2));
  CHECK(small.project(rtf::Point<World, float>(0.1f, 0.2f, 2.f)).cast<double>().is_approx(px, 1e-6));
  CHECK(camera == camera);
  CHECK(small.cast<double>() != camera);  // the coefficients were rounded to float
}

TEST_CASE("distortion: models are built with parentheses, braces or try_from_coefficients; a camera names its model") {
  // OpenCV's orders: (k1, k2, p1, p2[, k3]) and cv::fisheye's (k1, k2, k3, k4).
  const rtf::RadialTangential<double> four(-0.28, 0.07, 1e-3, -2e-4);
  CHECK(four == rtf::RadialTangential<double>{-0.28, 0.07, 1e-3, -2e-4, 0});
  CHECK(four.k1 == -0.28);
  CHECK(four.p2 == -2e-4);
  const rtf::Fisheye<double> fisheye(0.1, -0.01, 1e-3, -1e-4);
  CHECK(fisheye.k4 == -1e-4);
  CHECK(rtf::RadialTangential<double>() == rtf::RadialTangential<double>(0, 0, 0, 0, 0));
  CHECK(rtf::RadialTangential<double>::try_from_coefficients(-0.28, 0.07, 1e-3, -2e-4) == four);
  const double inf = std::numeric_limits<double>::infinity();
  CHECK_FALSE(rtf::RadialTangential<double>::try_from_coefficients(0, 0, 0, 0, inf));
  CHECK_FALSE(rtf::Fisheye<double>::try_from_coefficients(0, 0, -inf, 0));
  CHECK(rtf::Fisheye<double>::try_from_coefficients(0.1, -0.01, 1e-3, -1e-4) == fisheye);
  CHECK_THROWS_WITH((rtf::RadialTangential<double>(0, 0, 0, 0, inf)),
                    "rtf::RadialTangential: k3 is NaN or Inf; every coefficient must be finite");
  CHECK_THROWS_WITH((rtf::Fisheye<double>(0, 0, 0, -inf)),
                    "rtf::Fisheye: k4 is NaN or Inf; every coefficient must be finite");

  // Camera<Cam, World, Model>: the scalar comes from the lens, or is the Model without one; the
  // arguments deduce the type.
  const rtf::Intrinsics<double> k(500, 500, 320, 240);
  const rtf::Transform<Camera, World> extrinsics(rtf::Rotation<Camera, World>(), rtf::Vector<Camera>(0, 0, 4));
  const rtf::Camera camera(k, extrinsics, four);
  STATIC_REQUIRE(std::is_same_v<decltype(camera), const rtf::Camera<Camera, World, rtf::RadialTangential<double>>>);
  STATIC_REQUIRE(std::is_same_v<decltype(camera)::scalar_type, double>);
  STATIC_REQUIRE(std::is_same_v<decltype(camera)::model_type, rtf::RadialTangential<double>>);
  STATIC_REQUIRE(decltype(camera)::has_distortion);
  const rtf::Camera pinhole(k.cast<float>(), extrinsics.cast<float>());
  STATIC_REQUIRE(std::is_same_v<decltype(pinhole), const rtf::Camera<Camera, World, float>>);
  STATIC_REQUIRE(std::is_same_v<decltype(pinhole)::distortion_type, rtf::NoDistortion<float>>);
  STATIC_REQUIRE(std::is_same_v<rtf::camera_model_t<rtf::NoDistortion<float>>, float>);
  STATIC_REQUIRE(std::is_same_v<rtf::camera_model_t<rtf::Fisheye<float>>, rtf::Fisheye<float>>);
  CHECK(camera.distortion() == four);
  // The lens is applied: a point off the axis moves inwards under k1 < 0.
  const rtf::Point<World> p(0.8, 0.6, 0);
  CHECK(camera.project(p).u() < rtf::Camera(k, extrinsics).project(p).u());

  std::ostringstream os;
  os << rtf::Camera(k, extrinsics, rtf::Fisheye<double>(0.1, 0, 0, 0)) << "; " << rtf::Camera(k, extrinsics);
  CHECK(os.str() ==
        "Camera<Camera, World>(Intrinsics(fx 500, fy 500, cx 320, cy 240, skew 0), Fisheye(k1 0.1, k2 0, k3 0, k4 0), "
        "centre Point<World>(-0, -0, -4)); "
        "Camera<Camera, World>(Intrinsics(fx 500, fy 500, cx 320, cy 240, skew 0), centre Point<World>(-0, -0, -4))");
}
