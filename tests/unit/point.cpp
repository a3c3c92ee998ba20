// Tests for rtf/point.hpp: Vector, Point, Points and their affine arithmetic.
#include <rtf/point.hpp>

#include <cmath>
#include <sstream>
#include <type_traits>
#include <vector>

#include "catch.hpp"
#include "rtf_test.hpp"

using namespace rtf_test;

TEST_CASE("point: point minus point is a vector") {
  const rtf::Point<World> p(1, 2, 3), q(0.5, -1, 4);
  const auto d = p - q;
  STATIC_REQUIRE(std::is_same_v<decltype(d), const rtf::Vector<World>>);
  CHECK(d == rtf::Vector<World>(0.5, 3, -1));
}

TEST_CASE("point: point plus or minus a vector is a point, on either side") {
  const rtf::Point<World> p(1, 2, 3);
  const rtf::Vector<World> v(0.25, 0.5, -1);
  STATIC_REQUIRE(std::is_same_v<decltype(p + v), rtf::Point<World>>);
  STATIC_REQUIRE(std::is_same_v<decltype(v + p), rtf::Point<World>>);
  CHECK(p + v == rtf::Point<World>(1.25, 2.5, 2));
  CHECK(v + p == rtf::Point<World>(1.25, 2.5, 2));
  CHECK(p - v == rtf::Point<World>(0.75, 1.5, 4));
  CHECK((p + v) - p == v);
}

TEST_CASE("point: vectors form a vector space") {
  const rtf::Vector<Body> a(1, 2, 3), b(-2, 0.5, 4);
  CHECK(a + b == rtf::Vector<Body>(-1, 2.5, 7));
  CHECK(a - b == rtf::Vector<Body>(3, 1.5, -1));
  CHECK(-a == rtf::Vector<Body>(-1, -2, -3));
  CHECK(2 * a == rtf::Vector<Body>(2, 4, 6));
  CHECK(a * 0.5 == rtf::Vector<Body>(0.5, 1, 1.5));
  CHECK(a / 2 == rtf::Vector<Body>(0.5, 1, 1.5));
  CHECK(a.dot(b) == Approx(-2 + 1 + 12));
  // (1,2,3) x (-2,0.5,4) = (2*4 - 3*0.5, 3*(-2) - 1*4, 1*0.5 - 2*(-2))
  CHECK(a.cross(b) == rtf::Vector<Body>(6.5, -10, 4.5));
  CHECK(a.norm() == Approx(std::sqrt(14.0)));
  CHECK(a.squared_norm() == Approx(14.0));
  CHECK(a.normalized().norm() == Approx(1.0));
  rtf::Vector<Body> c = a;
  c += b;
  c -= a;
  c *= 2;
  c /= 4;
  CHECK(c.is_approx(b * 0.5, 1e-15));
}

TEST_CASE("point: normalizing the zero vector gives NaN, not a silent zero direction") {
  const auto n = rtf::Vector<World>::zero().normalized();
  CHECK(std::isnan(n.x()));
  CHECK(std::isnan(n.y()));
  CHECK(std::isnan(n.z()));
}

TEST_CASE("point: accessors and named constructors") {
  const rtf::Point<World> p(Eigen::Vector3d(4, 5, 6));
  CHECK(p.x() == 4);
  CHECK(p.y() == 5);
  CHECK(p.z() == 6);
  CHECK(p[2] == 6);
  CHECK(p.eigen() == Eigen::Vector3d(4, 5, 6));
  CHECK(p.vector() == rtf::Vector<World>(4, 5, 6));
  CHECK(rtf::Point<World>::origin() == rtf::Point<World>(0, 0, 0));
  CHECK(rtf::Point<World>() == rtf::Point<World>::origin());
  CHECK(rtf::Vector<World>() == rtf::Vector<World>::zero());
  CHECK(rtf::Vector<World>::unit_x().eigen() == Eigen::Vector3d::UnitX());
  CHECK(rtf::Vector<World>::unit_y().eigen() == Eigen::Vector3d::UnitY());
  CHECK(rtf::Vector<World>::unit_z().eigen() == Eigen::Vector3d::UnitZ());
}

TEST_CASE("point: relabel and cast are explicit and keep the coordinates") {
  const rtf::Point<World> p(1.5, -2.25, 3);
  const rtf::Point<Body> q = p.relabel<Body>();
  CHECK(q.eigen() == p.eigen());
  const rtf::Point<World, float> f = p.cast<float>();
  CHECK(f.x() == 1.5f);
  const rtf::Vector<Camera, float> v = rtf::Vector<World>(1, 2, 3).cast<float>().relabel<Camera>();
  CHECK(v.z() == 3.0f);
}

