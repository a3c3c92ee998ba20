// Tests for rtf/projective/affine.hpp: the lecture's basic transformation matrices
// (scaling, shear, reflection, translation) as typed affine maps, in 2-D and 3-D.
#include <rtf/motion.hpp>
#include <rtf/projective/affine.hpp>

#include <cmath>
#include <limits>

#include "catch.hpp"
#include "rtf_test.hpp"

using namespace rtf_test;
using Catch::Matchers::ContainsSubstring;
using A2 = rtf::Affine2<World, World>;
using A3 = rtf::Affine3<World, World>;

TEST_CASE("affine: the lecture's shear X' = X + sh_x Y, Y' = Y") {
  const double shx = 0.75;
  const A2 shear = A2::shear(0, 1, shx);
  for (const auto& [x, y] : {std::pair{1.0, 2.0}, std::pair{-3.0, 0.5}, std::pair{0.0, -4.0}}) {
    const rtf::Point2<World> p = shear * rtf::Point2<World>(x, y);
    CHECK(p.x() == x + shx * y);
    CHECK(p.y() == y);
  }
  // For column vectors the matrix is [[1, sh_x, 0], [0, 1, 0], [0, 0, 1]]; the slide
  // prints its transpose (the row-vector form), which on a column vector would shear Y.
  Eigen::Matrix3d expected;
  expected << 1, shx, 0, 0, 1, 0, 0, 0, 1;
  CHECK(shear.matrix() == expected);
}

TEST_CASE("affine: 3-D shears add a multiple of one coordinate to another") {
  const A3 xz = A3::shear(0, 2, 0.5);   // x' = x + 0.5 z
  const A3 yx = A3::shear(1, 0, -2.0);  // y' = y - 2 x
  const rtf::Point<World> p(1, 2, 3);
  CHECK(xz * p == rtf::Point<World>(2.5, 2, 3));
  CHECK(yx * p == rtf::Point<World>(1, 0, 3));
  CHECK_THROWS_AS(A3::shear(1, 1, 0.5), rtf::InvalidArgument);
  CHECK_THROWS_AS(A3::shear(0, 3, 0.5), rtf::InvalidArgument);
}

TEST_CASE("affine: isotropic and anisotropic scaling about the origin") {
  CHECK(A3::scaling(2.0) * rtf::Point<World>(1, -2, 3) == rtf::Point<World>(2, -4, 6));
  CHECK(A3::scaling(Eigen::Vector3d(1, 2, 3)) * rtf::Point<World>(1, 1, 1) == rtf::Point<World>(1, 2, 3));
  CHECK(A2::scaling(Eigen::Vector2d(-1, 0.5)) * rtf::Vector2<World>(2, 2) == rtf::Vector2<World>(-2, 1));
}

TEST_CASE("affine: reflections about coordinate planes and axes") {
  // 3-D: about the xy plane (normal z), the xz plane, the yz plane.
  CHECK(A3::reflection_across_axis_plane(2) * rtf::Point<World>(1, 2, 3) == rtf::Point<World>(1, 2, -3));
  CHECK(A3::reflection_across_axis_plane(1) * rtf::Point<World>(1, 2, 3) == rtf::Point<World>(1, -2, 3));
  CHECK(A3::reflection_across_axis_plane(0) * rtf::Point<World>(1, 2, 3) == rtf::Point<World>(-1, 2, 3));
  // 2-D: about the x axis flips y.
  CHECK(A2::reflection_across_axis_plane(1) * rtf::Point2<World>(1, 2) == rtf::Point2<World>(1, -2));
  CHECK_THROWS_AS(A2::reflection_across_axis_plane(2), rtf::InvalidArgument);
}

TEST_CASE("affine: reflection about an arbitrary plane or line through a point") {
  Random random;
  for (int i = 0; i < 100; ++i) {
    const rtf::Point<World> p(random.vector());
    const rtf::Vector<World> n(random.vector());
    const A3 m = A3::reflection(p, n);
    CHECK((m * m).is_approx(A3(), 1e-13));          // an involution
    CHECK(m.linear().determinant() == Approx(-1));  // orientation-reversing
    const rtf::Vector<World> along = n.cross(rtf::Vector<World>(random.vector()));
    CHECK((m * (p + along)).is_approx(p + along, 1e-12));  // the plane is fixed
    CHECK((m * n).is_approx(-n, 1e-13));                   // the normal flips
    const rtf::Point<World> q(random.vector());
    CHECK(((m * q) - p).norm() == Approx((q - p).norm()).epsilon(1e-13));
  }
  // 2-D: about the line through (1, 0) with normal (1, 1): (2, 1) -> (0, -1).
  const A2 m2 = A2::reflection(rtf::Point2<World>(1, 0), rtf::Vector2<World>(1, 1));
  CHECK((m2 * rtf::Point2<World>(2, 1)).is_approx(rtf::Point2<World>(0, -1), 1e-15));
  CHECK_THROWS_WITH(A3::reflection(rtf::Point<World>(), rtf::Vector<World>()), ContainsSubstring("normal is zero"));
}

