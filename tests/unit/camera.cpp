// Tests for rtf/camera/camera.hpp: the lecture's mappings world -> camera -> retina ->
// image, P = K [R | t], decomposition, look_at, back-projection and rays, and OpenCV.
#include <rtf/camera/batched.hpp>
#include <rtf/camera/camera.hpp>
#include <rtf/lie/jacobians.hpp>
#include <rtf/motion.hpp>

#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <vector>

#include "catch.hpp"
#include "reference_data.hpp"
#include "rtf_test.hpp"

using namespace rtf_test;
using Catch::Matchers::ContainsSubstring;
using Cam = rtf::Camera<Camera, World>;
using K = rtf::Intrinsics<double>;

namespace {
Cam random_camera(Random& random, double skew = 0.0) {
  const K k(random.uniform(300, 1500), random.uniform(300, 1500), random.uniform(200, 800), random.uniform(200, 800),
            skew);
  const rtf::Transform<Camera, World> extrinsics(rtf::Rotation<Camera, World>(random.rotation()),
                                                 rtf::Vector<Camera>(random.vector(2.0)));
  return Cam(k, extrinsics);
}
rtf::Point<World> point_in_front(Random& random, const Cam& camera) {
  const rtf::Point<Camera> pc(random.uniform(-3, 3), random.uniform(-3, 3), random.uniform(0.5, 20));
  return camera.pose() * pc;
}
}  // namespace

TEST_CASE("camera: the lecture's mappings 1, 2, 3, 2+3 and 1+2+3, numerically") {
  const double f = 0.01, k = 50000, x0 = 320, y0 = 240;  // 10 mm, 50 px/mm
  const auto rotation = rtf::rot_y<Camera>(0.2).relabel<Camera, World>();
  const rtf::Point<World> center(0.5, -0.25, -3.0);
  const rtf::Vector<Camera> t = -(rotation * center.vector());  // t = -R C
  const Cam camera(K::from_focal(f, k, x0, y0), rtf::Transform<Camera, World>(rotation, t));
  const rtf::Point<World> q(0.4, 0.3, 2.0);
  // Mapping 1: Q_c = [R t] Q.
  const Eigen::Vector3d qc = rotation.matrix() * q.eigen() + t.eigen();
  CHECK(max_abs_diff((camera.extrinsics() * q).eigen(), qc) < 1e-15);
  // Mapping 2: u = f X^c / Z^c, v = f Y^c / Z^c (retina, metric).
  const double u = f * qc.x() / qc.z(), v = f * qc.y() / qc.z();
  // Mapping 3: x = k u + x0, y = k v + y0 (pixels).
  const double x = k * u + x0, y = k * v + y0;
  // Mapping 2+3: (x, y, 1) ~ K (X^c, Y^c, Z^c).
  const Eigen::Vector3d h23 = camera.intrinsics().matrix() * qc;
  CHECK(h23.x() / h23.z() == Approx(x).epsilon(1e-14));
  CHECK(h23.y() / h23.z() == Approx(y).epsilon(1e-14));
  // Mapping 1+2+3: q ~ K [R | t] Q = P Q.
  const Eigen::Vector3d h = camera.projection_matrix() * q.eigen().homogeneous();
  CHECK(h.x() / h.z() == Approx(x).epsilon(1e-14));
  CHECK(h.y() / h.z() == Approx(y).epsilon(1e-14));
  const rtf::Pixel<double> px = camera.project(q);
  CHECK(px.u() == Approx(x).epsilon(1e-14));
  CHECK(px.v() == Approx(y).epsilon(1e-14));
  CHECK(camera.center().is_approx(center, 1e-15));
  CHECK(max_abs_diff(camera.projection_matrix(), (camera.intrinsics().matrix() * camera.extrinsics().matrix3x4())) ==
        0.0);
}

