// Scale invariance of the checked factories and decompositions (DESIGN 12): for s * M
// representable, the answer for s * M is the answer for M, at s = 1e-300, 1e-150, 1, 1e150,
// 1e300 and at the ends of the double range; an input that cannot be answered is rejected
// with a message naming the real defect, never answered with Inf or NaN.
#include <rtf/rtf.hpp>

#include <cfloat>
#include <cmath>
#include <limits>
#include <vector>

#include "catch.hpp"
#include "rtf_test.hpp"

using namespace rtf_test;
using Catch::Matchers::ContainsSubstring;
using R = rtf::Rotation<World, Body>;
using P3 = rtf::Projective3<World, World>;
using A3 = rtf::Affine3<World, World>;
using H3 = rtf::Homogeneous3<World>;
using R2 = rtf::Rotation2<World, Body>;
using PinholeCamera = rtf::Camera<Camera, World>;

namespace {

const std::vector<double> scales = {1e-300, 1e-150, 1.0, 1e150, 1e300};

double orthonormality(const Eigen::Matrix3d& r) {
  return (r * r.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
}

Eigen::Matrix3d rot_x(double angle) {
  Eigen::Matrix3d r;
  r << 1, 0, 0, 0, std::cos(angle), -std::sin(angle), 0, std::sin(angle), std::cos(angle);
  return r;
}

}  // namespace

TEST_CASE("scale invariance: from_axis_angle takes an axis of any representable length") {
  const Eigen::Vector3d axis(0.3, -0.5, 0.8);
  const Eigen::Matrix3d expected = R::from_axis_angle(axis, 0.7).matrix();
  for (const double s : scales) {
    INFO("scale " << s);
    CHECK(max_abs_diff(R::from_axis_angle(Eigen::Vector3d(s * axis), 0.7).matrix(), expected) <= 4 * eps);
  }
  // (0, DBL_MAX, 0) is the y axis; its squared norm overflows, its direction does not.
  const Eigen::Matrix3d about_y = R::from_axis_angle(Eigen::Vector3d(0, DBL_MAX, 0), 1.0).matrix();
  CHECK(max_abs_diff(about_y, R::from_axis_angle(Eigen::Vector3d::UnitY(), 1.0).matrix()) <= 2 * eps);
  CHECK(max_abs_diff(R::from_axis_angle(Eigen::Vector3d(0, 0, DBL_TRUE_MIN), 1.0).matrix(),
                     R::from_axis_angle(Eigen::Vector3d::UnitZ(), 1.0).matrix()) <= 2 * eps);
  CHECK_THROWS_WITH(R::from_axis_angle(Eigen::Vector3d::Zero(), 1.0), ContainsSubstring("axis is zero"));
}

TEST_CASE("scale invariance: a quaternion of any representable length gives its rotation") {
  const Eigen::Vector4d wxyz(0.6, -0.2, 0.7, 0.1);
  const Eigen::Matrix3d expected = R::from_wxyz(wxyz(0), wxyz(1), wxyz(2), wxyz(3)).matrix();
  for (const double s : scales) {
    INFO("scale " << s);
    const Eigen::Vector4d q = s * wxyz;
    CHECK(max_abs_diff(R::from_wxyz(q(0), q(1), q(2), q(3)).matrix(), expected) <= 4 * eps);
    CHECK(max_abs_diff(R::from_xyzw(q(1), q(2), q(3), q(0)).matrix(), expected) <= 4 * eps);
  }
  // The half turn about x, at the top of the range and at its bottom.
  const Eigen::Matrix3d half_turn = Eigen::Vector3d(1, -1, -1).asDiagonal();
  CHECK(R::from_wxyz(0, DBL_MAX, 0, 0).matrix() == half_turn);
  CHECK(R::from_wxyz(0, DBL_TRUE_MIN, 0, 0).matrix() == half_turn);
  // w = 2.2e-308 next to x = 1e-159: the rotation is the half turn, up to w / x = 2e-149.
  const Eigen::Matrix3d nearly = R::from_wxyz(2.2e-308, 1e-159, 0, 0).matrix();
  CHECK(orthonormality(nearly) <= 2 * eps);
  CHECK(max_abs_diff(nearly, half_turn) <= 2 * eps);
}

TEST_CASE("scale invariance: rotation vectors from 1e-300 to 1e300 radians") {
  for (const double s : scales) {
    INFO("angle " << s);
    const Eigen::Matrix3d r = R::from_rotation_vector(Eigen::Vector3d(s, 0, 0)).matrix();
    CHECK(r.allFinite());
    CHECK(orthonormality(r) <= 4 * eps);
    // std::sin and std::cos reduce any double argument exactly.
    CHECK(max_abs_diff(r, rot_x(s)) <= 4 * eps);
    // The unchecked exp (for optimizers) agrees.
    CHECK(R::from_rotation_vector_unchecked(Eigen::Vector3d(s, 0, 0)).matrix() == r);
  }
  // Each component representable, the length not: no angle to take the sine of.
  CHECK_THROWS_WITH(R::from_rotation_vector(Eigen::Vector3d(DBL_MAX, DBL_MAX, 0)),
                    ContainsSubstring("longer than the largest representable angle"));
  CHECK_FALSE(R::try_from_rotation_vector(Eigen::Vector3d(DBL_MAX, DBL_MAX, 0)));
}

TEST_CASE("scale invariance: nearest of s M is nearest of M, in space and in the plane") {
  Random random(23);
  for (int i = 0; i < 50; ++i) {
    const Eigen::Matrix3d m = random.rotation() + 0.2 * Eigen::Matrix3d::Random();
    const Eigen::Matrix3d expected = R::nearest(m).matrix();
    const Eigen::Matrix2d m2 = Eigen::Matrix2d::Random() + Eigen::Matrix2d::Identity();
    const Eigen::Matrix2d expected2 = R2::nearest(m2).matrix();
    for (const double s : {1e-300, 1e-150, 1.0, 1e150, 1e300, DBL_MAX / 4}) {
      INFO("scale " << s);
      CHECK(max_abs_diff(R::nearest(Eigen::Matrix3d(s * m)).matrix(), expected) <= 8 * eps);
      CHECK(max_abs_diff(R2::nearest(Eigen::Matrix2d(s * m2)).matrix(), expected2) <= 4 * eps);
    }
  }
  // A matrix of rank 1 stays rejected at every scale, for the reason that holds.
  const Eigen::Matrix3d rank_one = Eigen::Vector3d(1, 2, 3) * Eigen::RowVector3d(1, 0, 1);
  for (const double s : scales) {
    CHECK_THROWS_WITH(R::nearest(Eigen::Matrix3d(s * rank_one)), ContainsSubstring("rank < 2"));
  }
}

TEST_CASE("scale invariance: projective and affine inverses at every scale") {
  Eigen::Matrix4d h;
  h << 2, 0.5, 0, 1, 0.1, 1.5, 0.2, -1, 0, 0.3, 1, 2, 0.01, 0.02, 0.03, 1;
  const Eigen::Matrix4d h_inverse = P3(h).inverse().matrix();
  for (const double s : scales) {
    INFO("scale " << s);
    const P3 scaled(Eigen::Matrix4d(s * h));
    // (s H)^-1 = H^-1 / s, entry by entry to rounding.
    CHECK(max_abs_diff(Eigen::Matrix4d(scaled.inverse().matrix() * s), h_inverse) <= 64 * eps);
    CHECK(scaled.try_inverse().has_value());
    CHECK(P3(Eigen::Matrix4d(s * Eigen::Matrix4d::Identity())).inverse().matrix().allFinite());
    const A3 a = A3::scaling(s);
    CHECK(max_abs_diff(Eigen::Matrix3d(a.inverse().linear() * s), Eigen::Matrix3d::Identity()) <= 2 * eps);
  }
  // Singular at every scale, and an inverse beyond the range is refused, not returned as Inf.
  Eigen::Matrix4d singular = h;
  singular.row(2) = singular.row(0) + singular.row(1);
  for (const double s : scales) {
    CHECK_THROWS_WITH(P3(Eigen::Matrix4d(s * singular)).inverse(), ContainsSubstring("singular"));
  }
  const P3 tiny(Eigen::Matrix4d(DBL_TRUE_MIN * Eigen::Matrix4d::Identity()));
  CHECK_THROWS_WITH(tiny.inverse(), ContainsSubstring("the inverse overflows"));
  CHECK_FALSE(tiny.try_inverse());
}

TEST_CASE("scale invariance: decomposing s P gives the camera of P") {
  const rtf::Intrinsics<double> k(800, 780, 320, 240, 0.5);
  const auto camera =
      PinholeCamera::look_at(k, rtf::Point<World>(1, -2, -5), rtf::Point<World>(0, 0, 0), rtf::Vector<World>(0, -1, 0));
  const Eigen::Matrix<double, 3, 4> p = camera.projection_matrix();
  for (const double s : {1e-300, 1e-150, 1e-109, 1.0, 1e104, 1e150, 1e300, DBL_MAX / 1e4}) {
    INFO("scale " << s);
    const auto found = PinholeCamera::from_projection_matrix(Eigen::Matrix<double, 3, 4>(s * p));
    CHECK(found.intrinsics().is_approx(k, 1e-12));
    CHECK(found.extrinsics().is_approx(camera.extrinsics(), 1e-12));
    const auto negative = PinholeCamera::from_projection_matrix(Eigen::Matrix<double, 3, 4>(-s * p));
    CHECK(negative.extrinsics().is_approx(camera.extrinsics(), 1e-12));
  }
  // A left block of 1e-300 next to a last column of 1e300: t = 1e600 is not a double.
  Eigen::Matrix<double, 3, 4> extreme = Eigen::Matrix<double, 3, 4>::Zero();
  extreme.leftCols<3>() = 1e-300 * Eigen::Matrix3d::Identity();
  extreme.col(3) = Eigen::Vector3d(1e300, 0, 0);
  CHECK_THROWS_WITH(PinholeCamera::from_projection_matrix(extreme), ContainsSubstring("beyond the scalar's range"));
  CHECK_FALSE(PinholeCamera::try_from_projection_matrix(extreme));
  // An entry of DBL_MAX with an ordinary camera otherwise: the last column is then too large.
  Eigen::Matrix<double, 3, 4> huge_t = p;
  huge_t(0, 3) = DBL_MAX;
  const auto decomposed = PinholeCamera::try_from_projection_matrix(huge_t);
  if (decomposed) {
    CHECK(decomposed->extrinsics().translation().eigen().allFinite());
    CHECK(decomposed->intrinsics().inverse_matrix().allFinite());
  }
}

TEST_CASE("scale invariance: intrinsics are accepted only when K^-1 is representable") {
  for (const double f : {1e-300, 1e-150, 1.0, 1e150, 1e300}) {
    INFO("focal length " << f);
    const rtf::Intrinsics<double> k(f, f, 0, 0);
    CHECK(k.inverse_matrix().allFinite());
    CHECK(k.inverse_matrix()(0, 0) == 1 / f);
  }
  // fx fy of DBL_MIN^2 underflows; K^-1 entries are computed without that product.
  const rtf::Intrinsics<double> smallest(DBL_MIN, DBL_MIN, 0, 0, 0);
  CHECK(smallest.inverse_matrix().allFinite());
  const rtf::Intrinsics<double> with_skew(1e-160, 1e-160, 1e-170, 1e-170, 1e-170);
  CHECK(with_skew.inverse_matrix().allFinite());
  CHECK(std::abs(with_skew.inverse_matrix()(0, 1) + 1e-170 / 1e-160 / 1e-160) <= 1e150 * eps);
  // A principal point of 10 with focal lengths of DBL_MIN: -cx / fx is -4.5e308, not a double.
  CHECK_THROWS_WITH(rtf::Intrinsics<double>(DBL_MIN, DBL_MIN, 10, 0), ContainsSubstring("K^-1 is not representable"));
  CHECK_FALSE(rtf::Intrinsics<double>::try_from_parameters(DBL_MIN, DBL_MIN, 10, 0));
}

TEST_CASE("scale invariance: homogeneous points never turn into Inf") {
  for (const double s : scales) {
    INFO("scale " << s);
    const H3 h(Eigen::Vector4d(s * 1, s * 2, s * 3, s * 4));
    CHECK(max_abs_diff(h.to_point().eigen(), Eigen::Vector3d(0.25, 0.5, 0.75)) <= eps);
    CHECK(h.normalized().is_approx(H3(Eigen::Vector4d(1, 2, 3, 4))));
    CHECK(max_abs_diff(h.normalized().eigen(), Eigen::Vector4d(1, 2, 3, 4) / std::sqrt(30.0)) <= 2 * eps);
  }
  // w = 1e-300 next to x = 1e300: the point is beyond the range of double.
  const H3 far(Eigen::Vector4d(1e300, 0, 0, 1e-300));
  CHECK_FALSE(far.try_to_point());
  CHECK_THROWS_WITH(far.to_point(), ContainsSubstring("x / w overflows"));
}
