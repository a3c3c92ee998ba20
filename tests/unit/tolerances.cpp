// Every tolerance of rtf's checks at its boundary: a defect of half the tolerance is accepted,
// one of twice the tolerance is rejected (with the check's own message), for the default
// tolerance and an explicit one. A tolerance that silently grew or shrank by 2x fails here.
#include <rtf/rtf.hpp>

#include <cmath>
#include <limits>

#include "catch.hpp"
#include "rtf_test.hpp"

using namespace rtf_test;
using Catch::Matchers::ContainsSubstring;
using R = rtf::Rotation<World, Body>;
using R2 = rtf::Rotation2<World, Body>;
using K = rtf::Intrinsics<double>;
using T = rtf::Transform<World, Body>;
using T2 = rtf::Transform2<World, Body>;
using P3 = rtf::Projective3<World, World>;
using A3 = rtf::Affine3<World, World>;

namespace {

// diag(1 + e, 1, 1) rotated: max |M^T M - I| = 2e + e^2 exactly in real arithmetic; e is
// chosen so that the defect is `fraction` of `tolerance`.
Eigen::Matrix3d stretched(double fraction, double tolerance) {
  const double defect = fraction * tolerance;
  const double e = std::sqrt(1 + defect) - 1;  // 2e + e^2 = defect
  Eigen::Matrix3d m = Eigen::Vector3d(1 + e, 1, 1).asDiagonal();
  return m;
}

}  // namespace

TEST_CASE("tolerances: the orthonormality check of SO(3) and SO(2) at 0.5x and 2x") {
  for (const double tolerance : {rtf::default_tolerance<double>(), 1e-6, 1e-3}) {
    INFO("tolerance " << tolerance);
    CHECK(R::try_from_matrix(stretched(0.5, tolerance), tolerance).has_value());
    CHECK_THROWS_WITH(R::from_matrix(stretched(2, tolerance), tolerance), ContainsSubstring("not orthonormal"));
    const Eigen::Matrix2d half = stretched(0.5, tolerance).topLeftCorner<2, 2>();
    const Eigen::Matrix2d twice = stretched(2, tolerance).topLeftCorner<2, 2>();
    CHECK(R2::try_from_matrix(half, tolerance).has_value());
    CHECK_THROWS_WITH(R2::from_matrix(twice, tolerance), ContainsSubstring("not orthonormal"));
  }
  // The default is 1000 eps.
  CHECK(R::try_from_matrix(stretched(0.5, 1000 * eps)).has_value());
  CHECK_FALSE(R::try_from_matrix(stretched(2, 1000 * eps)));
}

TEST_CASE("tolerances: the determinant check of SO(3)") {
  // (1 + e) I: orthonormality defect 2e + e^2, determinant defect 3e + ..., so the
  // determinant check is the one that decides between 2e < tol < 3e.
  const double tolerance = 1e-6;
  const auto uniform = [](double e) { return Eigen::Matrix3d((1 + e) * Eigen::Matrix3d::Identity()); };
  CHECK(R::try_from_matrix(uniform(0.5 * tolerance / 3), tolerance).has_value());
  CHECK_THROWS_WITH(R::from_matrix(uniform(1.4 * tolerance / 3), tolerance), ContainsSubstring("determinant"));
}

TEST_CASE("tolerances: the last row of SE(3) and SE(2)") {
  for (const double tolerance : {rtf::default_tolerance<double>(), 1e-6}) {
    INFO("tolerance " << tolerance);
    Eigen::Matrix4d h = Eigen::Matrix4d::Identity();
    h(3, 1) = 0.5 * tolerance;
    CHECK(T::try_from_matrix(h, tolerance).has_value());
    h(3, 1) = 2 * tolerance;
    CHECK_THROWS_WITH(T::from_matrix(h, tolerance), ContainsSubstring("last row"));
    Eigen::Matrix3d h2 = Eigen::Matrix3d::Identity();
    h2(2, 2) = 1 + 0.5 * tolerance;
    CHECK(T2::try_from_matrix(h2, tolerance).has_value());
    h2(2, 2) = 1 + 2 * tolerance;
    CHECK_THROWS_WITH(T2::from_matrix(h2, tolerance), ContainsSubstring("last row"));
  }
}

