// Property tests of the typed Jacobians (rtf/lie/): every Jacobian of SO(2), SE(2), SO(3) and SE(3)
// against central differences of the function it differentiates, on random values and
// within 1e-6 of 0 and of pi; the identities between them; autodiff (a dual number, and
// ceres::Jet when Ceres is installed) of the same functions; float against double.
#include <rtf/lie/jacobians.hpp>
#include <rtf/lie/se2.hpp>
#include <rtf/lie/se3.hpp>
#include <rtf/lie/so2.hpp>
#include <rtf/lie/so3.hpp>

#include <Eigen/Core>

#include <type_traits>
#include <vector>

#include "catch.hpp"
#include "dual.hpp"
#include "rtf_test.hpp"

#if defined(RTF_HAVE_CERES_JET)
#include <ceres/jet.h>
#endif

using namespace rtf_test;

namespace {

// The four groups, each with its samplers and `with_scalar` for its autodiff and float
// variants; the two of space share the points and vectors they act on, as do the two of the
// plane.
template <class S>
struct Space {
  template <class F>
  using P = rtf::Point<F, S>;
  template <class F>
  using V = rtf::Vector<F, S>;
  template <class F>
  static P<F> point(Random& random) {
    return P<F>(random.vector<S>(3.0));
  }
  template <class F>
  static V<F> vector(Random& random) {
    return V<F>(random.vector<S>(3.0));
  }
};

template <class S>
struct SO3 : Space<S> {
  template <class S2>
  using with_scalar = SO3<S2>;
  template <class A, class B>
  using X = rtf::Rotation<A, B, S>;
  template <class F>
  using T = rtf::RotationVector<F, S>;
  static constexpr int n = 3;
  template <class A, class B>
  static X<A, B> sample(Random& random) {
    return X<A, B>::from_matrix_unchecked(random.rotation<S>());
  }
  template <class F>
  static T<F> tangent(Random& random, double angle) {
    return T<F>(Eigen::Matrix<S, 3, 1>((random.vector().normalized() * angle).template cast<S>()));
  }
};

template <class S>
struct SE3 : Space<S> {
  template <class S2>
  using with_scalar = SE3<S2>;
  template <class A, class B>
  using X = rtf::Transform<A, B, S>;
  template <class F>
  using T = rtf::Twist<F, S>;
  static constexpr int n = 6;
  template <class A, class B>
  static X<A, B> sample(Random& random) {
    return X<A, B>(rtf::Rotation<A, B, S>::from_matrix_unchecked(random.rotation<S>()),
                   rtf::Vector<A, S>(random.vector<S>(3.0)));
  }
  template <class F>
  static T<F> tangent(Random& random, double angle) {
    Eigen::Matrix<double, 6, 1> xi;
    xi << random.vector(2.0), random.vector().normalized() * angle;
    return T<F>(Eigen::Matrix<S, 6, 1>(xi.cast<S>()));
  }
};

template <class S>
struct Plane {
  template <class F>
  using P = rtf::Point2<F, S>;
  template <class F>
  using V = rtf::Vector2<F, S>;
  template <class F>
  static P<F> point(Random& random) {
    return P<F>(S(random.uniform(-3, 3)), S(random.uniform(-3, 3)));
  }
  template <class F>
  static V<F> vector(Random& random) {
    return V<F>(S(random.uniform(-3, 3)), S(random.uniform(-3, 3)));
  }
};

template <class S>
struct SO2 : Plane<S> {
  template <class S2>
  using with_scalar = SO2<S2>;
  template <class A, class B>
  using X = rtf::Rotation2<A, B, S>;
  template <class F>
  using T = rtf::RotationAngle<F, S>;
  static constexpr int n = 1;
  template <class A, class B>
  static X<A, B> sample(Random& random) {
    return X<A, B>::from_angle(S(random.angle()));
  }
  template <class F>
  static T<F> tangent(Random& random, double angle) {
    return T<F>(S(random.uniform(0, 1) < 0.5 ? -angle : angle));
  }
};

template <class S>
struct SE2 : Plane<S> {
  template <class S2>
  using with_scalar = SE2<S2>;
  template <class A, class B>
  using X = rtf::Transform2<A, B, S>;
  template <class F>
  using T = rtf::Twist2<F, S>;
  static constexpr int n = 3;
  template <class A, class B>
  static X<A, B> sample(Random& random) {
    return X<A, B>(rtf::Rotation2<A, B, S>::from_angle(S(random.angle())),
                   rtf::Vector2<A, S>(S(random.uniform(-3, 3)), S(random.uniform(-3, 3))));
  }
  template <class F>
  static T<F> tangent(Random& random, double angle) {
    return T<F>(Eigen::Matrix<S, 3, 1>(S(random.uniform(-2, 2)), S(random.uniform(-2, 2)),
                                       S(random.uniform(0, 1) < 0.5 ? -angle : angle)));
  }
};

template <class Y, class = void>
struct is_group_value : std::false_type {};
template <class Y>
struct is_group_value<Y, std::void_t<typename Y::template tangent_type<void>>> : std::true_type {};

/// y1 - y0 in the coordinates a Jacobian's rows use: a right or left difference of group
/// values, the plain difference of points, vectors and tangents.
template <class Side, class Y>
Eigen::VectorXd difference(const Y& y1, const Y& y0) {
  if constexpr (is_group_value<Y>::value) {
    if constexpr (std::is_same_v<Side, rtf::Right>) {
      return rtf::rminus(y1, y0).eigen().template cast<double>();
    } else {
      return rtf::lminus(y1, y0).eigen().template cast<double>();
    }
  } else {
    return (y1.eigen() - y0.eigen()).template cast<double>();
  }
}

/// Central differences of f at the group value x, perturbed on `Side` (x exp(d) or exp(d) x).
template <class Side, class OutSide = Side, class X, class Fn>
Eigen::MatrixXd numeric_jacobian(const X& x, Fn f, double h = 1e-6) {
  using F = std::conditional_t<std::is_same_v<Side, rtf::Right>, typename X::from_frame, typename X::to_frame>;
  using Tangent = typename X::template tangent_type<F>;
  const auto y0 = f(x);
  Eigen::MatrixXd m;
  for (int i = 0; i < Tangent::dimension; ++i) {
    typename Tangent::eigen_type e = Tangent::eigen_type::Zero();
    e(i) = typename Tangent::scalar_type(h);
    const Tangent d(e);
    const auto perturb = [&](const Tangent& t) {
      if constexpr (std::is_same_v<Side, rtf::Right>) {
        return rtf::rplus(x, t);
      } else {
        return rtf::lplus(t, x);
      }
    };
    const X plus = perturb(d), minus = perturb(-d);
    const Eigen::VectorXd column = (difference<OutSide>(f(plus), y0) - difference<OutSide>(f(minus), y0)) / (2 * h);
    if (i == 0) m.resize(column.size(), Tangent::dimension);
    m.col(i) = column;
  }
  return m;
}

/// Central differences of f at the tangent tau (perturbed additively).
template <class OutSide, class Tangent, class Fn>
Eigen::MatrixXd numeric_jacobian_of_tangent(const Tangent& tau, Fn f, double h = 1e-6) {
  const auto y0 = f(tau);
  Eigen::MatrixXd m;
  for (int i = 0; i < Tangent::dimension; ++i) {
    typename Tangent::eigen_type e = Tangent::eigen_type::Zero();
    e(i) = h;
    const Eigen::VectorXd column =
        (difference<OutSide>(f(Tangent(tau.eigen() + e)), y0) - difference<OutSide>(f(Tangent(tau.eigen() - e)), y0)) /
        (2 * h);
    if (i == 0) m.resize(column.size(), Tangent::dimension);
    m.col(i) = column;
  }
  return m;
}

template <class J>
double error(const J& analytic, const Eigen::MatrixXd& numeric) {
  const Eigen::MatrixXd a = analytic.matrix().template cast<double>();
  REQUIRE(a.rows() == numeric.rows());
  REQUIRE(a.cols() == numeric.cols());
  return (a - numeric).cwiseAbs().maxCoeff() / std::max(1.0, a.cwiseAbs().maxCoeff());
}

// The angles every Jacobian is checked at: random ones, and within 1e-6 of 0 and of pi.
const std::vector<double> angles = {0.0, 1e-7, 1e-3, 0.3, 0.9, 1.7, 2.5, pi - 1e-3, pi - 1e-6};
constexpr double fd_tolerance = 2e-7;

}  // namespace

