// rtf/interop/opencv.hpp: rtf's transforms and cameras to and from the arrays OpenCV's calib3d
// takes and returns: (rvec, tvec) poses and (cameraMatrix, distCoeffs) cameras.
//
//   cv::solvePnP(object_points, image_points, K, dist, rvec, tvec);
//   rtf::Transform<Camera, World> T = rtf::opencv::from_rvec_tvec<Camera, World>(rvec, tvec);
//   auto camera = rtf::opencv::camera_from<Camera, World>(K, dist, rvec, tvec);  // radial-tangential
//   cv::projectPoints(points, rtf::opencv::rvec_of(T), rtf::opencv::tvec_of(T),
//                     rtf::opencv::camera_matrix_of(camera.intrinsics()),
//                     rtf::opencv::dist_coeffs_of(camera.distortion()), pixels);
//
// OpenCV's pose (rvec, tvec) maps world coordinates into the camera's, x_cam = R(rvec) x + tvec:
// a Transform<Camera, World>, rvec its rotation vector (cv::Rodrigues). Optional: include it only
// with OpenCV on the include path; rtf.hpp does not.
#pragma once

#include <opencv2/core.hpp>

#include <array>
#include <cstddef>
#include <string>
#include <type_traits>

#include "rtf/camera/camera.hpp"
#include "rtf/camera/distortion.hpp"
#include "rtf/camera/intrinsics.hpp"
#include "rtf/error.hpp"
#include "rtf/transform.hpp"

