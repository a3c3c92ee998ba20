// Rotations stay rotations under any number of products (DESIGN 12): the peer stability
// tests of scipy (test_multiplication_stability) and Sophus (its float drift test), and the
// same bound through every product rtf has: rotation by rotation, transforms, *=, expressed_in,
// in the plane and in space, float and double.
#include <rtf/rtf.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "catch.hpp"
#include "rtf_test.hpp"

using namespace rtf_test;

namespace {

/// max |R R^T - I|, in units of the scalar's epsilon.
template <class Derived>
double orthonormality_in_eps(const Eigen::MatrixBase<Derived>& r) {
  using S = typename Derived::Scalar;
  using M = Eigen::Matrix<S, Derived::RowsAtCompileTime, Derived::RowsAtCompileTime>;
  const M gram = r * r.transpose();
  return double((gram - M::Identity()).cwiseAbs().maxCoeff()) / double(std::numeric_limits<S>::epsilon());
}

// What every product of rtf keeps: the Gram defect of its first columns within
// drift_tolerance (8 eps), so |R^T R - I| <= 2 x 8 eps plus the rounding of the cross product
// and of computing R R^T here.
constexpr double bound_in_eps = 24;

template <class S>
using Motion = rtf::Rotation<World, World, S>;

template <class S>
Motion<S> random_motion(Random& random) {
  return Motion<S>::from_matrix_unchecked(random.rotation<S>());
}

}  // namespace

TEMPLATE_TEST_CASE("drift: scipy's multiplication stability test: r = r * q * r, 50 times over 1000 rotations", "",
                   float, double) {
  using S = TestType;
  Random random(7);
  std::vector<Motion<S>> rs;
  for (int i = 0; i < 1000; ++i) rs.push_back(random_motion<S>(random));
  double worst = 0;
  for (int step = 0; step < 50; ++step) {
    const Motion<S> q = random_motion<S>(random);
    for (auto& r : rs) {
      r = r * q * r;
      worst = std::max(worst, orthonormality_in_eps(r.matrix()));
    }
    INFO("step " << step);
    REQUIRE(worst <= bound_in_eps);
  }
  // A plain product doubles the error with each step: |R R^T - I| = 2.37 at step 50.
  for (const auto& r : rs) CHECK(r.matrix().determinant() > S(0.99));
}

TEST_CASE("drift: Sophus's float drift test: 9000 products of nine rotations stay in SO(3) and on course") {
  Random random(11);
  // The float factors, and as the reference the exact rotations nearest to them in double:
  // the two chains then differ only by the rounding of the products.
  std::vector<Motion<float>> factors;
  std::vector<Eigen::Matrix3d> exact;
  for (int i = 0; i < 9; ++i) {
    factors.push_back(Motion<float>::from_matrix_unchecked(random.rotation<float>()));
    exact.push_back(Motion<double>::nearest(factors.back().matrix().cast<double>()).matrix());
  }
  Motion<float> product;
  Eigen::Matrix3d reference = Eigen::Matrix3d::Identity();
  double worst = 0;
  for (int i = 0; i < 9000; ++i) {
    product = product * factors[std::size_t(i % 9)];
    reference = (reference * exact[std::size_t(i % 9)]).eval();
    worst = std::max(worst, orthonormality_in_eps(product.matrix()));
  }
  INFO("distance from the exact product " << max_abs_diff(product.matrix().cast<double>(), reference));
  CHECK(worst <= bound_in_eps);
  // Sophus asks |q| - 1 <= 1e-5 of its quaternions; the direction must also stay right:
  // rounding in float walks the product away from the exact one by at most ~1e-4 here.
  CHECK(max_abs_diff(product.matrix().cast<double>(), reference) < 2e-4);
}

