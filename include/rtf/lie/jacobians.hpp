// rtf/lie/jacobians.hpp: the Jacobians of the group operations, written once for SO(3), SE(3)
// and SE(2) from each group's adjoint and its right and left Jacobians (rtf/lie/so3.hpp,
// se3.hpp, se2.hpp), typed: each one's In and Out say which perturbation it is for.
#pragma once

#include <type_traits>

#include "rtf/frame.hpp"
#include "rtf/lie/jacobian.hpp"
#include "rtf/lie/plus_minus.hpp"

namespace rtf {

namespace detail {

/// The tangent of frame F of the group of X.
template <class X, class F>
using tangent_of = typename X::template tangent_type<F>;

/// The identity Jacobian of the tangents of frame F.
template <class X, class F>
Jacobian<tangent_of<X, F>, tangent_of<X, F>> identity_jacobian() {
  return Jacobian<tangent_of<X, F>, tangent_of<X, F>>::identity();
}

/// The Jacobians of x * y are for two values of one group whose frames chain.
template <class X, class Y>
constexpr void check_product() {
  static_assert(std::is_same_v<tangent_of<X, void>, tangent_of<Y, void>>,
                "rtf: the Jacobians of a product are for two values of one group (two rotations or two "
                "transforms); make the rotation a transform (Transform(R)) first");
  static_assert(frames_must_chain<typename X::to_frame, typename X::from_frame, typename Y::to_frame,
                                  typename Y::from_frame>::value);
}
template <bool OnTheRight, class X, class Tangent>
constexpr void check_perturbation() {
  static_assert(tangent_must_perturb_its_side<OnTheRight, typename X::to_frame, typename X::from_frame,
                                              typename Tangent::frame>::value);
}

}  // namespace detail

/// The adjoint Ad(x) as a Jacobian: for x : X<A, B> (Rotation, Transform, Transform2), d (x *
/// tau_b) / d tau_b, carrying tangents of B into A. With it a Jacobian for one side becomes
/// the other's: a right perturbation x exp(tau_b) is the left one exp(x * tau_b) x, so
/// J_right = J_left * adjoint_jacobian(x).
template <class X>
Jacobian<detail::tangent_of<X, typename X::to_frame>, detail::tangent_of<X, typename X::from_frame>> adjoint_jacobian(
    const X& x) {
  return Jacobian<detail::tangent_of<X, typename X::to_frame>, detail::tangent_of<X, typename X::from_frame>>(
      x.adjoint());
}

// Conventions (Sola, Deray & Atchuthan, A micro Lie theory for state estimation in robotics,
// 2018, whose Jacobian blocks of the elementary operations these are): for
// f : X -> Y, the right Jacobian is d f / d tau with f(x exp(tau)) = f(x) exp(J tau), the left
// one with f(exp(tau) x) = exp(J tau) f(x). For x : X<A, B>, a right Jacobian's columns are
// tangents of B and a left one's of A, so the type of each says the side.

/// d x^-1 / d x. Right: -Ad(x), a Jacobian<tangent of A, tangent of B> (x^-1 : X<B, A> is
/// perturbed on the right by tangents of A); left: -Ad(x^-1).
template <class Side = Right, class X>
auto J_inverse_x(const X& x) {
  detail::check_side<Side>();
  if constexpr (std::is_same_v<Side, Right>) {
    return -adjoint_jacobian(x);
  } else {
    return -adjoint_jacobian(x.inverse());
  }
}

/// d (x y) / d x, for x : X<A, B>, y : X<B, C>. Right: Ad(y^-1), tangents of B to C;
/// left: the identity of the tangents of A.
template <class Side = Right, class X, class Y>
auto J_compose_x(const X&, const Y& y) {
  detail::check_side<Side>();
  detail::check_product<X, Y>();
  if constexpr (std::is_same_v<Side, Right>) {
    return adjoint_jacobian(y.inverse());
  } else {
    return detail::identity_jacobian<X, typename X::to_frame>();
  }
}

/// d (x y) / d y, for x : X<A, B>, y : X<B, C>. Right: the identity of the tangents of C;
/// left: Ad(x), tangents of B to A.
template <class Side = Right, class X, class Y>
auto J_compose_y(const X& x, const Y&) {
  detail::check_side<Side>();
  detail::check_product<X, Y>();
  if constexpr (std::is_same_v<Side, Right>) {
    return detail::identity_jacobian<Y, typename Y::from_frame>();
  } else {
    return adjoint_jacobian(x);
  }
}

/// d exp(tau) / d tau for a tangent of F: the right Jacobian J_r(tau), or with Left
/// the left Jacobian J_l(tau).
template <class Side = Right, class Tangent>
auto J_exp_tau(const Tangent& tau) {
  detail::check_side<Side>();
  if constexpr (std::is_same_v<Side, Right>) {
    return right_jacobian(tau);
  } else {
    return left_jacobian(tau);
  }
}

/// d log(x) / d x for a motion x : X<F, F>: J_r^-1(log x), or with Left J_l^-1(log x).
template <class Side = Right, class X>
auto J_log_x(const X& x) {
  detail::check_side<Side>();
  if constexpr (std::is_same_v<Side, Right>) {
    return right_jacobian_inverse(log(x));
  } else {
    return left_jacobian_inverse(log(x));
  }
}

/// d rplus(x, tau) / d x, right perturbations: Ad(exp(tau))^-1 = Ad(exp(-tau)).
template <class X, class Tangent>
auto J_rplus_x(const X&, const Tangent& tau) {
  detail::check_perturbation<true, X, Tangent>();
  return adjoint_jacobian(exp(-tau));
}
/// d rplus(x, tau) / d tau: J_r(tau).
template <class X, class Tangent>
auto J_rplus_tau(const X&, const Tangent& tau) {
  detail::check_perturbation<true, X, Tangent>();
  return right_jacobian(tau);
}
/// d lplus(tau, x) / d x, left perturbations: Ad(exp(tau)).
template <class Tangent, class X>
auto J_lplus_x(const Tangent& tau, const X&) {
  detail::check_perturbation<false, X, Tangent>();
  return adjoint_jacobian(exp(tau));
}
/// d lplus(tau, x) / d tau: J_l(tau).
template <class Tangent, class X>
auto J_lplus_tau(const Tangent& tau, const X&) {
  detail::check_perturbation<false, X, Tangent>();
  return left_jacobian(tau);
}
/// d rminus(y, x) / d y, right perturbations: J_r^-1(rminus(y, x)).
template <class Y, class X>
auto J_rminus_y(const Y& y, const X& x) {
  return right_jacobian_inverse(rminus(y, x));
}
/// d rminus(y, x) / d x, right perturbations: -J_l^-1(rminus(y, x)).
template <class Y, class X>
auto J_rminus_x(const Y& y, const X& x) {
  return -left_jacobian_inverse(rminus(y, x));
}
/// d lminus(y, x) / d y, left perturbations: J_l^-1(lminus(y, x)).
template <class Y, class X>
auto J_lminus_y(const Y& y, const X& x) {
  return left_jacobian_inverse(lminus(y, x));
}
/// d lminus(y, x) / d x, left perturbations: -J_r^-1(lminus(y, x)).
template <class Y, class X>
auto J_lminus_x(const Y& y, const X& x) {
  return -right_jacobian_inverse(lminus(y, x));
}

}  // namespace rtf
