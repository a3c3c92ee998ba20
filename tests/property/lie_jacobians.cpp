// Property tests of the typed Jacobians (rtf/lie/): every Jacobian of SO(2), SE(2), SO(3) and
// SE(3) against central differences of the function it differentiates, on random values and
// within 1e-6 of 0 and of pi, and the identities between them (autodiff and float in
// lie_jacobians_autodiff.cpp).
#include <rtf/lie/jacobians.hpp>

#include <type_traits>

#include "catch.hpp"
#include "lie_groups.hpp"
#include "rtf_test.hpp"

using namespace rtf_test;
using namespace lie_test;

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
