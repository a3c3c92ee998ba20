// rtf/compose.hpp: compose<World, Body>(current(...), fixed(...), ...), a textbook sequence
// of motions about current and fixed axes, transcribed in the order it is performed.
#pragma once

#include <tuple>
#include <type_traits>

#include "rtf/frame.hpp"
#include "rtf/rotation.hpp"
#include "rtf/transform.hpp"

namespace rtf {

/// A motion performed about the current (body) axes; see compose().
template <class Motion>
struct CurrentFrameMotion {
  Motion motion;
};
/// A motion performed about the fixed (world) axes; see compose().
template <class Motion>
struct FixedFrameMotion {
  Motion motion;
};

namespace detail {

template <class T>
struct motion_traits {
  static constexpr bool is_motion = false;
};
template <class F, class S>
struct motion_traits<Rotation<F, F, S>> {
  static constexpr bool is_motion = true;
  static constexpr bool is_transform = false;
  using frame = F;
  using scalar_type = S;
  template <class NewF>
  static Rotation<NewF, NewF, S> retag(const Rotation<F, F, S>& m) {
    return m.template relabel<NewF, NewF>();
  }
};
template <class F, class S>
struct motion_traits<Transform<F, F, S>> {
  static constexpr bool is_motion = true;
  static constexpr bool is_transform = true;
  using frame = F;
  using scalar_type = S;
  template <class NewF>
  static Transform<NewF, NewF, S> retag(const Transform<F, F, S>& m) {
    return m.template relabel<NewF, NewF>();
  }
};

template <class Motion>
constexpr void check_is_motion() {
  static_assert(motion_traits<Motion>::is_motion,
                "rtf: current() and fixed() take a motion, a Rotation<F, F> or Transform<F, F> "
                "(rot_x, rot, trans, ...), not a transform between two different frames");
}

// The motion inside a compose() step, whether wrapped or not.
template <class Step>
struct step_traits {
  using motion = Step;
};
template <class M>
struct step_traits<CurrentFrameMotion<M>> {
  using motion = M;
};
template <class M>
struct step_traits<FixedFrameMotion<M>> {
  using motion = M;
};
template <class Step>
using step_motion_t = typename step_traits<Step>::motion;

template <class Wanted, class Given>
struct step_frame_must_be {
  static_assert(same_frame<Given, DefaultFrame> || same_frame<Given, Wanted>,
                "rtf: frame mismatch: a compose() step carries a frame other than compose's; "
                "current() steps must be in the default frame or in Body, fixed() steps in "
                "the default frame or in World");
  static constexpr bool value = same_frame<Given, DefaultFrame> || same_frame<Given, Wanted>;
};

template <class World, class Body, class Result, class M>
Result apply_step(const Result& pose, const CurrentFrameMotion<M>& step) {
  // About the current frame: post-multiply (R_2^0 = R_1^0 R_2^1, Spong et al., 2.4.1).
  static_assert(step_frame_must_be<Body, typename motion_traits<M>::frame>::value);
  return pose * motion_traits<M>::template retag<Body>(step.motion);
}

template <class World, class Body, class Result, class M>
Result apply_step(const Result& pose, const FixedFrameMotion<M>& step) {
  // About the fixed frame: pre-multiply (R_2^0 = R R_1^0, Spong et al., 2.4.2).
  static_assert(step_frame_must_be<World, typename motion_traits<M>::frame>::value);
  return motion_traits<M>::template retag<World>(step.motion) * pose;
}

template <class World, class Body, class Result, class M>
Result apply_step(const Result& pose, const M& motion) {
  // Unwrapped: the motion's own frame decides the side, as it does for operator*.
  check_is_motion<M>();
  using F = typename motion_traits<M>::frame;
  static_assert(!same_frame<World, Body>,
                "rtf: compose<F, F> cannot tell current from fixed axes; wrap each step in "
                "current() or fixed()");
  static_assert(same_frame<F, Body> || same_frame<F, World>,
                "rtf: frame mismatch: an unwrapped compose() step must be a motion in World "
                "(fixed axes) or in Body (current axes); wrap default-frame motions in "
                "current() or fixed()");
  if constexpr (same_frame<F, Body>) {
    return pose * motion;
  } else {
    return motion * pose;
  }
}

}  // namespace detail

/// Marks a motion as performed about the current (body) axes: compose() post-multiplies it.
template <class Motion>
CurrentFrameMotion<Motion> current(const Motion& motion) {
  detail::check_is_motion<Motion>();
  return {motion};
}

/// Marks a motion as performed about the fixed (world) axes: compose() pre-multiplies it.
template <class Motion>
FixedFrameMotion<Motion> fixed(const Motion& motion) {
  detail::check_is_motion<Motion>();
  return {motion};
}

/// The pose of Body in World after a sequence of motions, starting from coincident
/// frames and applied in the order given: each current(m) is post-multiplied (a motion
/// about Body's current axes, retagged Transform<Body, Body>), each fixed(m) is
/// pre-multiplied (about World's fixed axes, retagged Transform<World, World>). This is
/// the composition law of Spong, Hutchinson & Vidyasagar, Robot Modeling and Control, 2.4.
/// Unwrapped steps already tagged <Body, Body> or <World, World> go to their side.
///
/// The result is a Rotation<World, Body> when every step is a rotation, else a
/// Transform<World, Body>. All steps must share one scalar type.
///
///     // Spong et al.'s five-step example (2.4), R = Rx(d) Rz(a) Rx(t) Rz(p) Ry(b):
///     auto r = compose<World, Body>(current(rot_x(t)), current(rot_z(p)), fixed(rot_z(a)),
///                                   current(rot_y(b)), fixed(rot_x(d)));
template <class World, class Body, class... Steps>
auto compose(const Steps&... steps) {
  static_assert(sizeof...(Steps) > 0, "rtf: compose() needs at least one motion");
  (detail::check_is_motion<detail::step_motion_t<Steps>>(), ...);
  using first_motion = detail::step_motion_t<std::tuple_element_t<0, std::tuple<Steps...>>>;
  using Scalar = typename detail::motion_traits<first_motion>::scalar_type;
  static_assert(
      (detail::scalars_must_match<Scalar,
                                  typename detail::motion_traits<detail::step_motion_t<Steps>>::scalar_type>::value &&
       ...));
  constexpr bool any_transform = (detail::motion_traits<detail::step_motion_t<Steps>>::is_transform || ...);
  using Result = std::conditional_t<any_transform, Transform<World, Body, Scalar>, Rotation<World, Body, Scalar>>;
  Result pose = Result::identity();
  ((pose = detail::apply_step<World, Body, Result>(pose, steps)), ...);
  return pose;
}

}  // namespace rtf
