// Property tests for the plane and projective types on random inputs, each scalar:
// inverses, associativity, and incidence preserved by projective maps.
#include <rtf/rtf.hpp>

#include <type_traits>

#include "catch.hpp"
#include "rtf_test.hpp"

using namespace rtf_test;

namespace {
constexpr int samples = 1000;
template <class S>
S bound() {
  return std::is_same_v<S, float> ? S(2e-4) : S(1e-11);
}
template <class S, class To, class From>
rtf::Transform2<To, From, S> random_transform2(Random& random) {
  return rtf::Transform2<To, From, S>(rtf::Rotation2<To, From, S>::from_angle(S(random.angle())),
                                      rtf::Vector2<To, S>(S(random.uniform(-10, 10)), S(random.uniform(-10, 10))));
}
template <class S, int Dim>
Eigen::Matrix<S, Dim, Dim> well_conditioned(Random& random) {
  Eigen::Matrix<S, Dim, Dim> m;
  for (int r = 0; r < Dim; ++r)
    for (int c = 0; c < Dim; ++c) m(r, c) = S(random.uniform(-1, 1)) + (r == c ? S(3) : S(0));
  return m;
}
}  // namespace

TEMPLATE_TEST_CASE("property: SE(2) inverse and associativity", "", float, double) {
  using S = TestType;
  Random random;
  for (int i = 0; i < samples; ++i) {
    const auto a = random_transform2<S, World, Base>(random);
    const auto b = random_transform2<S, Base, Link>(random);
    const auto c = random_transform2<S, Link, Camera>(random);
    CHECK(((a * b) * c).is_approx(a * (b * c), bound<S>()));
    CHECK((a.inverse() * a).is_approx(rtf::Transform2<Base, Base, S>(), bound<S>()));
    CHECK((a * b).inverse().is_approx(b.inverse() * a.inverse(), bound<S>()));
    const rtf::Point2<Link, S> p(S(random.uniform(-5, 5)), S(random.uniform(-5, 5)));
    const rtf::Point2<Link, S> q(S(random.uniform(-5, 5)), S(random.uniform(-5, 5)));
    CHECK(std::abs(((a * b) * p - (a * b) * q).norm() - (p - q).norm()) <= bound<S>() * 10);
  }
}

TEMPLATE_TEST_CASE("property: affine inverse and associativity", "", float, double) {
  using S = TestType;
  Random random;
  for (int i = 0; i < samples; ++i) {
    const rtf::Affine<World, Base, S, 3> a(well_conditioned<S, 3>(random), Vec3<S>(random.vector<S>()));
    const rtf::Affine<Base, Camera, S, 3> b(well_conditioned<S, 3>(random), Vec3<S>(random.vector<S>()));
    const rtf::Affine<Camera, Link, S, 3> c(well_conditioned<S, 3>(random), Vec3<S>(random.vector<S>()));
    CHECK(((a * b) * c).is_approx(a * (b * c), bound<S>()));
    CHECK((a.inverse() * a).is_approx(rtf::Affine<Base, Base, S, 3>(), bound<S>()));
    CHECK((a * b).inverse().is_approx(b.inverse() * a.inverse(), bound<S>()));
  }
}

TEMPLATE_TEST_CASE("property: projective maps preserve incidence of points and lines", "", float, double) {
  using S = TestType;
  Random random;
  for (int i = 0; i < samples; ++i) {
    const rtf::Projective<Camera, World, S, 2> h(well_conditioned<S, 3>(random));
    const rtf::Point2<World, S> p(S(random.uniform(-5, 5)), S(random.uniform(-5, 5)));
    const rtf::Point2<World, S> q(S(random.uniform(-5, 5)), S(random.uniform(-5, 5)));
    if ((p - q).norm() < S(0.1)) continue;
    const auto line = rtf::join(p, q);
    const rtf::Point2<World, S> on_line = p + S(random.uniform(-2, 2)) * (q - p);
    const rtf::Line2<Camera, S> mapped = h * line;
    CHECK(mapped.contains(h * rtf::Homogeneous<World, S, 2>(on_line), bound<S>()));
    // Inverse and associativity, up to scale.
    CHECK((h.inverse() * h).is_approx(rtf::Projective<World, World, S, 2>(), bound<S>()));
    const rtf::Projective<World, Camera, S, 2> g(well_conditioned<S, 3>(random));
    const rtf::Homogeneous<World, S, 2> x(on_line);
    CHECK(((h * g) * (h * x)).is_approx(h * (g * (h * x)), bound<S>()));
  }
}
