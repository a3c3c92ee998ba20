// Tests for rtf/detail/so3.hpp through Rotation: axis-angle, rotation vector,
// exp/log of SO(3) and its left Jacobian, exact at 0 and at pi.
#include <rtf/motion.hpp>
#include <rtf/rotation.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include "catch.hpp"
#include "reference_data.hpp"
#include "rtf_test.hpp"

using namespace rtf_test;
using Catch::Matchers::ContainsSubstring;
using R = rtf::Rotation<World, Body>;

namespace {
const std::vector<Eigen::Vector3d>& special_axes() {
  static const std::vector<Eigen::Vector3d> axes{Eigen::Vector3d::UnitX(),
                                                 Eigen::Vector3d::UnitY(),
                                                 Eigen::Vector3d::UnitZ(),
                                                 Eigen::Vector3d(1, 1, 1).normalized(),
                                                 Eigen::Vector3d(1, -2, 3).normalized(),
                                                 -Eigen::Vector3d(1, -2, 3).normalized()};
  return axes;
}
const std::vector<double>& special_angles() {
  static const std::vector<double> angles{0.0, 1e-12,     1e-9,      1e-6,      1e-3,       0.5, pi / 2,
                                          2.0, pi - 1e-3, pi - 1e-6, pi - 1e-9, pi - 1e-12, pi};
  return angles;
}

// The same axis-angle up to the documented ambiguities: any axis at angle 0, k or -k at pi.
bool same_axis_angle(const rtf::AxisAngle<double>& got, const Eigen::Vector3d& axis, double angle, double tol) {
  if (std::abs(got.angle - angle) > tol) return false;
  if (angle == 0.0) return true;
  if (angle == pi) return max_abs_diff(got.axis, axis) <= tol || max_abs_diff(got.axis, -axis) <= tol;
  return max_abs_diff(got.axis, axis) <= tol;
}
}  // namespace

TEST_CASE("axis_angle: from_axis_angle is Rodrigues' formula R_k,theta") {
  Random random;
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d k = random.vector().normalized();
    const double t = random.uniform(0, pi);
    CHECK(max_abs_diff(R::from_axis_angle(k, t).matrix(), Eigen::AngleAxisd(t, k).toRotationMatrix()) < 1e-15);
    CHECK(max_abs_diff(R::from_axis_angle(rtf::AxisAngle<double>{k, t}).matrix(), rtf::rot<World>(k, t).matrix()) ==
          0.0);
  }
}

TEST_CASE("axis_angle: the lecture's worked example R = Rx(60) Ry(30) Rz(90)") {
  const double deg = pi / 180;
  const R r =
      (rtf::rot_x<World>(60 * deg) * rtf::rot_y<World>(30 * deg) * rtf::rot_z<World>(90 * deg)).relabel<World, Body>();
  Eigen::Matrix3d printed;
  const double s3 = std::sqrt(3.0);
  printed << 0, -s3 / 2, 0.5, 0.5, -s3 / 4, -0.75, s3 / 2, 0.25, s3 / 4;
  CHECK(max_abs_diff(r.matrix(), printed) < 1e-15);
  CHECK(std::abs(r.matrix().trace()) < 1e-15);
  const rtf::AxisAngle<double> aa = r.to_axis_angle();
  CHECK(aa.angle == Approx(120 * deg).epsilon(1e-15));
  const Eigen::Vector3d k(1 / s3, 1 / (2 * s3) - 0.5, 1 / (2 * s3) + 0.5);
  CHECK(std::abs(k.norm() - 1) < 1e-15);  // already unit length, as the errata note
  CHECK(max_abs_diff(aa.axis, k) < 1e-15);
  // The lecture's own formulas agree here, where they are well conditioned.
  const double theta = std::acos((r.matrix().trace() - 1) / 2);
  const Eigen::Vector3d k_lecture =
      Eigen::Vector3d(r.matrix()(2, 1) - r.matrix()(1, 2), r.matrix()(0, 2) - r.matrix()(2, 0),
                      r.matrix()(1, 0) - r.matrix()(0, 1)) /
      (2 * std::sin(theta));
  CHECK(max_abs_diff(k_lecture, aa.axis) < 1e-15);
}

