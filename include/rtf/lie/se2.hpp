// rtf/lie/se2.hpp: the calculus of SE(2) with frames: the right and left Jacobians of exp and
// their inverses, and the Jacobians of a transform's action on points and vectors of the
// plane (the operations' Jacobians, written once for every group, are in jacobians.hpp).
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <type_traits>

#include "rtf/detail/lie_coefficients.hpp"
#include "rtf/detail/so2.hpp"
#include "rtf/frame.hpp"
#include "rtf/lie/jacobian.hpp"
#include "rtf/lie/jacobians.hpp"
#include "rtf/lie/so2.hpp"
#include "rtf/point.hpp"
#include "rtf/tangent2.hpp"
#include "rtf/transform2.hpp"

namespace rtf {

namespace detail {

/// J_r(xi) of SE(2) for xi = (rho_1, rho_2, t) (Sola, Deray & Atchuthan, A micro Lie theory,
/// the SE(2) appendix): [[a, b, rho_1 p - rho_2 q], [-b, a, rho_1 q + rho_2 p], [0, 0, 1]] with
/// (a, b) = (sin t / t, (1 - cos t) / t), q = (1 - cos t) / t^2 and p = (t - sin t) / t^2.
template <class Scalar>
Eigen::Matrix<Scalar, 3, 3> se2_right_jacobian(const Eigen::Matrix<Scalar, 3, 1>& xi) {
  using std::sin;
  const Scalar t = xi.z(), t2 = t * t;
  const Eigen::Matrix<Scalar, 2, 1> ab = se2_v_coefficients(t);
  Scalar q;
  if (t2 < detail::literal<Scalar>(1e-6L)) {
    q = Scalar(0.5) - t2 / Scalar(24) + t2 * t2 / Scalar(720);
  } else {
    const Scalar half = sin(t / Scalar(2));
    q = Scalar(2) * half * half / t2;
  }
  const Scalar p = t * one_minus_sinc_over_square(t, t2);
  Eigen::Matrix<Scalar, 3, 3> m;
  m << ab.x(), ab.y(), xi.x() * p - xi.y() * q,  //
      -ab.y(), ab.x(), xi.x() * q + xi.y() * p,  //
      Scalar(0), Scalar(0), Scalar(1);
  return m;
}

/// J_r(xi)^-1 of SE(2): [[A^-1, -A^-1 v], [0, 1]] for J_r = [[A, v], [0, 1]], where
/// A^-1 = [[h, -t/2], [t/2, h]] with h = (t / 2) cot(t / 2) (finite for |t| < 2 pi).
template <class Scalar>
Eigen::Matrix<Scalar, 3, 3> se2_right_jacobian_inverse(const Eigen::Matrix<Scalar, 3, 1>& xi) {
  const Eigen::Matrix<Scalar, 3, 3> j = se2_right_jacobian(xi);
  const Scalar h = se2_v_inverse_diagonal(xi.z()), half = xi.z() / Scalar(2);
  Eigen::Matrix<Scalar, 2, 2> a_inv;
  a_inv << h, -half, half, h;
  Eigen::Matrix<Scalar, 3, 3> m = Eigen::Matrix<Scalar, 3, 3>::Identity();
  m.template topLeftCorner<2, 2>() = a_inv;
  m.template topRightCorner<2, 1>() = -a_inv * j.template topRightCorner<2, 1>();
  return m;
}

}  // namespace detail

/// The right Jacobian of SE(2): exp(xi + d) = exp(xi) exp(J_r(xi) d) to first order in d.
template <class F, class S>
Jacobian<Twist2<F, S>, Twist2<F, S>> right_jacobian(const Twist2<F, S>& xi) {
  return Jacobian<Twist2<F, S>, Twist2<F, S>>(detail::se2_right_jacobian(xi.eigen()));
}
/// The left Jacobian of SE(2), J_l(xi) = J_r(-xi): exp(xi + d) = exp(J_l(xi) d) exp(xi).
template <class F, class S>
Jacobian<Twist2<F, S>, Twist2<F, S>> left_jacobian(const Twist2<F, S>& xi) {
  return Jacobian<Twist2<F, S>, Twist2<F, S>>(detail::se2_right_jacobian(Eigen::Matrix<S, 3, 1>(-xi.eigen())));
}
/// J_r(xi)^-1, closed form.
template <class F, class S>
Jacobian<Twist2<F, S>, Twist2<F, S>> right_jacobian_inverse(const Twist2<F, S>& xi) {
  return Jacobian<Twist2<F, S>, Twist2<F, S>>(detail::se2_right_jacobian_inverse(xi.eigen()));
}
/// J_l(xi)^-1 = J_r(-xi)^-1.
template <class F, class S>
Jacobian<Twist2<F, S>, Twist2<F, S>> left_jacobian_inverse(const Twist2<F, S>& xi) {
  return Jacobian<Twist2<F, S>, Twist2<F, S>>(detail::se2_right_jacobian_inverse(Eigen::Matrix<S, 3, 1>(-xi.eigen())));
}

/// d (T p) / d T for p a Point2<B> or Vector2<B> and T : Transform2<A, B>, in the
/// (rho, omega) order. Right (T exp(xi_b)): R [I, (-p_y, p_x)^T] for a point, R [0, (-v_y,
/// v_x)^T] for a vector, columns a Twist2<B>; left (exp(xi_a) T): [I, (-q_y, q_x)^T] with
/// q = T p (or R v, and 0 for the translation part), columns a Twist2<A>.
template <class Side = Right, class A, class B, class S, class P>
auto J_act_x(const Transform2<A, B, S>& t, const P& p) {
  detail::check_side<Side>();
  static_assert(detail::map_must_accept<B, typename P::frame>::value);
  using Out = detail::acted2_t<A, P>;
  using F = std::conditional_t<std::is_same_v<Side, Right>, B, A>;
  const Eigen::Matrix<S, 2, 2>& r = t.rotation().matrix();
  const Eigen::Matrix<S, 2, 2> translation_part = Eigen::Matrix<S, 2, 2>::Identity() * (P::is_position ? S(1) : S(0));
  Eigen::Matrix<S, 2, 3> m;
  if constexpr (std::is_same_v<Side, Right>) {
    m << r * translation_part, r * Eigen::Matrix<S, 2, 1>(-p.y(), p.x());
  } else {
    const Eigen::Matrix<S, 2, 1> q = (t * p).eigen();
    m << translation_part, Eigen::Matrix<S, 2, 1>(-q.y(), q.x());
  }
  return Jacobian<Out, Twist2<F, S>>(m);
}
/// d (T p) / d p = R, for p a Point2<B> or Vector2<B>.
template <class A, class B, class S, class P>
Jacobian<detail::acted2_t<A, P>, P> J_act_p(const Transform2<A, B, S>& t, const P& p) {
  static_assert(detail::map_must_accept<B, typename P::frame>::value);
  static_cast<void>(p);
  return Jacobian<detail::acted2_t<A, P>, P>(t.rotation().matrix());
}

}  // namespace rtf
