// rtf/lie/so3.hpp: the calculus of SO(3) with frames: the right and left Jacobians of exp and
// their inverses, and the Jacobians of a rotation's action on points and vectors (the
// operations' Jacobians, written once for every group, are in rtf/lie/jacobians.hpp).
#pragma once

#include <Eigen/Core>

#include <type_traits>

#include "rtf/detail/so3.hpp"
#include "rtf/frame.hpp"
#include "rtf/lie/jacobian.hpp"
#include "rtf/lie/jacobians.hpp"
#include "rtf/point.hpp"
#include "rtf/rotation.hpp"
#include "rtf/tangent.hpp"

namespace rtf {

/// The left Jacobian of SO(3), J_l(w) = I + B [w]x + C [w]x^2 with B = (1 - cos t)/t^2,
/// C = (t - sin t)/t^3, t = |w| (Barfoot, State Estimation for Robotics, eq. 7.77): exp(w + d)
/// = exp(J_l(w) d) exp(w) to first order in d. It is also the V of SE(3)'s exp (translation
/// = J_l(omega) rho). Taylor series in t^2 below 1e-6.
template <class F, class S>
Jacobian<RotationVector<F, S>, RotationVector<F, S>> left_jacobian(const RotationVector<F, S>& w) {
  return Jacobian<RotationVector<F, S>, RotationVector<F, S>>(detail::so3_left_jacobian(w.eigen()));
}
/// The right Jacobian of SO(3), J_r(w) = J_l(-w) = J_l(w)^T: exp(w + d) = exp(w) exp(J_r(w) d).
template <class F, class S>
Jacobian<RotationVector<F, S>, RotationVector<F, S>> right_jacobian(const RotationVector<F, S>& w) {
  return Jacobian<RotationVector<F, S>, RotationVector<F, S>>(
      detail::so3_left_jacobian(Eigen::Matrix<S, 3, 1>(-w.eigen())));
}
/// J_l(w)^-1 = I - [w]x / 2 + D [w]x^2, D = (1 - t sin t / (2 (1 - cos t))) / t^2; finite for
/// |w| < 2 pi, which covers every rotation vector log gives (|w| <= pi).
template <class F, class S>
Jacobian<RotationVector<F, S>, RotationVector<F, S>> left_jacobian_inverse(const RotationVector<F, S>& w) {
  return Jacobian<RotationVector<F, S>, RotationVector<F, S>>(detail::so3_left_jacobian_inverse(w.eigen()));
}
/// J_r(w)^-1 = J_l(-w)^-1.
template <class F, class S>
Jacobian<RotationVector<F, S>, RotationVector<F, S>> right_jacobian_inverse(const RotationVector<F, S>& w) {
  return Jacobian<RotationVector<F, S>, RotationVector<F, S>>(
      detail::so3_left_jacobian_inverse(Eigen::Matrix<S, 3, 1>(-w.eigen())));
}

namespace detail {
/// The point or vector of frame A a map X<A, B> gives for P of B.
template <class A, class P>
using acted_t =
    std::conditional_t<P::is_position, Point<A, typename P::scalar_type>, Vector<A, typename P::scalar_type>>;
}  // namespace detail

/// d (R p) / d R for p a Point<B> or Vector<B> and R : Rotation<A, B>. Right (R exp(w_b)):
/// -R [p]x, columns a RotationVector<B>; left (exp(w_a) R): -[R p]x, columns a
/// RotationVector<A> (Sola, Deray & Atchuthan, A micro Lie theory for state estimation in
/// robotics, 2018, the SO(3) appendix).
template <class Side = Right, class A, class B, class S, class P>
auto J_act_x(const Rotation<A, B, S>& r, const P& p) {
  detail::check_side<Side>();
  static_assert(detail::map_must_accept<B, typename P::frame>::value);
  using Out = detail::acted_t<A, P>;
  if constexpr (std::is_same_v<Side, Right>) {
    return Jacobian<Out, RotationVector<B, S>>(Eigen::Matrix<S, 3, 3>(-r.matrix() * detail::skew(p.eigen())));
  } else {
    return Jacobian<Out, RotationVector<A, S>>(
        Eigen::Matrix<S, 3, 3>(-detail::skew(Eigen::Matrix<S, 3, 1>(r.matrix() * p.eigen()))));
  }
}
/// d (R p) / d p = R, for p a Point<B> or Vector<B>.
template <class A, class B, class S, class P>
Jacobian<detail::acted_t<A, P>, P> J_act_p(const Rotation<A, B, S>& r, const P& p) {
  static_assert(detail::map_must_accept<B, typename P::frame>::value);
  static_cast<void>(p);
  return Jacobian<detail::acted_t<A, P>, P>(r.matrix());
}

}  // namespace rtf
