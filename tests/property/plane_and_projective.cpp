// Property tests for the projective plane on random inputs, each scalar: incidence of points
// and lines preserved by projective maps (the group axioms are in group_axioms.cpp).
#include <rtf/rtf.hpp>

#include <type_traits>

#include "catch.hpp"
#include "rtf_test.hpp"

using namespace rtf_test;

namespace {
constexpr int random_samples = 1000;
template <class S>
S bound() {
  return std::is_same_v<S, float> ? S(2e-4) : S(1e-11);
}
template <class S, int Dim>
Eigen::Matrix<S, Dim, Dim> well_conditioned(Random& random) {
  Eigen::Matrix<S, Dim, Dim> m;
  for (int r = 0; r < Dim; ++r)
    for (int c = 0; c < Dim; ++c) m(r, c) = S(random.uniform(-1, 1)) + (r == c ? S(3) : S(0));
  return m;
}
}  // namespace

TEMPLATE_TEST_CASE("property: projective maps preserve incidence of points and lines", "", float, double) {
  using S = TestType;
  Random random;
  for (int i = 0; i < random_samples; ++i) {
    const rtf::Projective<Camera, World, S, 2> h(well_conditioned<S, 3>(random));
    const rtf::Point2<World, S> p(S(random.uniform(-5, 5)), S(random.uniform(-5, 5)));
    const rtf::Point2<World, S> q(S(random.uniform(-5, 5)), S(random.uniform(-5, 5)));
    if ((p - q).norm() < S(0.1)) continue;
    const auto line = rtf::join(p, q);
    const rtf::Point2<World, S> on_line = p + S(random.uniform(-2, 2)) * (q - p);
    const rtf::Line2<Camera, S> mapped = h * line;
    CHECK(mapped.contains(h * rtf::Homogeneous<World, S, 2>(on_line), bound<S>()));
  }
}
