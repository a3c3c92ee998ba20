// The generic group suite: one set of axioms and rules run on every group type of rtf (SO(3),
// SO(2), SE(3), SE(2), the affine and projective maps of the plane and space), each in float
// and double, on random samples: associativity, identity, inverse, action, exp/log round
// trips, interpolation end points, printing, cast, equality, x *= motion and composable_v.
// Every class template is explicitly instantiated, so that every member compiles, in
// instantiate_every_class_float.cpp and instantiate_every_class_double.cpp.
#include <rtf/camera/batched.hpp>
#include <rtf/rtf.hpp>

#include <cmath>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>

#include "catch.hpp"
#include "rtf_test.hpp"

using namespace rtf_test;

namespace {

constexpr int samples = 300;
template <class S>
constexpr bool is_float = std::is_same_v<S, float>;
template <class S>
using Other = std::conditional_t<is_float<S>, double, float>;

template <class To, class From, class S>
using Affine2 = rtf::Affine<To, From, S, 2>;
template <class To, class From, class S>
using Affine3 = rtf::Affine<To, From, S, 3>;
template <class To, class From, class S>
using Projective2 = rtf::Projective<To, From, S, 2>;
template <class To, class From, class S>
using Projective3 = rtf::Projective<To, From, S, 3>;

template <class S, int Dim>
Eigen::Matrix<S, Dim, 1> random_vector(Random& random) {
  Eigen::Matrix<S, Dim, 1> v;
  for (int i = 0; i < Dim; ++i) v(i) = S(random.uniform(-10, 10));
  return v;
}
/// A random matrix a few units from singular at worst (diagonal 3, entries in [-1, 1]).
template <class S, int Rows, int Cols>
Eigen::Matrix<S, Rows, Cols> well_conditioned(Random& random) {
  Eigen::Matrix<S, Rows, Cols> m;
  for (int r = 0; r < Rows; ++r)
    for (int c = 0; c < Cols; ++c) m(r, c) = S(random.uniform(-1, 1)) + (r == c ? S(3) : S(0));
  return m;
}

// One group per specialization: how to sample it, what it acts on, its exp/log if any.
// Tolerances are relative (is_approx scales by max(1, |entries|)): a few hundred ulps of
// the products of these samples.
template <template <class, class, class> class G, class S>
struct Group;

template <class S>
struct Group<rtf::Rotation, S> {
  template <class To, class From>
  using type = rtf::Rotation<To, From, S>;
  template <class F>
  using element = rtf::Point<F, S>;
  static constexpr const char* name = "Rotation";
  static S tolerance() { return is_float<S> ? S(2e-5) : S(1e-13); }
  template <class To, class From>
  static type<To, From> sample(Random& random) {
    return type<To, From>::nearest(random.rotation<S>());
  }
  template <class F>
  static element<F> sample_element(Random& random) {
    return element<F>(random_vector<S, 3>(random));
  }
  static constexpr bool has_exp = true;
  static Eigen::Matrix<S, 3, 1> sample_tangent(Random& random) { return random.vector<S>(1.0); }
  static type<World, World> exp(const Eigen::Matrix<S, 3, 1>& v) { return rtf::exp(rtf::RotationVector<World, S>(v)); }
  static Eigen::Matrix<S, 3, 1> log(const type<World, World>& r) { return rtf::log(r).eigen(); }
  static constexpr bool has_interpolation = true;
  template <class To, class From>
  static type<To, From> interpolate(const type<To, From>& a, const type<To, From>& b, S t) {
    return rtf::slerp(a, b, t);
  }
};

template <class S>
struct Group<rtf::Rotation2, S> {
  template <class To, class From>
  using type = rtf::Rotation2<To, From, S>;
  template <class F>
  using element = rtf::Point2<F, S>;
  static constexpr const char* name = "Rotation2";
  static S tolerance() { return is_float<S> ? S(2e-5) : S(1e-13); }
  template <class To, class From>
  static type<To, From> sample(Random& random) {
    return type<To, From>::from_angle(S(random.angle()));
  }
  template <class F>
  static element<F> sample_element(Random& random) {
    return element<F>(random_vector<S, 2>(random));
  }
  static constexpr bool has_exp = true;
  static S sample_tangent(Random& random) { return S(random.uniform(-3, 3)); }
  static type<World, World> exp(S angle) { return type<World, World>::exp(angle); }
  static S log(const type<World, World>& r) { return r.angle(); }
  static constexpr bool has_interpolation = true;
  template <class To, class From>
  static type<To, From> interpolate(const type<To, From>& a, const type<To, From>& b, S t) {
    return rtf::slerp(a, b, t);
  }
};

template <class S>
struct Group<rtf::Transform, S> {
  template <class To, class From>
  using type = rtf::Transform<To, From, S>;
  template <class F>
  using element = rtf::Point<F, S>;
  static constexpr const char* name = "Transform";
  static S tolerance() { return is_float<S> ? S(5e-5) : S(1e-12); }
  template <class To, class From>
  static type<To, From> sample(Random& random) {
    return type<To, From>(Group<rtf::Rotation, S>::template sample<To, From>(random),
                          rtf::Vector<To, S>(random_vector<S, 3>(random)));
  }
  template <class F>
  static element<F> sample_element(Random& random) {
    return element<F>(random_vector<S, 3>(random));
  }
  static constexpr bool has_exp = true;
  static Eigen::Matrix<S, 6, 1> sample_tangent(Random& random) {
    Eigen::Matrix<S, 6, 1> xi;
    xi << random.vector<S>(5.0), random.vector<S>(1.0);
    return xi;
  }
  static type<World, World> exp(const Eigen::Matrix<S, 6, 1>& xi) { return rtf::exp(rtf::Twist<World, S>(xi)); }
  static Eigen::Matrix<S, 6, 1> log(const type<World, World>& t) { return rtf::log(t).eigen(); }
  static constexpr bool has_interpolation = true;
  template <class To, class From>
  static type<To, From> interpolate(const type<To, From>& a, const type<To, From>& b, S t) {
    return rtf::interpolate(a, b, t);
  }
};

template <class S>
struct Group<rtf::Transform2, S> {
  template <class To, class From>
  using type = rtf::Transform2<To, From, S>;
  template <class F>
  using element = rtf::Point2<F, S>;
  static constexpr const char* name = "Transform2";
  static S tolerance() { return is_float<S> ? S(5e-5) : S(1e-12); }
  template <class To, class From>
  static type<To, From> sample(Random& random) {
    return type<To, From>(Group<rtf::Rotation2, S>::template sample<To, From>(random),
                          rtf::Vector2<To, S>(random_vector<S, 2>(random)));
  }
  template <class F>
  static element<F> sample_element(Random& random) {
    return element<F>(random_vector<S, 2>(random));
  }
  static constexpr bool has_exp = false;
  static constexpr bool has_interpolation = false;
};

template <class S, int Dim>
struct AffineGroup {
  template <class To, class From>
  using type = rtf::Affine<To, From, S, Dim>;
  template <class F>
  using element = rtf::point_t<F, S, Dim>;
  static constexpr const char* name = "Affine";
  static S tolerance() { return is_float<S> ? S(2e-4) : S(1e-11); }
  template <class To, class From>
  static type<To, From> sample(Random& random) {
    return type<To, From>(well_conditioned<S, Dim, Dim + 1>(random));
  }
  template <class F>
  static element<F> sample_element(Random& random) {
    return element<F>(random_vector<S, Dim>(random));
  }
  static constexpr bool has_exp = false;
  static constexpr bool has_interpolation = false;
};
template <class S>
struct Group<Affine2, S> : AffineGroup<S, 2> {};
template <class S>
struct Group<Affine3, S> : AffineGroup<S, 3> {};

template <class S, int Dim>
struct ProjectiveGroup {
  template <class To, class From>
  using type = rtf::Projective<To, From, S, Dim>;
  template <class F>
  using element = rtf::Homogeneous<F, S, Dim>;
  static constexpr const char* name = "Projective";
  static S tolerance() { return is_float<S> ? S(2e-4) : S(1e-11); }
  template <class To, class From>
  static type<To, From> sample(Random& random) {
    return type<To, From>(well_conditioned<S, Dim + 1, Dim + 1>(random));
  }
  template <class F>
  static element<F> sample_element(Random& random) {
    Eigen::Matrix<S, Dim + 1, 1> h;
    h << random_vector<S, Dim>(random), S(random.uniform(0.5, 2));
    return element<F>(h);
  }
  static constexpr bool has_exp = false;
  static constexpr bool has_interpolation = false;
};
template <class S>
struct Group<Projective2, S> : ProjectiveGroup<S, 2> {};
template <class S>
struct Group<Projective3, S> : ProjectiveGroup<S, 3> {};

/// Approximate equality of the group's elements and of what it acts on.
template <class X>
bool close(const X& a, const X& b, typename X::scalar_type tolerance) {
  return a.is_approx(b, tolerance);
}

}  // namespace