TEST_CASE("camera: points behind the camera get NaN pixels and are counted invalid") {
  Random random;
  const Cam camera = random_camera(random);
  const rtf::Point<World> behind = camera.pose() * rtf::Point<Camera>(0.1, 0.2, -1.0);
  const rtf::Point<World> on_plane = camera.pose() * rtf::Point<Camera>(0.1, 0.2, 0.0);
  CHECK_FALSE(camera.project(behind).is_valid());
  CHECK_FALSE(camera.project(on_plane).is_valid());
  CHECK_FALSE(camera.try_project(behind).has_value());
  const rtf::Point<World> nan_point(std::numeric_limits<double>::quiet_NaN(), 0, 1);
  CHECK_FALSE(camera.project(nan_point).is_valid());
  const rtf::Point<World> front = point_in_front(random, camera);
  REQUIRE(camera.try_project(front).has_value());
  // Batched: interleaved and structure-of-arrays layouts, with the count of valid pixels.
  const std::vector<rtf::Point<World>> points{front, behind, on_plane, nan_point, point_in_front(random, camera)};
  std::vector<double> xyz, x, y, z;
  for (const auto& p : points) {
    xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});
    x.push_back(p.x()), y.push_back(p.y()), z.push_back(p.z());
  }
  std::vector<double> uv(2 * points.size()), u(points.size()), v(points.size());
  CHECK(camera.project(xyz.data(), points.size(), uv.data()) == 2);
  CHECK(camera.project(x.data(), y.data(), z.data(), points.size(), u.data(), v.data()) == 2);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const rtf::Pixel<double> single = camera.project(points[i]);
    CHECK(single.is_valid() == std::isfinite(uv[2 * i]));
    CHECK(single.is_valid() == std::isfinite(u[i]));
    if (single.is_valid()) {
      CHECK(std::abs(uv[2 * i] - single.u()) <= 1e-9);
      CHECK(std::abs(v[i] - single.v()) <= 1e-9);
    }
  }
  Eigen::Matrix3Xd cloud(3, static_cast<Eigen::Index>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) cloud.col(static_cast<Eigen::Index>(i)) = points[i].eigen();
  const rtf::Pixels<double> pixels = camera.project(rtf::Points<World>(cloud));
  CHECK(pixels.size() == points.size());
  CHECK(pixels[0].is_approx(camera.project(front), 1e-9));
  CHECK_FALSE(pixels[1].is_valid());
  CHECK(camera.project(xyz.data(), 0, uv.data()) == 0);
}

TEST_CASE("camera: a vector of points projects point by point, in its order, with the same bits") {
  Random random;
  const Cam camera = random_camera(random);
  const rtf::Point<World> behind = camera.pose() * rtf::Point<Camera>(0.1, 0.2, -1.0);
  const std::vector<rtf::Point<World>> points{point_in_front(random, camera), behind, point_in_front(random, camera)};
  const std::vector<rtf::Pixel<double>> pixels = camera.project(points);
  REQUIRE(pixels.size() == 3);
  for (std::size_t i : {0u, 2u}) {
    const rtf::Pixel<double> one = camera.project(points[i]);
    CHECK((pixels[i].u() == one.u() && pixels[i].v() == one.v()));
  }
  CHECK_FALSE(pixels[1].is_valid());
  const rtf::Pixels<double> batch = camera.project(rtf::Points<World>(points));
  CHECK((batch[0].u() == pixels[0].u() && batch[2].v() == pixels[2].v()));
  CHECK(camera.project(std::vector<rtf::Point<World>>()).empty());
}

TEST_CASE("camera: backproject and ray invert the projection") {
  Random random;
  for (int i = 0; i < 200; ++i) {
    const Cam camera = random_camera(random, random.uniform(-5, 5));
    const rtf::Point<World> p = point_in_front(random, camera);
    const rtf::Pixel<double> px = camera.project(p);
    const double depth = (camera.extrinsics() * p).z();
    CHECK(camera.backproject(px, depth).is_approx(p, 1e-9));
    const rtf::Ray<World> ray = camera.ray(px);
    CHECK(ray.origin.is_approx(camera.center(), 1e-12));
    CHECK(ray.direction.norm() == Approx(1).epsilon(1e-15));
    CHECK(ray.at((p - camera.center()).norm()).is_approx(p, 1e-9));
  }
  Random r2;
  const Cam camera = random_camera(r2);
  CHECK_THROWS_WITH(camera.backproject(rtf::Pixel<double>(10, 10), -1.0), ContainsSubstring("depth must be"));
  CHECK_THROWS_AS(camera.backproject(rtf::Pixel<double>::invalid(), 1.0), rtf::InvalidArgument);
  CHECK_THROWS_AS(camera.ray(rtf::Pixel<double>::invalid()), rtf::InvalidArgument);
}

