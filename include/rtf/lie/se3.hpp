// rtf/lie/se3.hpp: the calculus of SE(3) with frames: the right and left Jacobians of exp and
// their inverses, and the Jacobians of a transform's action on points and vectors (the
// operations' Jacobians, written once for every group, are in rtf/lie/jacobians.hpp).
#pragma once

#include <Eigen/Core>

#include <type_traits>

#include "rtf/detail/lie_coefficients.hpp"
#include "rtf/detail/so3.hpp"
#include "rtf/frame.hpp"
#include "rtf/lie/jacobian.hpp"
#include "rtf/lie/jacobians.hpp"
#include "rtf/lie/so3.hpp"
#include "rtf/point.hpp"
#include "rtf/tangent.hpp"
#include "rtf/transform.hpp"

namespace rtf {

namespace detail {

/// The block Q(rho, omega) of SE(3)'s left Jacobian (Barfoot, State Estimation for Robotics,
/// 7.1.5), with P = [rho]x, W = [omega]x, t = |omega|:
/// Q = P / 2 + c1 (W P + P W + W P W) + c2 (W W P + P W W - 3 W P W) + c3 (W P W W + W W P W),
/// c1 = (t - sin t) / t^3, c2 = (t^2 + 2 cos t - 2) / (2 t^4), c3 = (2 t - 3 sin t + t cos t) / (2 t^5)
/// (series near 0: rtf/detail/lie_coefficients.hpp).
template <class Scalar>
Eigen::Matrix<Scalar, 3, 3> se3_q_block(const Eigen::Matrix<Scalar, 3, 1>& rho,
                                        const Eigen::Matrix<Scalar, 3, 1>& omega) {
  using std::sqrt;
  using M = Eigen::Matrix<Scalar, 3, 3>;
  const Scalar t2 = omega.squaredNorm();
  const Scalar t = sqrt(t2);
  const M p = skew(rho), w = skew(omega);
  const M wp = w * p, pw = p * w, wpw = wp * w, ww = w * w;
  return Scalar(0.5) * p + one_minus_sinc_over_square(t, t2) * M(wp + pw + wpw) +
         q_second_coefficient(t, t2) * M(ww * p + pw * w - Scalar(3) * wpw) +
         q_third_coefficient(t, t2) * M(wpw * w + w * wpw);
}

/// J_l(xi) of SE(3) in the (rho, omega) order: [[J_l(omega), Q], [0, J_l(omega)]].
template <class Scalar>
Eigen::Matrix<Scalar, 6, 6> se3_left_jacobian(const Eigen::Matrix<Scalar, 6, 1>& xi) {
  const Eigen::Matrix<Scalar, 3, 1> rho = xi.template head<3>(), omega = xi.template tail<3>();
  const Eigen::Matrix<Scalar, 3, 3> j = so3_left_jacobian(omega);
  Eigen::Matrix<Scalar, 6, 6> m = Eigen::Matrix<Scalar, 6, 6>::Zero();
  m.template topLeftCorner<3, 3>() = j;
  m.template topRightCorner<3, 3>() = se3_q_block(rho, omega);
  m.template bottomRightCorner<3, 3>() = j;
  return m;
}

/// J_l(xi)^-1 of SE(3): [[J^-1, -J^-1 Q J^-1], [0, J^-1]] with J = J_l(omega).
template <class Scalar>
Eigen::Matrix<Scalar, 6, 6> se3_left_jacobian_inverse(const Eigen::Matrix<Scalar, 6, 1>& xi) {
  const Eigen::Matrix<Scalar, 3, 1> rho = xi.template head<3>(), omega = xi.template tail<3>();
  const Eigen::Matrix<Scalar, 3, 3> j_inv = so3_left_jacobian_inverse(omega);
  Eigen::Matrix<Scalar, 6, 6> m = Eigen::Matrix<Scalar, 6, 6>::Zero();
  m.template topLeftCorner<3, 3>() = j_inv;
  m.template topRightCorner<3, 3>() = -j_inv * se3_q_block(rho, omega) * j_inv;
  m.template bottomRightCorner<3, 3>() = j_inv;
  return m;
}

}  // namespace detail

/// The left Jacobian of SE(3), [[J_l(omega), Q(rho, omega)], [0, J_l(omega)]] in the
/// (rho, omega) order (Barfoot, State Estimation for Robotics, 7.1.5): exp(xi + d) =
/// exp(J_l(xi) d) exp(xi) to first order in d.
template <class F, class S>
Jacobian<Twist<F, S>, Twist<F, S>> left_jacobian(const Twist<F, S>& xi) {
  return Jacobian<Twist<F, S>, Twist<F, S>>(detail::se3_left_jacobian(xi.eigen()));
}
/// The right Jacobian of SE(3), J_r(xi) = J_l(-xi): exp(xi + d) = exp(xi) exp(J_r(xi) d).
template <class F, class S>
Jacobian<Twist<F, S>, Twist<F, S>> right_jacobian(const Twist<F, S>& xi) {
  return Jacobian<Twist<F, S>, Twist<F, S>>(detail::se3_left_jacobian(Eigen::Matrix<S, 6, 1>(-xi.eigen())));
}
/// J_l(xi)^-1, closed form (finite for |omega| < 2 pi).
template <class F, class S>
Jacobian<Twist<F, S>, Twist<F, S>> left_jacobian_inverse(const Twist<F, S>& xi) {
  return Jacobian<Twist<F, S>, Twist<F, S>>(detail::se3_left_jacobian_inverse(xi.eigen()));
}
/// J_r(xi)^-1 = J_l(-xi)^-1.
template <class F, class S>
Jacobian<Twist<F, S>, Twist<F, S>> right_jacobian_inverse(const Twist<F, S>& xi) {
  return Jacobian<Twist<F, S>, Twist<F, S>>(detail::se3_left_jacobian_inverse(Eigen::Matrix<S, 6, 1>(-xi.eigen())));
}

/// d (T p) / d T for p a Point<B> or Vector<B> and T : Transform<A, B>, in the (rho, omega)
/// order. Right (T exp(xi_b)): R [I, -[p]x] for a point, R [0, -[v]x] for a vector, columns
/// a Twist<B>; left (exp(xi_a) T): [I, -[T p]x] and [0, -[R v]x], columns a Twist<A> (Sola,
/// Deray & Atchuthan, A micro Lie theory, the SE(3) appendix).
template <class Side = Right, class A, class B, class S, class P>
auto J_act_x(const Transform<A, B, S>& t, const P& p) {
  detail::check_side<Side>();
  static_assert(detail::map_must_accept<B, typename P::frame>::value);
  using Out = detail::acted_t<A, P>;
  using F = std::conditional_t<std::is_same_v<Side, Right>, B, A>;
  const Eigen::Matrix<S, 3, 3>& r = t.rotation().matrix();
  Eigen::Matrix<S, 3, 6> m;
  const Eigen::Matrix<S, 3, 3> translation_part = Eigen::Matrix<S, 3, 3>::Identity() * (P::is_position ? S(1) : S(0));
  if constexpr (std::is_same_v<Side, Right>) {
    m << r * translation_part, -r * detail::skew(p.eigen());
  } else {
    const Eigen::Matrix<S, 3, 1> moved = (t * p).eigen();
    m << translation_part, -detail::skew(moved);
  }
  return Jacobian<Out, Twist<F, S>>(m);
}
/// d (T p) / d p = R, for p a Point<B> or Vector<B>.
template <class A, class B, class S, class P>
Jacobian<detail::acted_t<A, P>, P> J_act_p(const Transform<A, B, S>& t, const P& p) {
  static_assert(detail::map_must_accept<B, typename P::frame>::value);
  static_cast<void>(p);
  return Jacobian<detail::acted_t<A, P>, P>(t.rotation().matrix());
}

}  // namespace rtf