TEMPLATE_TEST_CASE("lie jacobians: exp's right and left Jacobians are its derivatives", "", SO2<double>, SO3<double>,
                   SE3<double>, SE2<double>) {
  using G = TestType;
  Random random;
  for (double angle : angles) {
    for (int i = 0; i < 4; ++i) {
      const auto tau = G::template tangent<Body>(random, angle);
      const auto f = [](const auto& t) { return rtf::exp(t); };
      CHECK(error(rtf::J_exp_tau(tau), numeric_jacobian_of_tangent<rtf::Right>(tau, f)) < fd_tolerance);
      CHECK(error(rtf::J_exp_tau<rtf::Left>(tau), numeric_jacobian_of_tangent<rtf::Left>(tau, f)) < fd_tolerance);
      CHECK(rtf::J_exp_tau(tau) == rtf::right_jacobian(tau));
      CHECK(rtf::J_exp_tau<rtf::Left>(tau) == rtf::left_jacobian(tau));
    }
  }
}

TEMPLATE_TEST_CASE("lie jacobians: the identities between right, left, inverse and adjoint hold", "", SO2<double>,
                   SO3<double>, SE3<double>, SE2<double>) {
  using G = TestType;
  Random random;
  for (double angle : angles) {
    for (int i = 0; i < 4; ++i) {
      const auto tau = G::template tangent<Body>(random, angle);
      const auto jr = rtf::right_jacobian(tau), jl = rtf::left_jacobian(tau);
      using J = std::decay_t<decltype(jr)>;
      // J_l(x) = Ad(exp x) J_r(x); J_r(x) = J_l(-x); J J^-1 = I on both sides.
      CHECK(jl.is_approx(J(rtf::exp(tau).adjoint() * jr.matrix()), 1e-12));
      CHECK(jr.is_approx(rtf::left_jacobian(-tau), 1e-15));
      CHECK((jr * rtf::right_jacobian_inverse(tau)).is_approx(J::identity(), 1e-11));
      CHECK((rtf::left_jacobian_inverse(tau) * jl).is_approx(J::identity(), 1e-11));
      CHECK(rtf::right_jacobian_inverse(tau).is_approx(jr.inverse(), 1e-10));
    }
  }
  // At the identity every Jacobian of exp is the identity.
  const auto zero = G::template tangent<Body>(random, 0.0);
  using J = std::decay_t<decltype(rtf::right_jacobian(zero))>;
  const auto origin = decltype(zero)();
  CHECK(rtf::right_jacobian(origin) == J::identity());
  CHECK(rtf::left_jacobian_inverse(origin) == J::identity());
}

