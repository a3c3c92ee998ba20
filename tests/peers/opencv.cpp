// rtf/interop/opencv.hpp against OpenCV's own calls on the same numbers: cv::Rodrigues for
// (rvec, tvec), cv::projectPoints and cv::fisheye::projectPoints for the cameras, and
// cv::solvePnP's pose read back through rtf and reprojected.
#include <rtf/interop/opencv.hpp>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include <Eigen/Geometry>

#include <random>
#include <vector>

#include "catch.hpp"
#include "rtf_test.hpp"

using namespace rtf_test;

namespace {

const cv::Mat camera_matrix = (cv::Mat_<double>(3, 3) << 520, 0, 318, 0, 515, 244, 0, 0, 1);
const cv::Mat dist_coeffs = (cv::Mat_<double>(1, 5) << -0.28, 0.07, 0.001, -0.002, 0.01);

/// Points in front of a camera at the world's origin looking along +z.
std::vector<cv::Point3d> scene(std::mt19937_64& rng, int n) {
  std::uniform_real_distribution<double> lateral(-1.0, 1.0), depth(2.0, 6.0);
  std::vector<cv::Point3d> points;
  for (int i = 0; i < n; ++i) {
    const double z = depth(rng);
    points.emplace_back(lateral(rng) * z * 0.5, lateral(rng) * z * 0.4, z);
  }
  return points;
}

/// The world's points that a camera at `pose` sees at `in_camera` (its own frame's points).
std::vector<cv::Point3d> world_points(const rtf::Transform<Camera, World>& pose,
                                      const std::vector<cv::Point3d>& in_camera) {
  std::vector<cv::Point3d> world;
  for (const auto& p : in_camera) {
    const rtf::Point<World> w = pose.inverse() * rtf::Point<Camera>(p.x, p.y, p.z);
    world.emplace_back(w.x(), w.y(), w.z());
  }
  return world;
}

}  // namespace

TEST_CASE("opencv: the README's round trip") {
  std::mt19937_64 rng(84);
  const std::vector<cv::Point3d> in_camera = scene(rng, 20);
  const cv::Mat K = camera_matrix, dist = dist_coeffs;
  const rtf::Transform<Camera, World> T_true(random_isometry(rng));
  const std::vector<cv::Point3d> object_points = world_points(T_true, in_camera);
  std::vector<cv::Point2d> image_points;
  cv::projectPoints(object_points, rtf::opencv::rvec_of(T_true), rtf::opencv::tvec_of(T_true), K, dist, image_points);
  // --- begin README opencv ---
  cv::Mat rvec, tvec;
  cv::solvePnP(object_points, image_points, K, dist, rvec, tvec);
  rtf::Transform<Camera, World> T = rtf::opencv::from_rvec_tvec<Camera, World>(rvec, tvec);  // x_cam = R x + t
  auto camera = rtf::opencv::camera_from<Camera, World>(K, dist, rvec, tvec);  // radial-tangential (k1 k2 p1 p2 k3)
  rtf::Pixel<double> px = camera.project(rtf::Point<World>(object_points[0].x, object_points[0].y, object_points[0].z));
  cv::Vec3d rvec_back = rtf::opencv::rvec_of(T), tvec_back = rtf::opencv::tvec_of(T);
  cv::Mat dist_back = rtf::opencv::dist_coeffs_of(camera.distortion());  // 1x5
  // --- end README opencv ---
  CHECK(T.is_approx(T_true, 1e-6));
  CHECK(std::abs(px.u() - image_points[0].x) < 1e-6);
  CHECK(cv::norm(cv::Mat(rvec_back), rvec, cv::NORM_INF) < 1e-15);
  CHECK(cv::norm(cv::Mat(tvec_back), tvec, cv::NORM_INF) == 0);
  CHECK(cv::norm(dist_back, dist, cv::NORM_INF) == 0);
}

TEST_CASE("opencv: (rvec, tvec) is the pose cv::Rodrigues reads, both ways") {
  std::mt19937_64 rng(80);
  for (int i = 0; i < 100; ++i) {
    const rtf::Transform<Camera, World> t(random_isometry(rng));
    const cv::Vec3d rvec = rtf::opencv::rvec_of(t), tvec = rtf::opencv::tvec_of(t);
    cv::Matx33d r;
    cv::Rodrigues(rvec, r);
    for (int row = 0; row < 3; ++row) {
      for (int col = 0; col < 3; ++col) CHECK(std::abs(r(row, col) - t.rotation().matrix()(row, col)) < 1e-14);
      CHECK(tvec[row] == t.translation().eigen()(row));
    }
    CHECK(rtf::opencv::from_rvec_tvec<Camera, World>(rvec, tvec).is_approx(t, 1e-14));
    // cv::Mat outputs, as solvePnP writes them, in doubles and in floats.
    const cv::Mat rmat(rvec), tmat(tvec);
    CHECK(rtf::opencv::from_rvec_tvec<Camera, World>(rmat, tmat).is_approx(t, 1e-14));
    cv::Mat rfloat, tfloat;
    rmat.convertTo(rfloat, CV_32F);
    tmat.convertTo(tfloat, CV_32F);
    CHECK(rtf::opencv::from_rvec_tvec<Camera, World>(rfloat.t(), tfloat.t()).is_approx(t, 1e-6));
  }
  CHECK(message_of([] { rtf::opencv::from_rvec_tvec<Camera, World>(cv::Mat::zeros(2, 2, CV_64F), cv::Mat()); }) ==
        "rtf::opencv: rvec must be a 3x1 or 1x3 array of doubles or floats, not 2x2 with 1 channels of depth 6");
}

