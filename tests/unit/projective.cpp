// Tests for rtf/projective/projective.hpp: the lecture's generalized 4x4 matrix, block by
// block, composition, inverse, conversions and the mapping of lines.
#include <rtf/projective/projective.hpp>

#include <cmath>
#include <limits>

#include "catch.hpp"
#include "rtf_test.hpp"

using namespace rtf_test;
using Catch::Matchers::ContainsSubstring;
using P3 = rtf::Projective3<World, World>;
using P2 = rtf::Projective2<World, World>;
using H3 = rtf::Homogeneous<World>;

TEST_CASE("projective: translations l, m, n in the last column") {
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  t.topRightCorner<3, 1>() << 1, -2, 0.5;  // l, m, n
  const P3 h(t);
  CHECK(h.translation() == Eigen::Vector3d(1, -2, 0.5));
  CHECK((h * H3(rtf::Point<World>(1, 1, 1))).to_point() == rtf::Point<World>(2, -1, 1.5));
}

TEST_CASE("projective: the top-left block does local scaling, shear, rotation, reflection") {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() << 2, 0.5, 0, 0, -1, 0, 0, 0, 3;  // a d g / b e i / c f j
  const P3 h(m);
  CHECK(h.linear() == m.topLeftCorner<3, 3>());
  CHECK((h * H3(rtf::Point<World>(1, 2, 1))).to_point() == rtf::Point<World>(3, -2, 3));
}

TEST_CASE("projective: the perspective row p, q, r makes w depend on the point") {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.bottomLeftCorner<1, 3>() << 0.5, 0, 0.25;  // p q r
  const P3 h(m);
  CHECK(h.perspective_row() == Eigen::RowVector3d(0.5, 0, 0.25));
  // (x, y, z, 1) -> (x, y, z, p x + q y + r z + s).
  const auto mapped = h * H3(rtf::Point<World>(2, 4, 4));
  CHECK(mapped.w() == Approx(0.5 * 2 + 0.25 * 4 + 1));
  CHECK(mapped.to_point().is_approx(rtf::Point<World>(2.0 / 3, 4.0 / 3, 4.0 / 3), 1e-15));
  // A finite point can go to infinity: p x + q y + r z + s = 0.
  CHECK((h * H3(rtf::Point<World>(-2, 0, 0))).is_at_infinity());
}

TEST_CASE("projective: the overall scale s divides every coordinate") {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(3, 3) = 4;  // s
  const P3 h(m);
  CHECK(h.overall_scale() == 4);
  CHECK((h * H3(rtf::Point<World>(4, 8, -12))).to_point() == rtf::Point<World>(1, 2, -3));
  // Only the ratio matters: 4 I' and I with s = 4 are the same map up to scale.
  CHECK(h.is_approx(P3(Eigen::Matrix4d(-3 * m)), 1e-15));
  CHECK_FALSE(h.is_approx(P3(), 1e-3));
}

TEST_CASE("projective: composition, inverse up to scale, singular matrices") {
  Random random;
  for (int i = 0; i < 100; ++i) {
    const rtf::Projective3<World, Body> a(Eigen::Matrix4d(Eigen::Matrix4d::Random() + 3 * Eigen::Matrix4d::Identity()));
    const rtf::Projective3<Body, Camera> b(
        Eigen::Matrix4d(Eigen::Matrix4d::Random() + 3 * Eigen::Matrix4d::Identity()));
    CHECK(max_abs_diff((a * b).matrix(), a.matrix() * b.matrix()) < 1e-12);
    CHECK((a.inverse() * a).is_approx(rtf::Projective3<Body, Body>(), 1e-12));
    const rtf::Homogeneous<Camera> x{Eigen::Vector4d(Eigen::Vector4d::Random())};
    CHECK(((a * b) * x).is_approx(a * (b * x), 1e-12));
  }
  Eigen::Matrix4d singular = Eigen::Matrix4d::Identity();
  singular(2, 2) = 0;
  CHECK_THROWS_WITH(P3(singular).inverse(), ContainsSubstring("singular"));
  CHECK_THROWS_AS(P3(Eigen::Matrix4d::Zero()), rtf::InvalidArgument);
  Eigen::Matrix4d with_nan = Eigen::Matrix4d::Identity();
  with_nan(0, 1) = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(P3(with_nan), ContainsSubstring("NaN or Inf"));
}

TEST_CASE("projective: conversions are free one way and checked the other") {
  Random random;
  const rtf::Transform<World, Body> t(rtf::Rotation<World, Body>(random.rotation()),
                                      rtf::Vector<World>(random.vector()));
  const rtf::Projective3<World, Body> p(t);
  CHECK(p.matrix() == t.matrix());
  // A scaled rigid matrix (s = 2) is still the same rigid map.
  const rtf::Projective3<World, Body> scaled(Eigen::Matrix4d(2 * t.matrix()));
  CHECK(scaled.to_transform().is_approx(t, 1e-14));
  CHECK(scaled.to_affine().is_approx(rtf::Affine3<World, Body>(t), 1e-14));
  Eigen::Matrix4d perspective = t.matrix();
  perspective(3, 0) = 0.1;
  const rtf::Projective3<World, Body> with_perspective(perspective);
  CHECK_THROWS_WITH(with_perspective.to_affine(), ContainsSubstring("not affine"));
  CHECK_FALSE(rtf::Projective3<World, Body>(perspective).try_to_transform().has_value());
  CHECK_FALSE(rtf::Projective3<World, World>(rtf::Affine3<World, World>::scaling(2.0)).try_to_transform().has_value());
  CHECK(P3(rtf::Rotation<World, World>()).is_approx(P3(), 0.0));
}

TEST_CASE("projective: lines map by H^-T, so incidence is preserved") {
  Random random;
  for (int i = 0; i < 200; ++i) {
    const rtf::Projective2<Camera, World> h(
        Eigen::Matrix3d(Eigen::Matrix3d::Random() + 2 * Eigen::Matrix3d::Identity()));
    const rtf::Point2<World> p(random.uniform(-5, 5), random.uniform(-5, 5));
    const rtf::Point2<World> q(random.uniform(-5, 5), random.uniform(-5, 5));
    const rtf::Line2<World> l = rtf::join(p, q);
    const rtf::Line2<Camera> mapped = h * l;
    CHECK(mapped.contains(h * rtf::Homogeneous2<World>(p), 1e-12));
    CHECK(mapped.contains(h * rtf::Homogeneous2<World>(q), 1e-12));
    // Duality: the image of the line equals the line through the images of its points.
    CHECK(mapped.is_approx(rtf::join(h * rtf::Homogeneous2<World>(p), h * rtf::Homogeneous2<World>(q)), 1e-10));
  }
}