TEMPLATE_TEST_CASE("drift: every product of rtf keeps the bound through long chains", "", float, double) {
  using S = TestType;
  Random random(13);
  const auto r = [&] { return rtf::Rotation<World, World, S>::from_matrix_unchecked(random.rotation<S>()); };
  // Pure rotations as transforms, so that the doubling chains keep a zero translation.
  const auto t = [&] { return rtf::Transform<World, World, S>(r()); };
  rtf::Rotation<World, World, S> by_product, by_compound, by_similarity;
  rtf::Transform<World, World, S> transform, rotation_left, rotation_right;
  rtf::Rotation2<World, World, S> plane, plane_compound;
  rtf::Transform2<World, World, S> plane_transform;
  double worst = 0;
  for (int i = 0; i < 3000; ++i) {
    // Each chain doubles its own error in one of the factors, the fastest drift there is.
    by_product = by_product * r() * by_product;
    by_compound *= by_compound;
    by_compound *= r();
    by_similarity = (by_similarity * r()).expressed_in(rtf::Rotation<World, World, S>(by_similarity));
    transform = transform * t() * transform;
    rotation_left = r() * rotation_left * rotation_left;
    rotation_right = rotation_right * rotation_right.rotation() * r();
    const auto turn = rtf::Rotation2<World, World, S>::exp(S(random.angle()));
    plane = plane * turn * plane;
    plane_compound *= plane_compound;
    plane_compound *= turn;
    plane_transform =
        plane_transform * rtf::Transform2<World, World, S>(turn, rtf::Vector2<World, S>(1, 2)) * plane_transform;
    for (const double e :
         {orthonormality_in_eps(by_product.matrix()), orthonormality_in_eps(by_compound.matrix()),
          orthonormality_in_eps(by_similarity.matrix()), orthonormality_in_eps(transform.rotation().matrix()),
          orthonormality_in_eps(rotation_left.rotation().matrix()),
          orthonormality_in_eps(rotation_right.rotation().matrix()), orthonormality_in_eps(plane.matrix()),
          orthonormality_in_eps(plane_compound.matrix()), orthonormality_in_eps(plane_transform.rotation().matrix())}) {
      worst = std::max(worst, e);
    }
  }
  CHECK(worst <= bound_in_eps);
}

TEST_CASE("drift: a product differs from Eigen's only by the drift it removes") {
  Random random(17);
  double worst_difference = 0, worst_orthonormality = 0;
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Matrix3d a = random.rotation(), b = random.rotation();
    const Eigen::Matrix3d eigen = a * b;
    const auto product = (Motion<double>::from_matrix_unchecked(a) * Motion<double>::from_matrix_unchecked(b)).matrix();
    worst_difference =
        std::max(worst_difference, max_abs_diff(product, eigen) / std::numeric_limits<double>::epsilon());
    worst_orthonormality = std::max(worst_orthonormality, orthonormality_in_eps(product));
  }
  CHECK(worst_difference <= 8);
  CHECK(worst_orthonormality <= bound_in_eps);
  // Far from SO(3) (a factor 1e-6 off, as from a loose from_matrix), one product finds the
  // defect and re-orthonormalizes: a few eps are left.
  const Eigen::Matrix3d loose = random.rotation() * (Eigen::Matrix3d::Identity() + 1e-6 * Eigen::Matrix3d::Ones());
  const auto once = Motion<double>::from_matrix(loose, 1e-4) * Motion<double>();
  CHECK(orthonormality_in_eps(loose) > 1e9);
  CHECK(orthonormality_in_eps(once.matrix()) <= 8);
  // The repair keeps the first column's direction (Gram-Schmidt from column 0).
  CHECK(max_abs_diff(once.matrix().col(0), loose.col(0).normalized()) <= 4 * std::numeric_limits<double>::epsilon());
}

TEST_CASE("drift: NaN propagates through products, it is never projected into a number") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // exp is unchecked (for optimizers): NaN in, NaN out, and products keep it.
  const auto broken = rtf::exp(rtf::RotationVector<World>(Eigen::Vector3d(nan, 0, 0)));
  const auto product = broken * rtf::exp(rtf::RotationVector<World>(Eigen::Vector3d(0.1, 0.2, 0.3)));
  CHECK(product.matrix().hasNaN());
  auto compound = Motion<double>();
  compound *= broken;
  CHECK(compound.matrix().hasNaN());
}