TEST_CASE("opencv: a camera from cameraMatrix and distCoeffs projects as cv::projectPoints") {
  std::mt19937_64 rng(81);
  const std::vector<cv::Point3d> points = scene(rng, 200);
  const rtf::Transform<Camera, World> pose(random_isometry(rng));
  const std::vector<cv::Point3d> world = world_points(pose, points);
  const cv::Mat rvec(rtf::opencv::rvec_of(pose)), tvec(rtf::opencv::tvec_of(pose));
  for (int count : {0, 4, 5, 8, 12, 14}) {
    CAPTURE(count);
    cv::Mat d = cv::Mat::zeros(1, count, CV_64F);
    for (int i = 0; i < std::min(count, 5); ++i) d.at<double>(0, i) = dist_coeffs.at<double>(0, i);
    const auto camera = rtf::opencv::camera_from<Camera, World>(camera_matrix, d, rvec, tvec);
    std::vector<cv::Point2d> expected;
    cv::projectPoints(world, rvec, tvec, camera_matrix, d, expected);
    for (std::size_t i = 0; i < world.size(); ++i) {
      const rtf::Pixel<double> px = camera.project(rtf::Point<World>(world[i].x, world[i].y, world[i].z));
      CHECK(std::abs(px.u() - expected[i].x) < 1e-9);
      CHECK(std::abs(px.v() - expected[i].y) < 1e-9);
    }
  }
  // And back: the camera's arrays are the ones it came from.
  const auto camera = rtf::opencv::camera_from<Camera, World>(camera_matrix, dist_coeffs, rvec, tvec);
  CHECK(cv::norm(cv::Mat(rtf::opencv::camera_matrix_of(camera.intrinsics())), camera_matrix, cv::NORM_INF) == 0);
  CHECK(cv::norm(rtf::opencv::dist_coeffs_of(camera.distortion()), dist_coeffs, cv::NORM_INF) == 0);
}

TEST_CASE("opencv: a rational thin-prism camera from 8, 12 or 14 distCoeffs projects as cv::projectPoints") {
  std::mt19937_64 rng(82);
  const std::vector<cv::Point3d> points = scene(rng, 200);
  const rtf::Transform<Camera, World> pose(random_isometry(rng));
  const std::vector<cv::Point3d> world = world_points(pose, points);
  const cv::Mat rvec(rtf::opencv::rvec_of(pose)), tvec(rtf::opencv::tvec_of(pose));
  const double full[12] = {-0.28, 0.07, 1e-3, -2e-4, 0.01, 0.12, -0.03, 4e-3, 1.5e-3, -2e-4, -1e-3, 3e-4};
  for (int count : {5, 8, 12, 14}) {
    CAPTURE(count);
    cv::Mat d = cv::Mat::zeros(1, count, CV_64F);
    for (int i = 0; i < std::min(count, 12); ++i) d.at<double>(0, i) = full[i];
    const auto camera =
        rtf::opencv::camera_from<Camera, World, rtf::RationalThinPrism<double>>(camera_matrix, d, rvec, tvec);
    std::vector<cv::Point2d> expected;
    cv::projectPoints(world, rvec, tvec, camera_matrix, d, expected);
    for (std::size_t i = 0; i < world.size(); ++i) {
      const rtf::Pixel<double> px = camera.project(rtf::Point<World>(world[i].x, world[i].y, world[i].z));
      CHECK(std::abs(px.u() - expected[i].x) < 1e-9);
      CHECK(std::abs(px.v() - expected[i].y) < 1e-9);
    }
    // And back: the 12 coefficients, those past the count zero.
    const cv::Mat back = rtf::opencv::dist_coeffs_of(camera.distortion());
    REQUIRE(back.total() == 12);
    for (int i = 0; i < 12; ++i) CHECK(back.at<double>(0, i) == (i < count ? full[i] : 0.0));
  }
}