TEST_CASE("point: a batch holds its points as the columns of a 3xN matrix") {
  Eigen::Matrix3Xd m(3, 3);
  m << 1, 2, 3, 4, 5, 6, 7, 8, 9;
  rtf::Points<Camera> batch(m);
  CHECK(batch.size() == 3);
  CHECK_FALSE(batch.empty());
  CHECK(batch[1] == rtf::Point<Camera>(2, 5, 8));
  batch.set(1, rtf::Point<Camera>(-1, -2, -3));
  CHECK(batch.eigen().col(1) == Eigen::Vector3d(-1, -2, -3));
  CHECK(rtf::Points<Camera>(4).size() == 4);
  CHECK(rtf::Points<Camera>().empty());
  CHECK(batch.relabel<World>().eigen() == batch.eigen());
}

TEST_CASE("point: printing names the frame") {
  std::ostringstream os;
  os << rtf::Point<Camera>(1, 2, 3) << " " << rtf::Vector<World>(0, 0, 1) << " " << rtf::Points<Body>(2) << " "
     << rtf::Points<Body>();
  CHECK(os.str() ==
        "Point<Camera>(1, 2, 3) Vector<World>(0, 0, 1) Points<Body>[2]((0, 0, 0), (0, 0, 0)) Points<Body>[0]()");
}

TEST_CASE("point: a batch from a vector of points keeps their order, and prints them") {
  const std::vector<rtf::Point<Camera>> points = {rtf::Point<Camera>(1, 2, 3), rtf::Point<Camera>(4, 5, 6.5)};
  const rtf::Points<Camera> batch(points);
  REQUIRE(batch.size() == 2);
  CHECK(batch[0] == points[0]);
  CHECK(batch[1] == points[1]);
  std::ostringstream os;
  os << batch;
  CHECK(os.str() == "Points<Camera>[2]((1, 2, 3), (4, 5, 6.5))");
  CHECK(rtf::Points<Camera>(std::vector<rtf::Point<Camera>>()).empty());
}

TEST_CASE("point: frame tags cost no storage") {
  STATIC_REQUIRE(sizeof(rtf::Point<World>) == sizeof(Eigen::Vector3d));
  STATIC_REQUIRE(sizeof(rtf::Vector<World, float>) == sizeof(Eigen::Vector3f));
  STATIC_REQUIRE(!std::is_convertible_v<Eigen::Vector3d, rtf::Point<World>>);
}

TEST_CASE("point: is_approx defaults to rtf's tolerance, relative to the coordinates beyond 1") {
  const rtf::Point<World> p(1, 2, 3);
  CHECK(p.is_approx(rtf::Point<World>(1, 2, 3 + 1e-14)));
  CHECK_FALSE(p.is_approx(rtf::Point<World>(1, 2, 3 + 1e-9)));
  // At a kilometre the same relative error passes; an absolute tolerance of 2e-13 would not.
  const rtf::Point<World> far(1e3, 0, 0);
  CHECK(far.is_approx(rtf::Point<World>(1e3 + 1e-11, 0, 0)));
  CHECK_FALSE(far.is_approx(rtf::Point<World>(1e3 + 1e-8, 0, 0)));
  CHECK(rtf::Vector2<World>(0.5, 0.25).is_approx(rtf::Vector2<World>(0.5, 0.25 + 1e-14)));
}

TEST_CASE("points: cast, equality and is_approx of a batch") {
  Eigen::Matrix<double, 3, Eigen::Dynamic> m(3, 2);
  m << 1, 4, 2, 5, 3, 6;
  const rtf::Points<World> a(m);
  const rtf::Points<World, float> f = a.cast<float>();
  CHECK(f[1].eigen() == Eigen::Vector3f(4, 5, 6));
  CHECK(f.cast<double>() == a);
  CHECK_FALSE(a != a);
  rtf::Points<World> b = a;
  b.set(0, rtf::Point<World>(1, 2, 3 + 1e-14));
  CHECK(b != a);
  CHECK(b.is_approx(a));
  CHECK_FALSE(rtf::Points<World>(1).is_approx(a));
  CHECK(rtf::Points<World>().is_approx(rtf::Points<World>()));
}