TEST_CASE("affine: composition, inverse and the singular case") {
  Random random;
  for (int i = 0; i < 100; ++i) {
    const rtf::Affine3<World, Body> a(Eigen::Matrix3d(Eigen::Matrix3d::Random() + 3 * Eigen::Matrix3d::Identity()),
                                      Eigen::Vector3d(random.vector()));
    const rtf::Affine3<Body, Camera> b(Eigen::Matrix3d(Eigen::Matrix3d::Random() + 3 * Eigen::Matrix3d::Identity()),
                                       Eigen::Vector3d(random.vector()));
    const rtf::Affine3<World, Camera> ab = a * b;
    CHECK(max_abs_diff(ab.matrix(), a.matrix() * b.matrix()) < 1e-12);
    CHECK((a.inverse() * a).is_approx(rtf::Affine3<Body, Body>(), 1e-12));
    const rtf::Point<Camera> p(random.vector());
    CHECK((ab * p).is_approx(a * (b * p), 1e-11));
  }
  CHECK_THROWS_WITH(A3::scaling(Eigen::Vector3d(1, 0, 1)).inverse(), ContainsSubstring("singular"));
  CHECK_THROWS_AS((A2::shear(0, 1, 1.0) * A2::scaling(0.0)).inverse(), rtf::InvalidArgument);
}

TEST_CASE("affine: vectors ignore the translation and points at infinity stay at infinity") {
  const A3 m = A3::from_translation(Eigen::Vector3d(1, 2, 3)) * A3::scaling(2.0);
  CHECK(m * rtf::Vector<World>(1, 0, 0) == rtf::Vector<World>(2, 0, 0));
  CHECK(m * rtf::Point<World>(1, 0, 0) == rtf::Point<World>(3, 2, 3));
  const auto far = rtf::Homogeneous<World>::at_infinity(rtf::Vector<World>(1, 1, 0));
  const auto mapped = m * far;
  CHECK(mapped.is_at_infinity());
  CHECK(mapped.direction() == rtf::Vector<World>(2, 2, 0));
  const auto finite = m * rtf::Homogeneous<World>(rtf::Point<World>(1, 0, 0));
  CHECK(finite.to_point() == rtf::Point<World>(3, 2, 3));
}

TEST_CASE("affine: rigid maps convert freely and back only through the SE(n) check") {
  Random random;
  const rtf::Transform<World, Body> t(rtf::Rotation<World, Body>(random.rotation()),
                                      rtf::Vector<World>(random.vector()));
  const rtf::Affine3<World, Body> a(t);
  CHECK(a.matrix() == t.matrix());
  CHECK(a.to_transform() == t);
  const rtf::Affine2<World, Body> a2(
      rtf::Transform2<World, Body>(rtf::Rotation2<World, Body>::from_angle(0.3), rtf::Vector2<World>(1, 2)));
  CHECK(a2.to_transform().rotation().angle() == Approx(0.3));
  const A3 scaled = A3::scaling(1.5);
  CHECK_THROWS_WITH(scaled.to_transform(), ContainsSubstring("not orthonormal"));
  CHECK_FALSE(scaled.try_to_transform().has_value());
  CHECK_FALSE(A3::reflection_across_axis_plane(0).try_to_transform().has_value());
}

TEST_CASE("affine: bad matrices are rejected") {
  Eigen::Matrix4d bad_row = Eigen::Matrix4d::Identity();
  bad_row(3, 0) = 1;
  CHECK_THROWS_WITH(A3(bad_row), ContainsSubstring("last row"));
  Eigen::Matrix<double, 3, 4> with_nan = Eigen::Matrix<double, 3, 4>::Identity();
  with_nan(1, 3) = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(A3(with_nan), ContainsSubstring("NaN or Inf"));
}