#define RTF_GROUPS                                                                                              \
  (Group<rtf::Rotation, float>), (Group<rtf::Rotation, double>), (Group<rtf::Rotation2, float>),                \
      (Group<rtf::Rotation2, double>), (Group<rtf::Transform, float>), (Group<rtf::Transform, double>),         \
      (Group<rtf::Transform2, float>), (Group<rtf::Transform2, double>), (Group<Affine2, float>),               \
      (Group<Affine2, double>), (Group<Affine3, float>), (Group<Affine3, double>), (Group<Projective2, float>), \
      (Group<Projective2, double>), (Group<Projective3, float>), (Group<Projective3, double>)

TEMPLATE_TEST_CASE("group axioms: composition is associative, the identity is neutral, the inverse inverts", "",
                   RTF_GROUPS) {
  using G = TestType;
  Random random;
  const auto tol = G::tolerance();
  for (int i = 0; i < samples; ++i) {
    const auto a = G::template sample<World, Base>(random);
    const auto b = G::template sample<Base, Body>(random);
    const auto c = G::template sample<Body, Camera>(random);
    CHECK(close((a * b) * c, a * (b * c), tol));
    using Identity = typename G::template type<World, World>;
    CHECK(close(Identity::identity() * a, a, tol));
    CHECK(close(a * G::template type<Base, Base>::identity(), a, tol));
    CHECK(close(a * a.inverse(), Identity::identity(), tol));
    CHECK(close(a.inverse() * a, G::template type<Base, Base>::identity(), tol));
    CHECK(close(a.inverse().inverse(), a, tol));
    CHECK(close((a * b).inverse(), b.inverse() * a.inverse(), tol));
  }
}

