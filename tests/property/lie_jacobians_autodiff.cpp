// Property tests of the typed Jacobians (rtf/lie/) by autodiff of the functions they
// differentiate: a dual number through exp, ceres::Jet (when Ceres is installed) through log,
// inverse and action in double and float; and float Jacobians against double's.
#include <rtf/lie/jacobians.hpp>

#include <Eigen/Core>

#include <type_traits>

#include "catch.hpp"
#include "dual.hpp"
#include "lie_groups.hpp"
#include "rtf_test.hpp"

#if defined(RTF_HAVE_CERES_JET)
#include <ceres/jet.h>
#endif

using namespace rtf_test;
using namespace lie_test;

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