namespace rtf {
namespace detail {
/// Whether m holds plain numbers rtf reads: one channel of doubles or floats.
inline bool opencv_real(const ::cv::Mat& m) noexcept {
  return m.channels() == 1 && (m.depth() == CV_64F || m.depth() == CV_32F);
}
/// Whether m is a row or a column of such numbers.
inline bool opencv_real_vector(const ::cv::Mat& m) noexcept { return (m.rows == 1 || m.cols == 1) && opencv_real(m); }
/// m's numbers as doubles, in order.
inline ::cv::Mat opencv_doubles(const ::cv::Mat& m) {
  ::cv::Mat doubles;
  m.convertTo(doubles, CV_64F);
  return doubles;
}

/// The three numbers of an OpenCV vector given as a cv::Mat: 3x1 or 1x3, of doubles or floats.
inline Eigen::Vector3d opencv_vector3(const ::cv::Mat& m, const char* what) {
  if (m.total() != 3 || !opencv_real_vector(m)) {
    fail(std::string("rtf::opencv: ") + what + " must be a 3x1 or 1x3 array of doubles or floats, not " +
         std::to_string(m.rows) + "x" + std::to_string(m.cols) + " with " + std::to_string(m.channels()) +
         " channels of depth " + std::to_string(m.depth()));
  }
  const ::cv::Mat doubles = opencv_doubles(m);
  const double* p = doubles.ptr<double>();
  return Eigen::Vector3d(p[0], p[1], p[2]);
}

/// OpenCV's distCoeffs as its 14 coefficients (k1 k2 p1 p2 k3 k4 k5 k6 s1 s2 s3 s4 taux tauy),
/// zero past the count given: 0, 4, 5, 8, 12 or 14 numbers in a row or a column, as
/// cv::projectPoints reads them. Stops with rtf::InvalidArgument for another count, or where a
/// coefficient from `usable` on, which the model reading them lacks, is not zero (`lacks` says
/// what it is instead).
inline std::array<double, 14> opencv_dist_coeffs(const ::cv::Mat& dist_coeffs, std::size_t usable, const char* lacks) {
  static constexpr const char* names[14] = {"k1", "k2", "p1", "p2", "k3", "k4",   "k5",
                                            "k6", "s1", "s2", "s3", "s4", "taux", "tauy"};
  std::array<double, 14> c{};
  if (dist_coeffs.empty()) return c;
  if (!opencv_real_vector(dist_coeffs)) fail("rtf::opencv: distCoeffs must be a row or a column of doubles or floats");
  const ::cv::Mat d = opencv_doubles(dist_coeffs);
  const std::size_t n = d.total();
  if (n != 4 && n != 5 && n != 8 && n != 12 && n != 14) {
    fail("rtf::opencv: distCoeffs has " + std::to_string(n) + " coefficients; OpenCV reads 4, 5, 8, 12 or 14");
  }
  for (std::size_t i = 0; i < n; ++i) {
    c[i] = d.ptr<double>()[i];
    if (i >= usable && c[i] != 0.0) {
      fail("rtf::opencv: distCoeffs has " + std::to_string(n) + " coefficients and " + names[i] + " (coefficient " +
           std::to_string(i) + ") is not zero: " + lacks);
    }
  }
  return c;
}
}  // namespace detail

namespace opencv {

/// OpenCV's pose (rvec, tvec) as Transform<To, From>: x_To = R(rvec) x_From + tvec. For a
/// camera from solvePnP or calibrateCamera, To is the camera and From the world (or the board).
template <class To, class From>
Transform<To, From> from_rvec_tvec(const ::cv::Vec3d& rvec, const ::cv::Vec3d& tvec) {
  return Transform<To, From>(Rotation<To, From>::from_rotation_vector(Eigen::Vector3d(rvec[0], rvec[1], rvec[2])),
                             Vector<To>(tvec[0], tvec[1], tvec[2]));
}

/// The same from cv::Mat, as solvePnP writes them into cv::Mat outputs (3x1 or 1x3, double or float).
template <class To, class From>
Transform<To, From> from_rvec_tvec(const ::cv::Mat& rvec, const ::cv::Mat& tvec) {
  const Eigen::Vector3d r = detail::opencv_vector3(rvec, "rvec"), t = detail::opencv_vector3(tvec, "tvec");
  return from_rvec_tvec<To, From>(::cv::Vec3d(r.x(), r.y(), r.z()), ::cv::Vec3d(t.x(), t.y(), t.z()));
}

/// The rotation vector of t's rotation (angle in [0, pi]), OpenCV's rvec.
template <class To, class From, class Scalar>
::cv::Vec3d rvec_of(const Transform<To, From, Scalar>& t) {
  const auto r = t.rotation().to_rotation_vector();
  return ::cv::Vec3d(static_cast<double>(r.x()), static_cast<double>(r.y()), static_cast<double>(r.z()));
}

/// t's translation, OpenCV's tvec.
template <class To, class From, class Scalar>
::cv::Vec3d tvec_of(const Transform<To, From, Scalar>& t) {
  const auto& d = t.translation();
  return ::cv::Vec3d(static_cast<double>(d.x()), static_cast<double>(d.y()), static_cast<double>(d.z()));
}

/// Intrinsics from OpenCV's cameraMatrix [fx 0 cx; 0 fy cy; 0 0 1] (3x3, double or float). A
/// non-zero K(0, 1) is refused: OpenCV's projections read fx, fy, cx, cy and ignore it, so a
/// camera with that skew would not project as cv::projectPoints does.
inline Intrinsics<double> intrinsics_from(const ::cv::Mat& camera_matrix) {
  if (camera_matrix.rows != 3 || camera_matrix.cols != 3 || !detail::opencv_real(camera_matrix)) {
    detail::fail("rtf::opencv: cameraMatrix must be 3x3 of doubles or floats, not " +
                 std::to_string(camera_matrix.rows) + "x" + std::to_string(camera_matrix.cols));
  }
  const ::cv::Mat k = detail::opencv_doubles(camera_matrix);
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m(i, j) = k.at<double>(i, j);
  }
  if (m(0, 1) != 0.0) {
    detail::fail(
        "rtf::opencv: cameraMatrix(0, 1) = " + std::to_string(m(0, 1)) +
        " is a skew, which OpenCV's projections ignore; give it as 0 (or build rtf::Intrinsics with its skew)");
  }
  return Intrinsics<double>::from_matrix(m);
}

/// OpenCV's cameraMatrix of k (its skew, which OpenCV's projections ignore, in K(0, 1)).
template <class Scalar>
::cv::Matx33d camera_matrix_of(const Intrinsics<Scalar>& k) {
  return ::cv::Matx33d(double(k.fx()), double(k.skew()), double(k.cx()), 0, double(k.fy()), double(k.cy()), 0, 0, 1);
}

/// The radial-tangential model of OpenCV's distCoeffs (k1, k2, p1, p2[, k3]): 0, 4 or 5 numbers,
/// as cv::projectPoints reads them. The longer forms (8: the rational model's k4..k6, 12: thin
/// prism, 14: tilt) hold coefficients this model lacks: rtf::InvalidArgument says so, unless
/// those are all zero (calibrateCamera writes zeros for what it did not fit); read those with
/// rational_thin_prism_from.
inline RadialTangential<double> radial_tangential_from(const ::cv::Mat& dist_coeffs) {
  const std::array<double, 14> c = detail::opencv_dist_coeffs(
      dist_coeffs, 5,
      "rtf::RadialTangential is k1 k2 p1 p2 k3; read the array as rtf::RationalThinPrism<double> "
      "(rational_thin_prism_from, camera_from<Camera, World, rtf::RationalThinPrism<double>>)");
  return RadialTangential<double>(c[0], c[1], c[2], c[3], c[4]);
}

/// OpenCV's full radial-tangential model of distCoeffs (k1, k2, p1, p2[, k3[, k4, k5, k6[, s1,
/// s2, s3, s4[, taux, tauy]]]]): 0, 4, 5, 8, 12 or 14 numbers, as cv::projectPoints reads them.
/// The tilt of the 14-coefficient form must be zero (rtf::InvalidArgument otherwise): rtf's model
/// has none.
inline RationalThinPrism<double> rational_thin_prism_from(const ::cv::Mat& dist_coeffs) {
  const std::array<double, 14> c =
      detail::opencv_dist_coeffs(dist_coeffs, 12, "rtf::RationalThinPrism has no tilt (taux, tauy)");
  return RationalThinPrism<double>(c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7], c[8], c[9], c[10], c[11]);
}