TEMPLATE_TEST_CASE("lie jacobians: log's Jacobians are its derivatives and invert exp's", "", SO2<double>, SO3<double>,
                   SE3<double>, SE2<double>) {
  using G = TestType;
  Random random;
  for (double angle : angles) {
    for (int i = 0; i < 4; ++i) {
      const auto tau = G::template tangent<Body>(random, angle);
      const auto x = rtf::exp(tau);
      using J = std::decay_t<decltype(rtf::J_log_x(x))>;
      CHECK((rtf::J_log_x(x) * rtf::J_exp_tau(rtf::log(x))).is_approx(J::identity(), 1e-9));
      CHECK((rtf::J_log_x<rtf::Left>(x) * rtf::J_exp_tau<rtf::Left>(rtf::log(x))).is_approx(J::identity(), 1e-9));
      // Central differences cross the cut of log at pi: they are taken short of it.
      if (angle < pi - 1e-2) {
        const auto f = [](const auto& m) { return rtf::log(m); };
        CHECK(error(rtf::J_log_x(x), numeric_jacobian<rtf::Right>(x, f)) < fd_tolerance);
        CHECK(error(rtf::J_log_x<rtf::Left>(x), numeric_jacobian<rtf::Left>(x, f)) < fd_tolerance);
      }
    }
  }
}

