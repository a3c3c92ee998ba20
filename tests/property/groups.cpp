// Property tests: the SO(3) invariant and the point/vector rules, on 1000 random samples for
// each scalar type (the group axioms of every group type are in group_axioms.cpp).
#include <rtf/rtf.hpp>

#include <cmath>
#include <type_traits>

#include "catch.hpp"
#include "rtf_test.hpp"

using namespace rtf_test;

namespace {
constexpr int samples_per_type = 1000;

// Bounds per scalar: a few hundred ulps of the entries involved (|entries| <= 1 for
// rotations, <= ~100 for the translations of these samples).
template <class S>
S rotation_bound() {
  return std::is_same_v<S, float> ? S(2e-6) : S(1e-14);
}
template <class S>
S translation_bound() {
  return std::is_same_v<S, float> ? S(1e-4) : S(1e-12);
}

template <class S, class To, class From>
rtf::Rotation<To, From, S> random_rotation(Random& random) {
  return rtf::Rotation<To, From, S>::nearest(random.rotation<S>());
}
template <class S, class To, class From>
rtf::Transform<To, From, S> random_transform(Random& random) {
  return rtf::Transform<To, From, S>(random_rotation<S, To, From>(random), rtf::Vector<To, S>(random.vector<S>()));
}
}  // namespace

TEMPLATE_TEST_CASE("property: rotations are orthonormal with det +1", "", float, double) {
  using S = TestType;
  Random random;
  for (int i = 0; i < samples_per_type; ++i) {
    const auto r = random_rotation<S, World, Body>(random);
    CHECK(max_abs_diff(r.matrix() * r.matrix().transpose(), Mat3<S>::Identity()) <= rotation_bound<S>());
    CHECK(std::abs(r.matrix().determinant() - S(1)) <= rotation_bound<S>());
    // Products of rotations stay rotations.
    const auto r2 = r * random_rotation<S, Body, Camera>(random);
    CHECK(max_abs_diff(r2.matrix() * r2.matrix().transpose(), Mat3<S>::Identity()) <= 2 * rotation_bound<S>());
    CHECK(std::abs(r2.matrix().determinant() - S(1)) <= 2 * rotation_bound<S>());
  }
}

TEMPLATE_TEST_CASE("property: points move under translation and vectors do not", "", float, double) {
  using S = TestType;
  Random random;
  for (int i = 0; i < samples_per_type; ++i) {
    const rtf::Vector<World, S> d(random.vector<S>());
    const rtf::Point<World, S> p(random.vector<S>());
    const rtf::Vector<World, S> v(random.vector<S>());
    const auto shift = rtf::trans(d);
    CHECK((shift * p).is_approx(p + d, S(0)));
    CHECK(shift * v == v);
    // A rigid motion rotates vectors only: (t * v) = R v, whatever the translation.
    const auto t = random_transform<S, Camera, World>(random);
    CHECK((t * v).is_approx(t.rotation() * v, S(0)));
  }
}

TEMPLATE_TEST_CASE("property: point minus point is a vector, mapped by the rotation alone", "", float, double) {
  using S = TestType;
  Random random;
  for (int i = 0; i < samples_per_type; ++i) {
    const rtf::Point<World, S> p(random.vector<S>()), q(random.vector<S>());
    const rtf::Vector<World, S> d = p - q;
    STATIC_REQUIRE(std::is_same_v<decltype(p - q), rtf::Vector<World, S>>);
    CHECK((q + d).is_approx(p, translation_bound<S>()));
    const auto t = random_transform<S, Camera, World>(random);
    CHECK(((t * p) - (t * q)).is_approx(t * d, translation_bound<S>()));
    // Rigid motions preserve distances.
    CHECK(std::abs(((t * p) - (t * q)).norm() - d.norm()) <= translation_bound<S>() * 10);
  }
}

TEMPLATE_TEST_CASE("property: the similarity of a motion is the same motion seen elsewhere", "", float, double) {
  using S = TestType;
  Random random;
  for (int i = 0; i < samples_per_type; ++i) {
    const auto h01 = random_transform<S, World, Body>(random);
    const auto a = random_transform<S, World, World>(random);
    const rtf::Point<Body, S> p(random.vector<S>());
    CHECK((h01 * (a.expressed_in(h01) * p)).is_approx(a * (h01 * p), translation_bound<S>() * 100));
  }
}