/// The fisheye model of cv::fisheye's D (k1, k2, k3, k4): exactly four numbers.
inline Fisheye<double> fisheye_from(const ::cv::Mat& d) {
  if (d.total() != 4 || !detail::opencv_real_vector(d)) {
    detail::fail("rtf::opencv: cv::fisheye's D must be 4 doubles or floats (k1, k2, k3, k4), not " +
                 std::to_string(d.total()));
  }
  const ::cv::Mat c = detail::opencv_doubles(d);
  const double* k = c.ptr<double>();
  return Fisheye<double>{k[0], k[1], k[2], k[3]};
}

/// OpenCV's distCoeffs of a radial-tangential model: (k1, k2, p1, p2, k3).
template <class Scalar>
::cv::Mat dist_coeffs_of(const RadialTangential<Scalar>& d) {
  return (::cv::Mat_<double>(1, 5) << double(d.k1), double(d.k2), double(d.p1), double(d.p2), double(d.k3));
}
/// OpenCV's distCoeffs of a rational thin-prism model: its 12 coefficients in OpenCV's order.
template <class Scalar>
::cv::Mat dist_coeffs_of(const RationalThinPrism<Scalar>& d) {
  ::cv::Mat out(1, 12, CV_64F);
  const std::array<Scalar, 12> c = d.coefficients();
  for (int i = 0; i < 12; ++i) out.at<double>(0, i) = double(c[static_cast<std::size_t>(i)]);
  return out;
}
/// cv::fisheye's D of a fisheye model: (k1, k2, k3, k4).
template <class Scalar>
::cv::Mat dist_coeffs_of(const Fisheye<Scalar>& d) {
  return (::cv::Mat_<double>(1, 4) << double(d.k1), double(d.k2), double(d.k3), double(d.k4));
}

/// The camera of OpenCV's (cameraMatrix, distCoeffs, rvec, tvec), as cv::projectPoints takes
/// them: a Camera<Cam, World, Lens>, Lens RadialTangential<double> (distCoeffs of 0, 4 or 5, or
/// longer with zeros past k3) or RationalThinPrism<double> (any of 0, 4, 5, 8, 12, or 14 with
/// zero tilt). The model is part of the camera's type, so the count cannot choose it: a
/// coefficient the chosen model lacks is refused by name.
template <class Cam, class World, class Lens = RadialTangential<double>>
Camera<Cam, World, Lens> camera_from(const ::cv::Mat& camera_matrix, const ::cv::Mat& dist_coeffs,
                                     const ::cv::Mat& rvec, const ::cv::Mat& tvec) {
  static_assert(std::is_same_v<Lens, RadialTangential<double>> || std::is_same_v<Lens, RationalThinPrism<double>>,
                "rtf::opencv::camera_from reads distCoeffs into RadialTangential<double> or RationalThinPrism<double> "
                "(cv::fisheye's D: fisheye_camera_from)");
  const Lens lens = [&] {
    if constexpr (std::is_same_v<Lens, RadialTangential<double>>) {
      return radial_tangential_from(dist_coeffs);
    } else {
      return rational_thin_prism_from(dist_coeffs);
    }
  }();
  return Camera<Cam, World, Lens>(intrinsics_from(camera_matrix), from_rvec_tvec<Cam, World>(rvec, tvec), lens);
}

/// The camera of cv::fisheye's (K, D, rvec, tvec): a Camera<Cam, World, Fisheye<double>>.
template <class Cam, class World>
Camera<Cam, World, Fisheye<double>> fisheye_camera_from(const ::cv::Mat& camera_matrix, const ::cv::Mat& d,
                                                        const ::cv::Mat& rvec, const ::cv::Mat& tvec) {
  return Camera<Cam, World, Fisheye<double>>(intrinsics_from(camera_matrix), from_rvec_tvec<Cam, World>(rvec, tvec),
                                             fisheye_from(d));
}

}  // namespace opencv
}  // namespace rtf
