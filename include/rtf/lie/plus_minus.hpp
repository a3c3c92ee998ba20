// rtf/lie/plus_minus.hpp: the perturbation sides Right and Left, and the four operators of
// calculus on a Lie group (Sola, Deray & Atchuthan, A micro Lie theory, 2018, section 2):
// rplus, rminus, lplus, lminus, typed by the composition law.
#pragma once

#include <type_traits>

#include "rtf/frame.hpp"

namespace rtf {

/// The right (local, body) side: a value X<A, B> is perturbed as X * exp(tau) with tau a
/// tangent of B, its From frame. rtf's default side, as manif's and Ceres'.
struct Right {};
/// The left (global, spatial) side: X<A, B> is perturbed as exp(tau) * X with tau a tangent
/// of A, its To frame.
struct Left {};

namespace detail {
template <class Side>
inline constexpr bool is_side = std::is_same_v<Side, Right> || std::is_same_v<Side, Left>;
template <class Side>
constexpr void check_side() {
  static_assert(is_side<Side>, "rtf: the perturbation side is rtf::Right (X * exp(tau)) or rtf::Left (exp(tau) * X)");
}
}  // namespace detail

/// x (+) tau = x * exp(tau): for x : X<A, B>, tau is a tangent of B (Twist<B>,
/// RotationVector<B>, Twist2<B>); a tangent of another frame does not compile.
template <class X, class Tangent>
X rplus(const X& x, const Tangent& tau) {
  if constexpr (detail::tangent_must_perturb_its_side<true, typename X::to_frame, typename X::from_frame,
                                                      typename Tangent::frame>::value) {
    return x * exp(tau);
  } else {
    return x;
  }
}
/// y (-) x = log(x^-1 * y): for x, y : X<A, B>, the tangent of B that takes x to y on the
/// right, rplus(x, rminus(y, x)) = y.
template <class Y, class X>
auto rminus(const Y& y, const X& x) {
  return log(x.inverse() * y);
}
/// tau (+) x = exp(tau) * x: for x : X<A, B>, tau is a tangent of A.
template <class Tangent, class X>
X lplus(const Tangent& tau, const X& x) {
  if constexpr (detail::tangent_must_perturb_its_side<false, typename X::to_frame, typename X::from_frame,
                                                      typename Tangent::frame>::value) {
    return exp(tau) * x;
  } else {
    return x;
  }
}
/// log(y * x^-1): for x, y : X<A, B>, the tangent of A that takes x to y on the left,
/// lplus(lminus(y, x), x) = y.
template <class Y, class X>
auto lminus(const Y& y, const X& x) {
  return log(y * x.inverse());
}

}  // namespace rtf