TEST_CASE("tolerances: Intrinsics::from_matrix, relative to the focal lengths") {
  const double tolerance = 1e-8;
  Eigen::Matrix3d k;
  k << 800, 0.5, 320, 0, 780, 240, 0, 0, 1;
  Eigen::Matrix3d below = k;
  below(1, 0) = 0.5 * tolerance * 800;  // relative to the largest entry
  CHECK(K::try_from_matrix(below, tolerance).has_value());
  below(1, 0) = 2 * tolerance * 800;
  CHECK_THROWS_WITH(K::from_matrix(below, tolerance), ContainsSubstring("upper triangular"));
  Eigen::Matrix3d corner = k;
  corner(2, 2) = 1 + 0.5 * tolerance;
  CHECK(K::try_from_matrix(corner, tolerance).has_value());
  corner(2, 2) = 1 + 2 * tolerance;
  CHECK_FALSE(K::try_from_matrix(corner, tolerance));
}

TEST_CASE("tolerances: Projective::to_affine and Affine::to_transform") {
  const double tolerance = 1e-7;
  Eigen::Matrix4d h = Eigen::Matrix4d::Identity();
  h(3, 0) = 0.5 * tolerance;
  CHECK(P3(h).try_to_affine(tolerance).has_value());
  h(3, 0) = 2 * tolerance;
  CHECK_THROWS_WITH(P3(h).to_affine(tolerance), ContainsSubstring("perspective row is not zero"));
  Eigen::Matrix<double, 3, 4> m = Eigen::Matrix<double, 3, 4>::Zero();
  m.leftCols<3>() = stretched(0.5, tolerance);
  CHECK(A3(m).try_to_transform(tolerance).has_value());
  m.leftCols<3>() = stretched(2, tolerance);
  CHECK_THROWS_WITH(A3(m).to_transform(tolerance), ContainsSubstring("not orthonormal"));
}

TEST_CASE("tolerances: is_approx of rotations, transforms and points") {
  const double tolerance = 1e-9;
  const R r = R::from_axis_angle(Eigen::Vector3d(1, 2, 3), 0.4);
  // Rotations compare entrywise.
  const auto turned = [&](double angle) {
    return r * R::from_axis_angle(Eigen::Vector3d::UnitZ(), angle).relabel<Body, Body>();
  };
  const double entry_per_radian = (turned(1e-6).matrix() - r.matrix()).cwiseAbs().maxCoeff() / 1e-6;
  CHECK(r.is_approx(turned(0.5 * tolerance / entry_per_radian), tolerance));
  CHECK_FALSE(r.is_approx(turned(2 * tolerance / entry_per_radian), tolerance));
  // Translations relative to max(1, |d|): 0.5x and 2x at |d| = 1000.
  const T t(r, rtf::Vector<World>(1000, 0, 0));
  CHECK(t.is_approx(T(r, rtf::Vector<World>(1000 + 0.5 * tolerance * 1000, 0, 0)), tolerance));
  CHECK_FALSE(t.is_approx(T(r, rtf::Vector<World>(1000 + 2 * tolerance * 1000, 0, 0)), tolerance));
  // Points likewise, with the default tolerance too.
  const rtf::Point<World> p(1, 2, 3);
  CHECK(p.is_approx(rtf::Point<World>(1 + 0.5 * tolerance * 3, 2, 3), tolerance));
  CHECK_FALSE(p.is_approx(rtf::Point<World>(1 + 2 * tolerance * 3, 2, 3), tolerance));
  const double d = rtf::default_tolerance<double>();
  CHECK(p.is_approx(rtf::Point<World>(1 + 0.5 * d * 3, 2, 3)));
  CHECK_FALSE(p.is_approx(rtf::Point<World>(1 + 2 * d * 3, 2, 3)));
}