TEMPLATE_TEST_CASE("group action: (a b) x = a (b x) and a^-1 (a x) = x", "", RTF_GROUPS) {
  using G = TestType;
  Random random;
  const auto tol = G::tolerance();
  for (int i = 0; i < samples; ++i) {
    const auto a = G::template sample<World, Base>(random);
    const auto b = G::template sample<Base, Body>(random);
    const auto x = G::template sample_element<Body>(random);
    CHECK(close((a * b) * x, a * (b * x), tol));
    CHECK(close(b.inverse() * (b * x), x, tol));
  }
}

TEMPLATE_TEST_CASE("group exp and log: exp(log(g)) = g and log(exp(v)) = v where the group has them", "", RTF_GROUPS) {
  using G = TestType;
  if constexpr (G::has_exp) {
    Random random;
    const auto tol = G::tolerance();
    for (int i = 0; i < samples; ++i) {
      const auto g = G::template sample<World, World>(random);
      CHECK(close(G::exp(G::log(g)), g, tol));
      const auto v = G::sample_tangent(random);
      const auto back = G::log(G::exp(v));
      if constexpr (std::is_arithmetic_v<std::decay_t<decltype(v)>>) {
        CHECK(std::abs(back - v) <= tol * 10);
      } else {
        CHECK(max_abs_diff(back, v) <= tol * 10);
      }
    }
  }
}