TEST_CASE("opencv: coefficients rtf's model does not have, and a skew OpenCV ignores, are refused") {
  cv::Mat rational = cv::Mat::zeros(1, 8, CV_64F);
  rational.at<double>(0, 0) = -0.28;
  CHECK(rtf::opencv::radial_tangential_from(rational).k1 == -0.28);
  rational.at<double>(0, 6) = 0.01;  // k5
  CHECK(message_of([&] { rtf::opencv::radial_tangential_from(rational); }) ==
        "rtf::opencv: distCoeffs has 8 coefficients and k5 (coefficient 6) is not zero: rtf::RadialTangential is k1 "
        "k2 p1 p2 k3; read the array as rtf::RationalThinPrism<double> (rational_thin_prism_from, "
        "camera_from<Camera, World, rtf::RationalThinPrism<double>>)");
  CHECK(rtf::opencv::rational_thin_prism_from(rational).k5 == 0.01);
  cv::Mat tilted = cv::Mat::zeros(1, 14, CV_64F);
  tilted.at<double>(0, 13) = 1e-3;
  CHECK(message_of([&] { rtf::opencv::rational_thin_prism_from(tilted); }) ==
        "rtf::opencv: distCoeffs has 14 coefficients and tauy (coefficient 13) is not zero: rtf::RationalThinPrism "
        "has no tilt (taux, tauy)");
  CHECK(message_of([] { rtf::opencv::radial_tangential_from(cv::Mat::zeros(1, 6, CV_64F)); }) ==
        "rtf::opencv: distCoeffs has 6 coefficients; OpenCV reads 4, 5, 8, 12 or 14");
  const cv::Mat not_upper_triangular = (cv::Mat_<double>(3, 3) << 520, 0, 318, 3, 515, 244, 0, 0, 1);
  CHECK_THROWS_AS(rtf::opencv::intrinsics_from(not_upper_triangular), rtf::InvalidArgument);
  const cv::Mat skewed = (cv::Mat_<double>(3, 3) << 520, 0.5, 318, 0, 515, 244, 0, 0, 1);
  CHECK(message_of([&] { rtf::opencv::intrinsics_from(skewed); }) ==
        "rtf::opencv: cameraMatrix(0, 1) = 0.500000 is a skew, which OpenCV's projections ignore; give it as 0 (or "
        "build rtf::Intrinsics with its skew)");
}

TEST_CASE("opencv: a fisheye camera projects as cv::fisheye::projectPoints") {
  std::mt19937_64 rng(82);
  const std::vector<cv::Point3d> points = scene(rng, 200);
  const cv::Mat d = (cv::Mat_<double>(1, 4) << 0.1, -0.02, 0.003, -0.0004);
  const cv::Mat rvec = cv::Mat::zeros(3, 1, CV_64F), tvec = cv::Mat::zeros(3, 1, CV_64F);
  const auto camera = rtf::opencv::fisheye_camera_from<Camera, World>(camera_matrix, d, rvec, tvec);
  std::vector<cv::Point2d> expected;
  cv::fisheye::projectPoints(points, expected, rvec, tvec, camera_matrix, d, 0.0);  // alpha: no skew
  for (std::size_t i = 0; i < points.size(); ++i) {
    const rtf::Pixel<double> px = camera.project(rtf::Point<World>(points[i].x, points[i].y, points[i].z));
    CHECK(std::abs(px.u() - expected[i].x) < 1e-9);
    CHECK(std::abs(px.v() - expected[i].y) < 1e-9);
  }
  CHECK(cv::norm(rtf::opencv::dist_coeffs_of(camera.distortion()), d, cv::NORM_INF) == 0);
}

TEST_CASE("opencv: solvePnP's pose, read through rtf, is the pose that made the pixels") {
  std::mt19937_64 rng(83);
  const std::vector<cv::Point3d> in_camera = scene(rng, 50);
  const rtf::Transform<Camera, World> truth(random_isometry(rng));
  const auto camera = rtf::Camera<Camera, World, rtf::RadialTangential<double>>(
      rtf::opencv::intrinsics_from(camera_matrix), truth, rtf::opencv::radial_tangential_from(dist_coeffs));
  std::vector<cv::Point3d> world;
  std::vector<cv::Point2d> pixels;
  for (const auto& p : in_camera) {
    const rtf::Point<World> w = truth.inverse() * rtf::Point<Camera>(p.x, p.y, p.z);
    world.emplace_back(w.x(), w.y(), w.z());
    const rtf::Pixel<double> px = camera.project(w);
    pixels.emplace_back(px.u(), px.v());
  }
  cv::Mat rvec, tvec;
  REQUIRE(cv::solvePnP(world, pixels, camera_matrix, dist_coeffs, rvec, tvec, false, cv::SOLVEPNP_ITERATIVE));
  const rtf::Transform<Camera, World> solved = rtf::opencv::from_rvec_tvec<Camera, World>(rvec, tvec);
  CHECK(solved.is_approx(truth, 1e-6));
  const auto again = rtf::opencv::camera_from<Camera, World>(camera_matrix, dist_coeffs, rvec, tvec);
  for (std::size_t i = 0; i < world.size(); ++i) {
    const rtf::Pixel<double> px = again.project(rtf::Point<World>(world[i].x, world[i].y, world[i].z));
    CHECK(std::abs(px.u() - pixels[i].x) < 1e-6);
    CHECK(std::abs(px.v() - pixels[i].y) < 1e-6);
  }
}