TEMPLATE_TEST_CASE("drift: normalized() projects a loosely accepted rotation onto SO(3) and SO(2)", "", float, double) {
  using S = TestType;
  Random random(19);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Matrix<S, 3, 3> exact = random.rotation<S>();
    const Eigen::Matrix<S, 3, 3> loose = exact + Eigen::Matrix<S, 3, 3>::Constant(S(1e-4)) * S(random.uniform(-1, 1));
    const auto r = Motion<S>::from_matrix(loose, S(1e-2));
    CHECK(orthonormality_in_eps(r.normalized().matrix()) <= 4);
    // The polar factor is the nearest rotation: the SVD's answer.
    CHECK(max_abs_diff(r.normalized().matrix(), Motion<S>::nearest(loose).matrix()) <=
          16 * std::numeric_limits<S>::epsilon());
  }
}

namespace {

/// a * b for rotations given as matrices, without checking them: the product under test.
template <class S, int Dim>
Eigen::Matrix<S, Dim, Dim> typed_product(const Eigen::Matrix<S, Dim, Dim>& a, const Eigen::Matrix<S, Dim, Dim>& b) {
  if constexpr (Dim == 3) {
    return (Motion<S>::from_matrix_unchecked(a) * Motion<S>::from_matrix_unchecked(b)).matrix();
  } else {
    using Plane = rtf::Rotation2<World, World, S>;
    return (Plane::from_matrix_unchecked(a) * Plane::from_matrix_unchecked(b)).matrix();
  }
}

/// Whether the product of `a` and the identity kept a's columns (no repair) or made them
/// orthonormal (repaired); the columns' defects are exact multiples of eps, so each case
/// sits at a known multiple of drift_tolerance.
template <class S, int Dim>
void check_kept_or_repaired(const Eigen::Matrix<S, Dim, Dim>& a, bool repaired) {
  const Eigen::Matrix<S, Dim, Dim> product = typed_product<S, Dim>(a, Eigen::Matrix<S, Dim, Dim>::Identity());
  if (repaired) {
    CHECK(orthonormality_in_eps(product) <= 2);
  } else {
    CHECK(max_abs_diff(product.leftCols(Dim - 1), a.leftCols(Dim - 1)) == 0);
  }
}

}  // namespace

TEMPLATE_TEST_CASE("drift: the drift tolerance (8 eps of Gram defect) decides: 0.5x is kept, 2x repaired", "", float,
                   double) {
  using S = TestType;
  const S epsilon = std::numeric_limits<S>::epsilon();
  CHECK(rtf::detail::drift_tolerance<S>() == 8 * epsilon);
  for (const bool repaired : {false, true}) {
    // 0.5x the tolerance: a defect of 4 eps; 2x: 16 eps.
    const S k = repaired ? S(8) : S(2);
    INFO((repaired ? "2x the tolerance" : "0.5x the tolerance"));
    // |c0|^2 - 1 = (1 + k eps)^2 - 1 = 2 k eps (the square rounds to 1 + 2 k eps).
    Eigen::Matrix<S, 3, 3> a = Eigen::Matrix<S, 3, 3>::Identity();
    a(0, 0) = 1 + k * epsilon;
    check_kept_or_repaired<S, 3>(a, repaired);
    // |c1|^2 - 1, the same.
    a = Eigen::Matrix<S, 3, 3>::Identity();
    a(1, 1) = 1 + k * epsilon;
    check_kept_or_repaired<S, 3>(a, repaired);
    // c0 . c1 = 2 k eps, |c1|^2 - 1 = (2 k eps)^2, below the tolerance.
    a = Eigen::Matrix<S, 3, 3>::Identity();
    a(0, 1) = 2 * k * epsilon;
    check_kept_or_repaired<S, 3>(a, repaired);
    // A defect of the product's last column never survives: it is the cross product of the
    // first two. (a turned: a's stretched first column becomes the product's last.)
    Eigen::Matrix<S, 3, 3> turned;
    turned << 0, 0, 1, 1, 0, 0, 0, 1, 0;
    a = Eigen::Matrix<S, 3, 3>::Identity();
    a(0, 0) = 1 + k * epsilon;
    CHECK(max_abs_diff(typed_product<S, 3>(a, turned), turned) == 0);
    // The plane: |c0|^2 - 1 = 2 k eps.
    Eigen::Matrix<S, 2, 2> p = Eigen::Matrix<S, 2, 2>::Identity() * (1 + k * epsilon);
    check_kept_or_repaired<S, 2>(p, repaired);
  }
}