TEST_CASE("axis_angle: round trips are exact at and near 0 and pi, about every special axis") {
  for (const Eigen::Vector3d& k : special_axes()) {
    for (double t : special_angles()) {
      CAPTURE(k.transpose(), t);
      const R r = R::from_axis_angle(k, t);
      const rtf::AxisAngle<double> aa = r.to_axis_angle();
      // parameters -> R -> parameters within 1e-10 (modulo the documented ambiguity)
      CHECK(same_axis_angle(aa, k, t, 1e-10));
      CHECK(aa.angle >= 0.0);
      CHECK(aa.angle <= pi);
      // R -> parameters -> R within 1e-12
      CHECK(max_abs_diff(R::from_axis_angle(aa).matrix(), r.matrix()) < 1e-12);
      // The rotation vector and exp/log agree with it.
      const Eigen::Vector3d w = r.to_rotation_vector();
      CHECK(max_abs_diff(R::from_rotation_vector(w).matrix(), r.matrix()) < 1e-12);
      CHECK(max_abs_diff(R::from_rotation_vector_unchecked(r.to_rotation_vector()).matrix(), r.matrix()) < 1e-12);
      if (t < pi) CHECK(max_abs_diff(w, t * k) < 1e-10);
    }
  }
}

TEST_CASE("axis_angle: at angle 0 the axis is the documented (1, 0, 0)") {
  const rtf::AxisAngle<double> aa = R::identity().to_axis_angle();
  CHECK(aa.angle == 0.0);
  CHECK(aa.axis == Eigen::Vector3d::UnitX());
  CHECK(R::identity().to_rotation_vector() == Eigen::Vector3d::Zero());
  CHECK(R::identity().angle() == 0.0);
}

TEST_CASE("axis_angle: at exactly pi the axis's largest component is positive") {
  for (const Eigen::Vector3d& k : special_axes()) {
    const Eigen::Matrix3d m = 2 * k * k.transpose() - Eigen::Matrix3d::Identity();  // exactly-pi rotation
    const rtf::AxisAngle<double> aa = R::from_matrix(m).to_axis_angle();
    CHECK(aa.angle == Approx(pi).epsilon(1e-15));
    Eigen::Index largest;
    aa.axis.cwiseAbs().maxCoeff(&largest);
    CHECK(aa.axis(largest) > 0);
    CHECK(std::abs(std::abs(aa.axis.dot(k)) - 1) < 1e-15);
  }
}

TEST_CASE("axis_angle: the lecture's formula is ill-conditioned where rtf is not") {
  // Near 0, acos((tr - 1) / 2) loses half the digits; rtf keeps the angle to ~1e-16.
  const double t = 1e-9;
  const R r = R::from_axis_angle(Eigen::Vector3d::UnitZ(), t);
  const double lecture = std::acos(std::min(1.0, (r.matrix().trace() - 1) / 2));
  CHECK(std::abs(lecture - t) > 1e-10);  // the lecture's formula is off by orders of magnitude
  CHECK(std::abs(r.angle() - t) < 1e-22);
}

TEST_CASE("axis_angle: reference rotation vectors (scipy, cross-checked with transforms3d)") {
  const auto rotations = reference_rotations();
  REQUIRE(rotations.size() >= 300);
  for (const auto& ref : rotations) {
    const R r = R::from_matrix(ref.matrix, 1e-12);
    const Eigen::Vector3d w = r.to_rotation_vector();
    const double angle = ref.rotation_vector.norm();
    if (angle < pi - 1e-6) {
      CHECK(max_abs_diff(w, ref.rotation_vector) < 1e-12);
    } else {
      CHECK(std::abs(w.norm() - angle) < 1e-12);  // near pi, +-k: compare the rotation
    }
    CHECK(max_abs_diff(R::from_rotation_vector(ref.rotation_vector).matrix(), ref.matrix) < 1e-12);
  }
}