TEST_CASE("camera: look_at puts the target on the principal point, up up in the image") {
  const K k(500, 500, 320, 240);
  const rtf::Point<World> eye(1, 2, 3), target(-2, 0.5, 1);
  const Cam camera = Cam::look_at(k, eye, target, rtf::Vector<World>(0, 0, 1));
  CHECK(camera.center().is_approx(eye, 1e-15));
  CHECK(camera.project(target).is_approx(rtf::Pixel<double>(320, 240), 1e-9));
  // A point above the target (world +z) appears above the principal point: smaller v.
  CHECK(camera.project(target + rtf::Vector<World>(0, 0, 0.5)).v() < 240);
  // x right, y down, z forward form a right-handed rotation.
  CHECK(camera.pose().rotation().matrix().determinant() == Approx(1));
  CHECK_THROWS_WITH(Cam::look_at(k, eye, eye, rtf::Vector<World>(0, 0, 1)), ContainsSubstring("same point"));
  CHECK_THROWS_WITH(
      Cam::look_at(k, rtf::Point<World>(0, 0, 0), rtf::Point<World>(0, 0, 5), rtf::Vector<World>(0, 0, 2)),
      ContainsSubstring("parallel"));
}

TEST_CASE("camera: from_projection_matrix recovers K, R and C for any scale of either sign") {
  Random random;
  for (int i = 0; i < 1000; ++i) {
    const Cam camera = random_camera(random, i % 2 ? random.uniform(-5, 5) : 0.0);
    const double scale = random.uniform(0.01, 100) * (i % 3 == 0 ? -1 : 1);
    const Cam recovered = Cam::from_projection_matrix(Eigen::Matrix<double, 3, 4>(scale * camera.projection_matrix()));
    CAPTURE(i, scale);
    const Eigen::Matrix3d k0 = camera.intrinsics().matrix(), k1 = recovered.intrinsics().matrix();
    CHECK(max_abs_diff(k1, k0) <= 1e-9 * k0.cwiseAbs().maxCoeff());
    CHECK(recovered.intrinsics().fx() > 0);
    CHECK(recovered.intrinsics().fy() > 0);
    CHECK(recovered.extrinsics().rotation().is_approx(camera.extrinsics().rotation(), 1e-9));
    CHECK(recovered.center().is_approx(camera.center(), 1e-9 * std::max(1.0, camera.center().vector().norm())));
  }
  Eigen::Matrix<double, 3, 4> rank2 = random_camera(random).projection_matrix();
  rank2.row(2) = rank2.row(0) + rank2.row(1);
  CHECK_THROWS_WITH(Cam::from_projection_matrix(rank2), ContainsSubstring("singular"));
  Eigen::Matrix<double, 3, 4> with_nan = random_camera(random).projection_matrix();
  with_nan(1, 1) = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(Cam::from_projection_matrix(with_nan), rtf::InvalidArgument);
}

