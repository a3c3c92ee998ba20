// rtf/lie/so2.hpp: the calculus of SO(2) with frames: the right and left Jacobians of exp and
// their inverses (all the 1x1 identity: SO(2) is commutative), and the Jacobians of a plane
// rotation's action on points and vectors (the operations' Jacobians, written once for every
// group, are in rtf/lie/jacobians.hpp).
#pragma once

#include <Eigen/Core>

#include <type_traits>

#include "rtf/frame.hpp"
#include "rtf/lie/jacobian.hpp"
#include "rtf/lie/jacobians.hpp"
#include "rtf/point.hpp"
#include "rtf/rotation2.hpp"
#include "rtf/tangent2.hpp"

namespace rtf {

namespace detail {
template <class F, class S>
Jacobian<RotationAngle<F, S>, RotationAngle<F, S>> so2_unit_jacobian() {
  return Jacobian<RotationAngle<F, S>, RotationAngle<F, S>>::identity();
}
/// The point or vector of the plane of A a map X<A, B> gives for P of B.
template <class A, class P>
using acted2_t =
    std::conditional_t<P::is_position, Point2<A, typename P::scalar_type>, Vector2<A, typename P::scalar_type>>;
}  // namespace detail

/// The right Jacobian of SO(2): exp(a + d) = exp(a) exp(d) exactly, so J_r(a) = 1 (Sola,
/// Deray & Atchuthan, A micro Lie theory for state estimation in robotics, 2018, the SO(2)
/// appendix). As a typed Jacobian it still says which tangent it maps.
template <class F, class S>
Jacobian<RotationAngle<F, S>, RotationAngle<F, S>> right_jacobian(const RotationAngle<F, S>&) {
  return detail::so2_unit_jacobian<F, S>();
}
/// The left Jacobian of SO(2), 1 as the right one.
template <class F, class S>
Jacobian<RotationAngle<F, S>, RotationAngle<F, S>> left_jacobian(const RotationAngle<F, S>&) {
  return detail::so2_unit_jacobian<F, S>();
}
/// J_r(a)^-1 = 1.
template <class F, class S>
Jacobian<RotationAngle<F, S>, RotationAngle<F, S>> right_jacobian_inverse(const RotationAngle<F, S>&) {
  return detail::so2_unit_jacobian<F, S>();
}
/// J_l(a)^-1 = 1.
template <class F, class S>
Jacobian<RotationAngle<F, S>, RotationAngle<F, S>> left_jacobian_inverse(const RotationAngle<F, S>&) {
  return detail::so2_unit_jacobian<F, S>();
}

/// d (R p) / d R for p a Point2<B> or Vector2<B> and R : Rotation2<A, B>: R (-p_y, p_x)^T,
/// the derivative of R exp(a) p at a = 0 (columns a RotationAngle<B>, right) or of exp(a) R p
/// (columns a RotationAngle<A>, left: (-q_y, q_x)^T with q = R p, the same numbers since
/// rotations of the plane commute).
template <class Side = Right, class A, class B, class S, class P>
auto J_act_x(const Rotation2<A, B, S>& r, const P& p) {
  detail::check_side<Side>();
  static_assert(detail::map_must_accept<B, typename P::frame>::value);
  using Out = detail::acted2_t<A, P>;
  using F = std::conditional_t<std::is_same_v<Side, Right>, B, A>;
  Eigen::Matrix<S, 2, 1> m;
  if constexpr (std::is_same_v<Side, Right>) {
    m = r.matrix() * Eigen::Matrix<S, 2, 1>(-p.y(), p.x());
  } else {
    const Eigen::Matrix<S, 2, 1> q = r.matrix() * p.eigen();
    m = Eigen::Matrix<S, 2, 1>(-q.y(), q.x());
  }
  return Jacobian<Out, RotationAngle<F, S>>(m);
}
/// d (R p) / d p = R, for p a Point2<B> or Vector2<B>.
template <class A, class B, class S, class P>
Jacobian<detail::acted2_t<A, P>, P> J_act_p(const Rotation2<A, B, S>& r, const P& p) {
  static_assert(detail::map_must_accept<B, typename P::frame>::value);
  static_cast<void>(p);
  return Jacobian<detail::acted2_t<A, P>, P>(r.matrix());
}

}  // namespace rtf
