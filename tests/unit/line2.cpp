// Tests for rtf/projective/line2.hpp: join, meet, incidence, parallel lines meeting at
// infinity, the line at infinity.
#include <rtf/projective/line2.hpp>

#include <cmath>
#include <limits>

#include "catch.hpp"
#include "rtf_test.hpp"

using namespace rtf_test;
using Catch::Matchers::ContainsSubstring;
using L = rtf::Line2<World>;
using P = rtf::Point2<World>;
using H = rtf::Homogeneous2<World>;

TEST_CASE("line2: join(p, q) = p x q passes through both points") {
  Random random;
  for (int i = 0; i < 200; ++i) {
    const P p(random.uniform(-5, 5), random.uniform(-5, 5)), q(random.uniform(-5, 5), random.uniform(-5, 5));
    const L l = rtf::join(p, q);
    // p x q: the normal exactly, the last coefficient from the difference (to rounding).
    const Eigen::Vector3d cross = H(p).eigen().cross(H(q).eigen());
    CHECK(l.eigen().head<2>() == cross.head<2>());
    CHECK(std::abs(l.eigen()(2) - cross(2)) <=
          8 * std::numeric_limits<double>::epsilon() * p.eigen().norm() * q.eigen().norm());
    CHECK(l.contains(p));
    CHECK(l.contains(q));
    CHECK(l.contains(p + 0.3 * (q - p), 1e-12));
    CHECK_FALSE(l.contains(p + (q - p).perpendicular(), 1e-6));
  }
}

TEST_CASE("line2: meet(l, m) = l x m lies on both lines") {
  const L l(1, -1, 0);  // y = x
  const L m(1, 1, -2);  // x + y = 2
  const H x = rtf::meet(l, m);
  CHECK(x.to_point().is_approx(P(1, 1), 1e-15));
  CHECK(l.contains(x));
  CHECK(m.contains(x));
}

TEST_CASE("line2: parallel lines meet at infinity, in their direction") {
  // The lecture: parallel lines cannot meet in Euclidean space but can in projective space.
  const L l = rtf::join(P(0, 0), P(2, 1));
  const L m = rtf::join(P(0, 3), P(2, 4));
  const H x = rtf::meet(l, m);
  CHECK(x.is_at_infinity());
  CHECK_FALSE(x.try_to_point().has_value());
  const rtf::Vector2<World> d = x.direction();
  CHECK(std::abs(d.cross(rtf::Vector2<World>(2, 1))) < 1e-12);  // along the lines
  CHECK(std::abs(std::abs(d.normalized().dot(l.direction())) - 1) < 1e-15);
  // Every point at infinity lies on the line at infinity.
  CHECK(L::at_infinity().contains(x));
  CHECK(L::at_infinity().is_at_infinity());
  CHECK(rtf::meet(l, L::at_infinity()).is_approx(x, 1e-15));
}

TEST_CASE("line2: normalization gives the signed distance") {
  const L l(3, 4, -10);  // 3x + 4y = 10
  const L n = l.normalized();
  CHECK(n.eigen().head<2>().norm() == Approx(1));
  CHECK(l.signed_distance(P(0, 0)) == Approx(-2));
  CHECK(l.signed_distance(P(2, 1)) == Approx(0));
  CHECK(l.normal().is_approx(rtf::Vector2<World>(0.6, 0.8), 1e-15));
  CHECK(l.is_approx(L(-6, -8, 20)));
  CHECK_THROWS_AS(L::at_infinity().normalized(), rtf::InvalidArgument);
}

TEST_CASE("line2: join of identical points, meet of identical lines, NaN are errors") {
  CHECK_THROWS_WITH(rtf::join(P(1, 2), P(1, 2)), ContainsSubstring("the two points are the same"));
  CHECK_THROWS_WITH(rtf::join(H(Eigen::Vector3d(1, 2, 1)), H(Eigen::Vector3d(2, 4, 2))),
                    ContainsSubstring("the two points are the same"));
  CHECK_THROWS_WITH(rtf::meet(L(1, 2, 3), L(-2, -4, -6)), ContainsSubstring("the two lines are the same"));
  CHECK_THROWS_AS(L(0, 0, 0), rtf::InvalidArgument);
  CHECK_THROWS_AS(L(std::numeric_limits<double>::quiet_NaN(), 0, 1), rtf::InvalidArgument);
}

TEST_CASE("line2: cast and equality, exact while is_approx is up to scale") {
  const L l(1, 2, 3);
  CHECK(l == L(1, 2, 3));
  CHECK(l != L(2, 4, 6));
  CHECK(l.is_approx(L(2, 4, 6)));
  CHECK(l.cast<float>().eigen() == Eigen::Vector3f(1, 2, 3));
  CHECK(l.cast<float>().cast<double>() == l);
}

TEST_CASE("line2: the line through two close points passes through both (a fuzzing finding)") {
  // 1.2e-7 apart at 1e3 from the origin: the cross product's last coefficient,
  // p_x q_y - p_y q_x, cancels to 3 digits and missed both points by 4e-4.
  const P p(-1000, -999.99999988347099), q(-1000, -1000);
  const L l = rtf::join(p, q).normalized();
  CHECK(std::abs(l.signed_distance(p)) < 1e-12);
  CHECK(std::abs(l.signed_distance(q)) < 1e-12);
  // Far from the origin and close together, in any direction.
  Random random(37);
  for (int i = 0; i < 1000; ++i) {
    const P a(random.uniform(-1e6, 1e6), random.uniform(-1e6, 1e6));
    const P b = a + rtf::Vector2<World>(random.uniform(-1e-4, 1e-4), random.uniform(-1e-4, 1e-4));
    const L through = rtf::join(a, b).normalized();
    CHECK(std::abs(through.signed_distance(a)) < 1e-9);
    CHECK(std::abs(through.signed_distance(b)) < 1e-9);
  }
}