TEMPLATE_TEST_CASE("lie jacobians: inverse, compose and action, right and left, with frames", "", SO2<double>,
                   SO3<double>, SE3<double>, SE2<double>) {
  using G = TestType;
  Random random;
  for (int i = 0; i < 20; ++i) {
    const auto x = G::template sample<World, Body>(random);
    const auto y = G::template sample<Body, Link>(random);
    // Right perturbations of x are tangents of Body, left ones of World: the types say so.
    using TW = typename G::template T<World>;
    using TB = typename G::template T<Body>;
    using TL = typename G::template T<Link>;
    static_assert(std::is_same_v<decltype(rtf::J_inverse_x(x)), rtf::Jacobian<TW, TB>>);
    static_assert(std::is_same_v<decltype(rtf::J_inverse_x<rtf::Left>(x)), rtf::Jacobian<TB, TW>>);
    static_assert(std::is_same_v<decltype(rtf::J_compose_x(x, y)), rtf::Jacobian<TL, TB>>);
    static_assert(std::is_same_v<decltype(rtf::J_compose_y<rtf::Left>(x, y)), rtf::Jacobian<TW, TB>>);

    const auto inverse = [](const auto& m) { return m.inverse(); };
    CHECK(error(rtf::J_inverse_x(x), numeric_jacobian<rtf::Right>(x, inverse)) < fd_tolerance);
    CHECK(error(rtf::J_inverse_x<rtf::Left>(x), numeric_jacobian<rtf::Left>(x, inverse)) < fd_tolerance);

    const auto times_y = [&](const auto& m) { return m * y; };
    const auto x_times = [&](const auto& m) { return x * m; };
    CHECK(error(rtf::J_compose_x(x, y), numeric_jacobian<rtf::Right>(x, times_y)) < fd_tolerance);
    CHECK(error(rtf::J_compose_x<rtf::Left>(x, y), numeric_jacobian<rtf::Left>(x, times_y)) < fd_tolerance);
    CHECK(error(rtf::J_compose_y(x, y), numeric_jacobian<rtf::Right>(y, x_times)) < fd_tolerance);
    CHECK(error(rtf::J_compose_y<rtf::Left>(x, y), numeric_jacobian<rtf::Left>(y, x_times)) < fd_tolerance);

    // The chain rule, checked by the compiler: d (x y)^-1 / d x = J_inverse(x y) J_compose_x.
    const rtf::Jacobian<TW, TB> chained = rtf::J_inverse_x(x * y) * rtf::J_compose_x(x, y);
    const auto inverse_of_product = [&](const auto& m) { return (m * y).inverse(); };
    CHECK(error(chained, numeric_jacobian<rtf::Right>(x, inverse_of_product)) < fd_tolerance);

    const auto p = G::template point<Body>(random);
    const auto v = G::template vector<Body>(random);
    const auto act_p = [&](const auto& m) { return m * p; };
    const auto act_v = [&](const auto& m) { return m * v; };
    CHECK(error(rtf::J_act_x(x, p), numeric_jacobian<rtf::Right>(x, act_p)) < fd_tolerance);
    CHECK(error(rtf::J_act_x<rtf::Left>(x, p), numeric_jacobian<rtf::Left>(x, act_p)) < fd_tolerance);
    CHECK(error(rtf::J_act_x(x, v), numeric_jacobian<rtf::Right>(x, act_v)) < fd_tolerance);
    CHECK(error(rtf::J_act_x<rtf::Left>(x, v), numeric_jacobian<rtf::Left>(x, act_v)) < fd_tolerance);
    // d (x p) / d p is the rotation, with Point rows and columns of their frames.
    // d (x p) / d p is the rotation, the same for points and vectors; forward differences
    // are exact here up to rounding (the action is affine in p).
    CHECK(rtf::J_act_p(x, p).matrix() == rtf::J_act_p(x, v).matrix());
    for (int axis = 0; axis < p.eigen().size(); ++axis) {
      auto e = p.eigen();
      e.setZero();
      e(axis) = 1e-3;
      using PB = std::decay_t<decltype(p)>;
      const Eigen::VectorXd column = ((x * PB(p.eigen() + e)).eigen() - (x * p).eigen()) / 1e-3;
      CHECK((rtf::J_act_p(x, p).matrix().col(axis) - column).cwiseAbs().maxCoeff() < 1e-11);
    }
  }
}