TEMPLATE_TEST_CASE(
    "drift: the drift tolerance is inclusive and exact: a defect of exactly 8 eps is kept, the next "
    "one repaired",
    "", float, double) {
  // Every form of the product decides alike at the boundary (the SSE2 form compares squares:
  // g^2 <= tol^2 exactly when |g| <= tol, tol being a power of two).
  using S = TestType;
  const S epsilon = std::numeric_limits<S>::epsilon();
  const S tolerance = rtf::detail::drift_tolerance<S>();
  // c0 . c1 = t exactly (the product with the identity is exact); |c1|^2 - 1 = t^2 rounds to 0.
  Eigen::Matrix<S, 3, 3> a = Eigen::Matrix<S, 3, 3>::Identity();
  a(0, 1) = tolerance;
  INFO("c0 . c1 = the tolerance");
  check_kept_or_repaired<S, 3>(a, false);
  a(0, 1) = std::nextafter(tolerance, S(1));
  INFO("c0 . c1 = the next number above it");
  check_kept_or_repaired<S, 3>(a, true);
  a(0, 1) = -tolerance;
  INFO("c0 . c1 = minus the tolerance");
  check_kept_or_repaired<S, 3>(a, false);
  // |c0|^2 - 1: (1 + 4 eps)^2 rounds to 1 + 8 eps, exactly the tolerance; (1 + 5 eps)^2 to
  // 1 + 10 eps, the next value the square takes above it.
  for (const int column : {0, 1}) {
    INFO("column " << column);
    a = Eigen::Matrix<S, 3, 3>::Identity();
    a(column, column) = 1 + 4 * epsilon;
    check_kept_or_repaired<S, 3>(a, false);
    a(column, column) = 1 + 5 * epsilon;
    check_kept_or_repaired<S, 3>(a, true);
    // Below 1: (1 - 4 eps)^2 = 1 - 8 eps + 16 eps^2 rounds to 1 - 8 eps (the spacing below 1 is
    // eps / 2); (1 - 4.5 eps)^2 to 1 - 9 eps.
    a(column, column) = 1 - 4 * epsilon;
    check_kept_or_repaired<S, 3>(a, false);
    a(column, column) = 1 - S(4.5) * epsilon;
    check_kept_or_repaired<S, 3>(a, true);
  }
}

TEMPLATE_TEST_CASE("drift: the last column is the cross product of the first two, a product of its factors to rounding",
                   "", float, double) {
  using S = TestType;
  Random random(23);
  double worst = 0;
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Matrix<S, 3, 3> a = random.rotation<S>(), b = random.rotation<S>();
    const Eigen::Matrix<S, 3, 3> r = typed_product<S, 3>(a, b);
    // Against the product of the same factors in long double.
    const Eigen::Matrix<long double, 3, 3> exact = a.template cast<long double>() * b.template cast<long double>();
    worst = std::max(worst, double((r.template cast<long double>() - exact).cwiseAbs().maxCoeff()));
    const Eigen::Matrix<S, 3, 1> c0 = r.col(0), c1 = r.col(1), c2 = r.col(2);
    CHECK(max_abs_diff(c2, c0.cross(c1)) <= 2 * std::numeric_limits<S>::epsilon());
  }
  // A few eps (the factors themselves are a few eps from SO(3); the cross product adds its own).
  CHECK(worst <= 8 * double(std::numeric_limits<S>::epsilon()));
}