TEMPLATE_TEST_CASE("group interpolation: t = 0 and t = 1 give the end points", "", RTF_GROUPS) {
  using G = TestType;
  if constexpr (G::has_interpolation) {
    using S = typename G::template type<World, Body>::scalar_type;
    Random random;
    const auto tol = G::tolerance();
    for (int i = 0; i < samples; ++i) {
      const auto a = G::template sample<World, Body>(random);
      const auto b = G::template sample<World, Body>(random);
      CHECK(close(G::interpolate(a, b, S(0)), a, tol));
      CHECK(close(G::interpolate(a, b, S(1)), b, tol * 10));
    }
  }
}

TEMPLATE_TEST_CASE("group printing names the type and both frames", "", RTF_GROUPS) {
  using G = TestType;
  Random random;
  std::ostringstream os;
  os << G::template sample<World, Body>(random);
  CHECK(os.str().rfind(std::string(G::name) + "<World, Body>", 0) == 0);
}

TEMPLATE_TEST_CASE("group cast: to the other scalar and back is close, to the same scalar is exact", "", RTF_GROUPS) {
  using G = TestType;
  using X = typename G::template type<World, Body>;
  using S = typename X::scalar_type;
  Random random;
  for (int i = 0; i < samples; ++i) {
    const X a = G::template sample<World, Body>(random);
    CHECK(a.template cast<S>() == a);
    STATIC_REQUIRE(std::is_same_v<typename decltype(a.template cast<Other<S>>())::scalar_type, Other<S>>);
    CHECK(close(a.template cast<Other<S>>().template cast<S>(), a, S(1e-6)));
  }
}

TEMPLATE_TEST_CASE("group equality: == holds for a copy and not after a non-trivial motion", "", RTF_GROUPS) {
  using G = TestType;
  Random random;
  for (int i = 0; i < samples; ++i) {
    const auto a = G::template sample<World, Body>(random);
    const auto copy = a;
    CHECK(copy == a);
    CHECK_FALSE(copy != a);
    const auto moved = a * G::template sample<Body, Body>(random);
    CHECK(moved != a);
  }
}

TEMPLATE_TEST_CASE("group compound assignment: x *= m is x = x * m for a motion m of x's From frame", "", RTF_GROUPS) {
  using G = TestType;
  Random random;
  for (int i = 0; i < samples; ++i) {
    auto x = G::template sample<World, Body>(random);
    const auto m = G::template sample<Body, Body>(random);
    const auto expected = x * m;
    x *= m;
    CHECK(x == expected);
  }
}

TEMPLATE_TEST_CASE("group composable_v: true exactly for the pairs whose frames chain", "", RTF_GROUPS) {
  using G = TestType;
  using A = typename G::template type<World, Base>;
  using B = typename G::template type<Base, Body>;
  using S = typename A::scalar_type;
  STATIC_REQUIRE(rtf::composable_v<A, B>);
  STATIC_REQUIRE_FALSE(rtf::composable_v<B, A>);
  STATIC_REQUIRE_FALSE(rtf::composable_v<A, A>);
  STATIC_REQUIRE(rtf::composable_v<B, typename G::template element<Body>>);
  STATIC_REQUIRE_FALSE(rtf::composable_v<B, typename G::template element<World>>);
  using BOther = decltype(std::declval<const B&>().template cast<Other<S>>());
  STATIC_REQUIRE_FALSE(rtf::composable_v<A, BOther>);
}