TEMPLATE_TEST_CASE("lie jacobians: rplus, rminus, lplus and lminus", "", SO2<double>, SO3<double>, SE3<double>,
                   SE2<double>) {
  using G = TestType;
  Random random;
  for (double angle : {1e-7, 0.4, 2.0, pi - 1e-3}) {
    for (int i = 0; i < 4; ++i) {
      const auto x = G::template sample<World, Body>(random);
      const auto tau_b = G::template tangent<Body>(random, angle);
      const auto tau_w = G::template tangent<World>(random, angle);
      const auto f_rplus = [&](const auto& m) { return rtf::rplus(m, tau_b); };
      const auto f_lplus = [&](const auto& m) { return rtf::lplus(tau_w, m); };
      CHECK(error(rtf::J_rplus_x(x, tau_b), numeric_jacobian<rtf::Right>(x, f_rplus)) < fd_tolerance);
      CHECK(error(rtf::J_lplus_x(tau_w, x), numeric_jacobian<rtf::Left>(x, f_lplus)) < fd_tolerance);
      const auto g_rplus = [&](const auto& t) { return rtf::rplus(x, t); };
      const auto g_lplus = [&](const auto& t) { return rtf::lplus(t, x); };
      CHECK(error(rtf::J_rplus_tau(x, tau_b), numeric_jacobian_of_tangent<rtf::Right>(tau_b, g_rplus)) < fd_tolerance);
      CHECK(error(rtf::J_lplus_tau(tau_w, x), numeric_jacobian_of_tangent<rtf::Left>(tau_w, g_lplus)) < fd_tolerance);

      const auto y = rtf::rplus(x, tau_b);
      const auto m_y = [&](const auto& m) { return rtf::rminus(m, x); };
      const auto m_x = [&](const auto& m) { return rtf::rminus(y, m); };
      CHECK(error(rtf::J_rminus_y(y, x), numeric_jacobian<rtf::Right>(y, m_y)) < fd_tolerance);
      CHECK(error(rtf::J_rminus_x(y, x), numeric_jacobian<rtf::Right>(x, m_x)) < fd_tolerance);
      const auto z = rtf::lplus(tau_w, x);
      const auto l_y = [&](const auto& m) { return rtf::lminus(m, x); };
      const auto l_x = [&](const auto& m) { return rtf::lminus(z, m); };
      CHECK(error(rtf::J_lminus_y(z, x), numeric_jacobian<rtf::Left>(z, l_y)) < fd_tolerance);
      CHECK(error(rtf::J_lminus_x(z, x), numeric_jacobian<rtf::Left>(x, l_x)) < fd_tolerance);
    }
  }
}

TEMPLATE_TEST_CASE("lie jacobians: autodiff of exp through a dual number gives the right Jacobian", "", SO2<double>,
                   SO3<double>, SE3<double>, SE2<double>) {
  using G = TestType;
  using GD = typename G::template with_scalar<Dual>;
  Random random;
  for (double angle : angles) {
    const auto tau = G::template tangent<Body>(random, angle);
    using TD = typename GD::template T<Body>;
    const auto base = rtf::exp(tau).template cast<Dual>();
    Eigen::MatrixXd autodiff(G::n, G::n);
    for (int i = 0; i < G::n; ++i) {
      // d/ds log(exp(tau)^-1 exp(tau + s e_i)) at s = 0 is column i of J_r(tau).
      typename TD::eigen_type t = tau.eigen().template cast<Dual>();
      t(i).b = 1.0;
      const auto relative = rtf::rminus(rtf::exp(TD(t)), base);
      for (int row = 0; row < G::n; ++row) autodiff(row, i) = relative.eigen()(row).b;
    }
    CHECK(error(rtf::right_jacobian(tau), autodiff) < 1e-9);
  }
}