TEST_CASE("camera: from_projection_matrix of the 24 axis-aligned rotations is exact, zeros found by the RQ included") {
  // R a signed permutation (det +1): M = K R holds K's entries, permuted and signed, so two
  // of the three Givens rotations meet an entry that is zero already, some with both entries of
  // their row zero, and every rotation is exact (c, s in {0, +-1}).
  const K k(800, 700, 320, 240, 3);
  const rtf::Vector<Camera> t(0.25, -0.5, 2.0);
  int rotations = 0;
  for (const auto& axes : {std::array<int, 3>{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}) {
    for (int signs = 0; signs < 8; ++signs) {
      Eigen::Matrix3d r = Eigen::Matrix3d::Zero();
      for (int i = 0; i < 3; ++i) r(i, axes[static_cast<std::size_t>(i)]) = (signs >> i) & 1 ? -1.0 : 1.0;
      if (r.determinant() < 0) continue;
      ++rotations;
      const Cam camera(k, rtf::Transform<Camera, World>(rtf::Rotation<Camera, World>::from_matrix(r), t));
      CAPTURE(r);
      for (const double scale : {1.0, -3.0}) {
        const Cam recovered =
            Cam::from_projection_matrix(Eigen::Matrix<double, 3, 4>(scale * camera.projection_matrix()));
        CHECK(recovered.extrinsics().rotation().matrix() == r);
        CHECK(max_abs_diff(recovered.intrinsics().matrix(), k.matrix()) <= 4 * eps * 800);
        CHECK(max_abs_diff(recovered.extrinsics().translation().eigen(), t.eigen()) <= 4 * eps * 2);
      }
    }
  }
  CHECK(rotations == 24);
}

TEST_CASE("camera: agrees with cv2.projectPoints to 1e-9 px") {
  const auto rows = read_csv("camera_projection.csv");
  REQUIRE(rows.size() == 1000);
  for (const auto& row : rows) {
    std::vector<double> v;
    for (std::size_t i = 1; i < row.size(); ++i) v.push_back(std::stod(row[i]));
    const K k(v[0], v[1], v[2], v[3]);
    // OpenCV's rvec is the rotation vector of R (world -> camera): rtf's from_rotation_vector.
    const auto r = rtf::Rotation<Camera, World>::from_rotation_vector(Eigen::Vector3d(v[4], v[5], v[6]));
    const Cam camera(k, rtf::Transform<Camera, World>(r, rtf::Vector<Camera>(v[7], v[8], v[9])));
    const rtf::Pixel<double> px = camera.project(rtf::Point<World>(v[10], v[11], v[12]));
    CHECK(std::abs(px.u() - v[13]) < 1e-9);
    CHECK(std::abs(px.v() - v[14]) < 1e-9);
  }
}

TEST_CASE("camera: decomposition matches cv2.decomposeProjectionMatrix where OpenCV is right") {
  const auto rows = read_csv("camera_decomposition.csv");
  REQUIRE(rows.size() == 60);
  int opencv_wrong = 0;
  for (const auto& row : rows) {
    std::vector<double> v;
    for (std::size_t i = 1; i < row.size(); ++i) v.push_back(std::stod(row[i]));
    const double scale = v[0];
    Eigen::Matrix<double, 3, 4> p;
    for (int i = 0; i < 12; ++i) p(i / 4, i % 4) = v[static_cast<std::size_t>(1 + i)];
    Eigen::Matrix3d k_cv, r_cv, k_true, r_true;
    for (int i = 0; i < 9; ++i) {
      k_cv(i / 3, i % 3) = v[static_cast<std::size_t>(13 + i)];
      r_cv(i / 3, i % 3) = v[static_cast<std::size_t>(22 + i)];
      k_true(i / 3, i % 3) = v[static_cast<std::size_t>(34 + i)];
      r_true(i / 3, i % 3) = v[static_cast<std::size_t>(43 + i)];
    }
    const Eigen::Vector3d c_cv(v[31], v[32], v[33]), c_true(v[52], v[53], v[54]);
    const Cam camera = Cam::from_projection_matrix(p);
    CAPTURE(row[0], scale);
    // rtf recovers the camera P was built from, whatever the sign of the scale.
    CHECK(max_abs_diff(camera.intrinsics().matrix(), k_true) <= 1e-9 * k_true.cwiseAbs().maxCoeff());
    CHECK(max_abs_diff(camera.extrinsics().rotation().matrix(), r_true) <= 1e-9);
    CHECK(max_abs_diff(camera.center().eigen(), c_true) <= 1e-9 * std::max(1.0, c_true.norm()));
    if (scale > 0) {
      // OpenCV agrees for positive scales.
      CHECK(max_abs_diff(camera.intrinsics().matrix(), k_cv) <= 1e-9 * k_cv.cwiseAbs().maxCoeff());
      CHECK(max_abs_diff(camera.extrinsics().rotation().matrix(), r_cv) <= 1e-9);
      CHECK(max_abs_diff(camera.center().eigen(), c_cv) <= 1e-9 * std::max(1.0, c_cv.norm()));
    } else if (k_cv(0, 0) < 0 || k_cv(1, 1) < 0) {
      // For a negatively scaled P OpenCV returns negative focal lengths; rtf does not.
      ++opencv_wrong;
    }
  }
  CHECK(opencv_wrong == 30);
}

namespace {
// The manif-style first-order check: f(x + d) - f(x - d) ~ 2 J d for each basis d.
template <class Camera_>
void check_jacobians(const Camera_& camera, const rtf::Point<World>& p) {
  const auto j = camera.project_with_jacobians(p);
  REQUIRE(j.pixel.is_valid());
  CHECK(j.pixel.is_approx(camera.project(p), 1e-12));
  const double h = 1e-6;
  for (int i = 0; i < 3; ++i) {
    const rtf::Vector<World> d(Eigen::Vector3d(Eigen::Vector3d::Unit(i) * h));
    const Eigen::Vector2d numeric = (camera.project(p + d).eigen() - camera.project(p - d).eigen()) / (2 * h);
    CHECK(max_abs_diff(numeric, j.J_pixel_point.matrix().col(i)) <
          1e-5 * std::max(1.0, j.J_pixel_point.matrix().col(i).norm()));
  }
  for (int i = 0; i < 6; ++i) {
    const Eigen::Matrix<double, 6, 1> d = Eigen::Matrix<double, 6, 1>::Unit(i) * h;
    const auto moved = [&](double sign) {
      const auto extrinsics = rtf::exp(rtf::Twist<Camera>(Eigen::Matrix<double, 6, 1>(sign * d))) * camera.extrinsics();
      return Camera_(camera.intrinsics(), extrinsics, camera.distortion()).project(p).eigen();
    };
    const Eigen::Vector2d numeric = (moved(1) - moved(-1)) / (2 * h);
    CHECK(max_abs_diff(numeric, j.J_pixel_pose.matrix().col(i)) <
          1e-5 * std::max(1.0, j.J_pixel_pose.matrix().col(i).norm()));
  }
  // The right perturbation, extrinsics * exp(delta_world), by the typed chain rule.
  const rtf::Jacobian<rtf::Pixel<double>, rtf::Twist<World>> right =
      j.J_pixel_pose * rtf::adjoint_jacobian(camera.extrinsics());
  for (int i = 0; i < 6; ++i) {
    const Eigen::Matrix<double, 6, 1> d = Eigen::Matrix<double, 6, 1>::Unit(i) * h;
    const auto moved = [&](double sign) {
      const auto extrinsics = camera.extrinsics() * rtf::exp(rtf::Twist<World>(Eigen::Matrix<double, 6, 1>(sign * d)));
      return Camera_(camera.intrinsics(), extrinsics, camera.distortion()).project(p).eigen();
    };
    const Eigen::Vector2d numeric = (moved(1) - moved(-1)) / (2 * h);
    CHECK(max_abs_diff(numeric, right.matrix().col(i)) < 1e-5 * std::max(1.0, right.matrix().col(i).norm()));
  }
  const rtf::Intrinsics<double>& k = camera.intrinsics();
  const double params[5] = {k.fx(), k.fy(), k.cx(), k.cy(), k.skew()};
  for (int i = 0; i < 5; ++i) {
    const auto moved = [&](double sign) {
      double q[5] = {params[0], params[1], params[2], params[3], params[4]};
      q[i] += sign * h;
      return Camera_(rtf::Intrinsics<double>(q[0], q[1], q[2], q[3], q[4]), camera.extrinsics(), camera.distortion())
          .project(p)
          .eigen();
    };
    const Eigen::Vector2d numeric = (moved(1) - moved(-1)) / (2 * h);
    // u and v are linear in the intrinsics: only rounding of |pixel| / h remains.
    CHECK(max_abs_diff(numeric, j.J_pixel_intrinsics.col(i)) < 1e-8 * std::max(1.0, j.pixel.eigen().norm()));
  }
}
}  // namespace

TEST_CASE("camera: Jacobians of projection match first-order perturbations") {
  Random random;
  for (int i = 0; i < 100; ++i) {
    const Cam plain = random_camera(random, random.uniform(-3, 3));
    const rtf::Point<World> p = point_in_front(random, plain);
    check_jacobians(plain, p);
    check_jacobians(rtf::Camera<Camera, World, rtf::RadialTangential<double>>(plain.intrinsics(), plain.extrinsics(),
                                                                              {-0.2, 0.05, 1e-3, -1e-3, 0.002}),
                    p);
    check_jacobians(rtf::Camera<Camera, World, rtf::RationalThinPrism<double>>(
                        plain.intrinsics(), plain.extrinsics(),
                        {-0.2, 0.05, 1e-3, -1e-3, 0.002, 0.1, -0.02, 3e-3, 1e-3, -5e-4, 2e-3, 1e-4}),
                    p);
    check_jacobians(rtf::Camera<Camera, World, rtf::Fisheye<double>>(plain.intrinsics(), plain.extrinsics(),
                                                                     {0.02, -0.01, 0.003, -0.001}),
                    p);
  }
  const Cam camera = random_camera(random);
  const auto behind = camera.project_with_jacobians(camera.pose() * rtf::Point<Camera>(0, 0, -1));
  CHECK_FALSE(behind.pixel.is_valid());
  CHECK(behind.J_pixel_pose.matrix().array().isNaN().all());
  CHECK(behind.J_pixel_point.matrix().array().isNaN().all());
}

TEST_CASE("camera: skew is honoured, where cv2.projectPoints ignores it") {
  const auto rows = read_csv("camera_skew.csv");
  REQUIRE(rows.size() == 50);
  for (const auto& row : rows) {
    std::vector<double> v;
    for (std::size_t i = 1; i < row.size(); ++i) v.push_back(std::stod(row[i]));
    const Cam camera(K(v[0], v[1], v[2], v[3], v[4]),
                     rtf::Transform<Camera, World>(
                         rtf::Rotation<Camera, World>::from_rotation_vector(Eigen::Vector3d(v[5], v[6], v[7])),
                         rtf::Vector<Camera>(v[8], v[9], v[10])));
    const rtf::Pixel<double> px = camera.project(rtf::Point<World>(v[11], v[12], v[13]));
    const rtf::Pixel<double> opencv(v[14], v[15]), exact(v[16], v[17]);
    CHECK(px.is_approx(exact, 1e-9));
    // OpenCV's answer is off by skew * y / z: rtf must not agree with it.
    CHECK(std::abs(px.u() - opencv.u()) > 1e-3);
    CHECK(std::abs(px.v() - opencv.v()) < 1e-9);  // v does not involve the skew
  }
}

TEST_CASE("camera: float cameras project like double ones") {
  Random random;
  for (int i = 0; i < 100; ++i) {
    const Cam camera = random_camera(random, 2.0);
    const rtf::Point<World> p = point_in_front(random, camera);
    const rtf::Camera<Camera, World, float> f(
        rtf::Intrinsics<float>(float(camera.intrinsics().fx()), float(camera.intrinsics().fy()),
                               float(camera.intrinsics().cx()), float(camera.intrinsics().cy()), 2.0f),
        camera.extrinsics().cast<float>());
    const rtf::Pixel<float> pf = f.project(p.cast<float>());
    CHECK(std::abs(double(pf.u()) - camera.project(p).u()) < 1e-2);
    CHECK(std::abs(double(pf.v()) - camera.project(p).v()) < 1e-2);
  }
}