TEMPLATE_TEST_CASE("axis_angle: round trips on 10^4 random rotations", "", float, double) {
  using S = TestType;
  const S matrix_tol = std::is_same_v<S, float> ? S(1e-5) : S(1e-12);
  const S param_tol = std::is_same_v<S, float> ? S(1e-5) : S(1e-10);
  Random random;
  for (int i = 0; i < 10000; ++i) {
    const Vec3<S> k = random.vector<S>().normalized();
    const S t = S(random.uniform(0, pi));
    const auto r = rtf::Rotation<World, Body, S>::from_axis_angle(k, t);
    const rtf::AxisAngle<S> aa = r.to_axis_angle();
    CHECK(max_abs_diff(rtf::Rotation<World, Body, S>::from_axis_angle(aa).matrix(), r.matrix()) <= matrix_tol);
    CHECK(std::abs(aa.angle - t) <= param_tol);
    // The axis of a rotation by t is determined to about eps / sin(t); skip t within
    // 1e-3 of pi in float, where that exceeds the bound.
    if (std::is_same_v<S, double> || t < S(pi - 1e-2)) CHECK(max_abs_diff(aa.axis, k) <= param_tol * 10);
    const auto via_log = rtf::Rotation<World, Body, S>::from_rotation_vector_unchecked(r.to_rotation_vector());
    CHECK(max_abs_diff(via_log.matrix(), r.matrix()) <= matrix_tol);
  }
}

TEST_CASE("axis_angle: 1e5 compositions of a small rotation stay in SO(3) with normalized() every 1000") {
  const auto step = R::from_axis_angle(Eigen::Vector3d(0.3, -1, 2), 1e-4).relabel<Body, Body>();
  R r;
  R unrepaired;
  for (int i = 1; i <= 100000; ++i) {
    r = r * step;
    unrepaired = unrepaired * step;
    if (i % 1000 == 0) r = r.normalized();
  }
  const auto defect = [](const R& x) {
    return max_abs_diff(x.matrix() * x.matrix().transpose(), Eigen::Matrix3d::Identity());
  };
  CHECK(defect(r) < 1e-9);
  CHECK(std::abs(r.matrix().determinant() - 1) < 1e-9);
  // The angle accumulated is still right: 1e5 * 1e-4 = 10 rad about the same axis.
  const double expected = std::fmod(10.0, 2 * pi);
  const double angle = expected > pi ? 2 * pi - expected : expected;
  CHECK(r.angle() == Approx(angle).epsilon(1e-9));
  CHECK(defect(unrepaired) >= defect(r));
}

TEST_CASE("axis_angle: bad input to the checked factories is an error, exp propagates NaN") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(R::from_axis_angle(Eigen::Vector3d::Zero(), 1.0), ContainsSubstring("axis is zero"));
  CHECK_THROWS_AS(R::from_axis_angle(Eigen::Vector3d(nan, 1, 0), 1.0), rtf::InvalidArgument);
  CHECK_THROWS_WITH(R::from_axis_angle(Eigen::Vector3d::UnitX(), nan), ContainsSubstring("NaN or Inf"));
  CHECK_THROWS_AS(R::from_axis_angle(Eigen::Vector3d::UnitX(), inf), rtf::InvalidArgument);
  CHECK_THROWS_WITH(R::from_rotation_vector(Eigen::Vector3d(0, inf, 0)), ContainsSubstring("NaN or Inf"));
  CHECK(R::from_rotation_vector_unchecked(Eigen::Vector3d(nan, 0, 0)).matrix().array().isNaN().any());
}

TEST_CASE("axis_angle: an axis and angle print with their unit") {
  std::ostringstream os;
  os << rtf::Rotation<World, Body>::from_axis_angle(Eigen::Vector3d(0, 0, 1), 0.5).to_axis_angle();
  CHECK(os.str() == "AxisAngle(axis (0, 0, 1), 0.5 rad)");
}