#if defined(RTF_HAVE_CERES_JET)
TEMPLATE_TEST_CASE("lie jacobians: ceres::Jet autodiff of log, inverse and action agrees, in double and float", "",
                   SO2<double>, SO3<double>, SE3<double>, SE2<double>, SO2<float>, SO3<float>, SE3<float>, SE2<float>) {
  using G = TestType;
  using S = typename G::template T<Body>::scalar_type;
  constexpr int n = G::n;
  using Jet = ceres::Jet<S, n>;
  using GJ = typename G::template with_scalar<Jet>;
  // Against the analytic Jacobian in the same scalar: rounding of the two computations.
  const double tolerance = std::is_same_v<S, float> ? 2e-4 : 1e-9;
  Random random;
  for (double angle : {0.2, 1.0, 2.8}) {
    const auto x = rtf::exp(G::template tangent<Body>(random, angle)).template relabel<World, Body>();
    using TB = typename GJ::template T<Body>;
    typename TB::eigen_type delta;
    for (int i = 0; i < n; ++i) delta(i) = Jet(S(0), i);
    const auto perturbed = rtf::rplus(x.template cast<Jet>(), TB(delta));
    // d x^-1 / d x (right): the Jet's derivatives of rminus(x exp(d))^-1 against x^-1.
    const auto inv = rtf::rminus(perturbed.inverse(), x.inverse().template cast<Jet>());
    Eigen::MatrixXd j_inverse(n, n);
    for (int row = 0; row < n; ++row) j_inverse.row(row) = inv.eigen()(row).v.transpose().template cast<double>();
    CHECK(error(rtf::J_inverse_x(x), j_inverse) < tolerance);
    // d (x p) / d x (right).
    const auto p = G::template point<Body>(random);
    const auto moved = perturbed * p.template cast<Jet>();
    Eigen::MatrixXd j_act(p.eigen().size(), n);
    for (int row = 0; row < p.eigen().size(); ++row) {
      j_act.row(row) = moved.eigen()(row).v.transpose().template cast<double>();
    }
    CHECK(error(rtf::J_act_x(x, p), j_act) < tolerance);
    // d log(m) / d m (right), m a motion of Body.
    const auto m = x.template relabel<Body, Body>();
    const auto logged = rtf::log(rtf::rplus(m.template cast<Jet>(), TB(delta)));
    Eigen::MatrixXd j_log(n, n);
    for (int row = 0; row < n; ++row) j_log.row(row) = logged.eigen()(row).v.transpose().template cast<double>();
    CHECK(error(rtf::J_log_x(m), j_log) < tolerance);
  }
}
#endif

TEMPLATE_TEST_CASE("lie jacobians: float Jacobians are double's to float precision", "", SO2<float>, SO3<float>,
                   SE3<float>, SE2<float>) {
  using G = TestType;
  Random random;
  for (double angle : angles) {
    const auto tau = G::template tangent<Body>(random, angle);
    const auto tau_d = tau.template cast<double>();
    const auto x = G::template sample<World, Body>(random);
    const auto x_d = x.template cast<double>();
    const double tol = 2e-5;
    CHECK(error(rtf::right_jacobian(tau), rtf::right_jacobian(tau_d).matrix()) < tol);
    CHECK(error(rtf::left_jacobian_inverse(tau), rtf::left_jacobian_inverse(tau_d).matrix()) < tol);
    CHECK(error(rtf::J_inverse_x(x), rtf::J_inverse_x(x_d).matrix()) < tol);
    const auto p = G::template point<Body>(random);
    CHECK(error(rtf::J_act_x<rtf::Left>(x, p), rtf::J_act_x<rtf::Left>(x_d, p.template cast<double>()).matrix()) <
          tol * 4);
    static_assert(std::is_same_v<typename std::decay_t<decltype(rtf::right_jacobian(tau))>::scalar_type, float>);
  }
}
