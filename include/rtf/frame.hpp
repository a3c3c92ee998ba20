// rtf/frame.hpp: frame tags, RTF_FRAME, frame_name, and the frame-mismatch diagnostics.
#pragma once

#include <cstddef>
#include <string_view>
#include <type_traits>

namespace rtf {

/// The tag carried by a basic motion written without a frame (`rot_x(a)`) and by the
/// frame-free aliases (`Rotation3d`, `Transform3f`, ...). `current()` and `fixed()`
/// retag it; it never chains with a named frame by accident, because it is a frame of
/// its own.
struct DefaultFrame {
  static constexpr std::string_view rtf_frame_name() noexcept { return "DefaultFrame"; }
};

namespace detail {

template <class F, class = void>
struct has_rtf_frame_name : std::false_type {};
template <class F>
struct has_rtf_frame_name<F, std::void_t<decltype(F::rtf_frame_name())>> : std::true_type {};

// The type's name as the compiler spells it in __PRETTY_FUNCTION__ / __FUNCSIG__,
// e.g. "void f() [with F = ns::World]" -> "ns::World".
template <class F>
constexpr std::string_view type_name() noexcept {
#if defined(__clang__) || defined(__GNUC__)
  constexpr std::string_view function = __PRETTY_FUNCTION__;
  constexpr std::string_view open = "F = ";
  constexpr std::size_t begin = function.find(open) + open.size();
  constexpr std::size_t end = function.find_first_of(";]", begin);
  return function.substr(begin, end - begin);
#elif defined(_MSC_VER)
  constexpr std::string_view function = __FUNCSIG__;
  constexpr std::string_view open = "type_name<";
  std::size_t begin = function.find(open) + open.size();
  for (std::string_view prefix : {"struct ", "class ", "enum "}) {
    if (function.substr(begin, prefix.size()) == prefix) begin += prefix.size();
  }
  const std::size_t end = function.rfind(">(");
  return function.substr(begin, end - begin);
#else
  return "frame";
#endif
}

}  // namespace detail

/// The printable name of frame F: the name given to RTF_FRAME, else the type's name as
/// the compiler spells it (namespace-qualified, e.g. "robot::Base").
template <class F>
constexpr std::string_view frame_name() noexcept {
  if constexpr (detail::has_rtf_frame_name<F>::value) {
    return F::rtf_frame_name();
  } else {
    return detail::type_name<F>();
  }
}

namespace detail {

template <class A, class B>
inline constexpr bool same_frame = std::is_same_v<A, B>;

// Diagnostics. Each check is a class template whose arguments are the frames involved,
// so the compiler's "in instantiation of" line names them, and whose static_assert text
// names the rule. Exactly one assertion fires per mistake, the most specific one.

/// What went wrong in `left * right`, left : X<LeftTo, LeftFrom>, right : Y<RightTo, RightFrom>.
/// Exactly one of the flags is true.
template <class LeftTo, class LeftFrom, class RightTo, class RightFrom>
struct chain_diagnosis {
  static constexpr bool chains = same_frame<LeftFrom, RightTo>;
  // A motion about the fixed frame F is X<F, F>; it chains only on the left of a pose
  // X<F, Body>. A motion about the current frame Body is X<Body, Body>; only on the right.
  static constexpr bool fixed_motion_on_right =
      !chains && same_frame<RightTo, RightFrom> && same_frame<RightTo, LeftTo>;
  static constexpr bool current_motion_on_left =
      !chains && !fixed_motion_on_right && same_frame<LeftTo, LeftFrom> && same_frame<LeftFrom, RightFrom>;
  static constexpr bool shape_known = fixed_motion_on_right || current_motion_on_left;
  // b * a would chain: b's From frame is a's To frame.
  static constexpr bool reversed = !chains && !shape_known && same_frame<RightFrom, LeftTo>;
  // a and b map the same two frames: both relative transforms chain, to different frames.
  static constexpr bool same_frames =
      !chains && !shape_known && !reversed && same_frame<LeftFrom, RightFrom> && same_frame<LeftTo, RightTo>;
  static constexpr bool share_from =
      !chains && !shape_known && !reversed && !same_frames && same_frame<LeftFrom, RightFrom>;
  static constexpr bool share_to =
      !chains && !shape_known && !reversed && !same_frames && !share_from && same_frame<LeftTo, RightTo>;
  static constexpr bool unrelated = !chains && !shape_known && !reversed && !same_frames && !share_from && !share_to;
};

/// Two operands of different dimension (2-D with 3-D) never mix. `Dependent` only defers
/// the check to instantiation where the dimensions are fixed numbers.
template <int LeftDim, int RightDim, class Dependent = void>
struct dimensions_must_match {
  static_assert(LeftDim == RightDim,
                "rtf: dimension mismatch: 2-D and 3-D points, vectors and maps never mix; "
                "embed or project explicitly");
  static constexpr bool value = LeftDim == RightDim;
};

/// The check behind every `left * right` of frame-tagged maps.
template <class LeftTo, class LeftFrom, class RightTo, class RightFrom>
struct frames_must_chain {
  using diagnosis = chain_diagnosis<LeftTo, LeftFrom, RightTo, RightFrom>;
  static_assert(!diagnosis::fixed_motion_on_right,
                "rtf: frame mismatch: the right operand is a motion about the fixed frame "
                "(X<F, F> with F the left operand's To frame, such as exp of a tangent of F); a "
                "fixed-frame motion is pre-multiplied: write motion * pose, not pose * motion");
  static_assert(!diagnosis::current_motion_on_left,
                "rtf: frame mismatch: the left operand is a motion about the current frame "
                "(X<F, F> with F the right operand's From frame, such as exp of a tangent of F); a "
                "current-frame motion is post-multiplied: write pose * motion, not motion * pose");
  static_assert(!diagnosis::reversed,
                "rtf: frame mismatch: the operands chain the other way round; "
                "did you mean b * a?");
  static_assert(!diagnosis::same_frames,
                "rtf: frame mismatch: a and b map the same two frames, X<A, B> * X<A, B>; the "
                "transform between them is a.inverse() * b (an X<B, B>, in B) or a * b.inverse() "
                "(an X<A, A>, in A)");
  static_assert(!diagnosis::share_from,
                "rtf: frame mismatch: a * b needs a's From frame to equal b's To frame, but "
                "a and b share their From frame; did you mean a * b.inverse()?");
  static_assert(!diagnosis::share_to,
                "rtf: frame mismatch: a * b needs a's From frame to equal b's To frame, but "
                "a and b share their To frame; did you mean a.inverse() * b?");
  static_assert(!diagnosis::unrelated,
                "rtf: frame mismatch: a * b needs a's From frame to equal b's To frame "
                "(X<A, B> * Y<B, C> -> Z<A, C>)");
  static constexpr bool value = diagnosis::chains;
};

/// The checks behind `x *= y`: x * y must chain (the rules and messages of operator*), and
/// its result must have x's type, which holds exactly when y is a motion of x's From frame.
template <class To, class From, class RightTo, class RightFrom>
struct compound_must_keep_frames {
  static constexpr bool chains = frames_must_chain<To, From, RightTo, RightFrom>::value;
  static_assert(!chains || same_frame<RightFrom, From>,
                "rtf: frame mismatch: x *= y keeps x's frames, so y must be a motion of x's From "
                "frame (X<From, From>); x * y is a map to another frame: give it a new variable");
  static constexpr bool value = chains && same_frame<RightFrom, From>;
};

/// `map * x` where map : X<To, From> is applied to a point, vector or batch in frame F.
template <class From, class F>
struct map_must_accept {
  static_assert(same_frame<From, F>,
                "rtf: frame mismatch: X<To, From> applies only to points and vectors in its "
                "From frame; express the argument in From first (or use the inverse)");
  static constexpr bool value = same_frame<From, F>;
};

/// Two points or vectors combined by + or - (or dot, cross) must share their frame.
template <class Left, class Right>
struct frames_must_match {
  static_assert(same_frame<Left, Right>,
                "rtf: frame mismatch: points and vectors of different frames never mix; "
                "transform one into the other's frame first");
  static constexpr bool value = same_frame<Left, Right>;
};

/// Converting or assigning between types whose frames differ.
template <class To, class From, class OtherTo, class OtherFrom>
struct frames_must_be_equal {
  static constexpr bool equal = same_frame<To, OtherTo> && same_frame<From, OtherFrom>;
  static constexpr bool swapped = !equal && same_frame<To, OtherFrom> && same_frame<From, OtherTo>;
  static_assert(!swapped,
                "rtf: frame mismatch: the value maps the other way round (X<B, A> where X<A, B> "
                "is declared): it is the inverse of what is wanted; add .inverse() to the value, "
                "or remove the one it has");
  static constexpr bool motion_as_pose = !equal && !swapped && same_frame<OtherTo, OtherFrom> && !same_frame<To, From>;
  static_assert(!motion_as_pose,
                "rtf: frame mismatch: a motion X<F, F> (such as exp of a tangent of F) is not a pose "
                "X<A, B>: apply it to one, pose * motion (F = B, about the current axes) or motion * "
                "pose (F = A, about the fixed axes)");
  static_assert(equal || swapped || motion_as_pose,
                "rtf: frame mismatch: conversion between different frames; if the relabelling "
                "is really meant, say so with .relabel<NewTo, NewFrom>()");
  static constexpr bool value = equal;
};

/// exp of a tangent of frame F is a motion X<F, F>: the call X<To, From>::exp(tangent of F)
/// needs To = From = F.
template <class To, class From, class F>
struct exp_must_give_motion_of_its_frame {
  static constexpr bool motion = same_frame<To, From>;
  static_assert(motion,
                "rtf: frame mismatch: exp of a tangent of frame F is a motion X<F, F>, not a map "
                "between two frames; perturb a pose with it instead (pose * exp(xi_b) on the right, "
                "exp(xi_a) * pose on the left), or use from_exp_coordinates for frame-free coordinates");
  static_assert(!motion || same_frame<To, F>,
                "rtf: frame mismatch: exp of a tangent of frame F is a motion X<F, F>, and this motion "
                "is of another frame; carry the tangent into that frame with the adjoint first "
                "(T_ab * xi_b is a Twist<A>)");
  static constexpr bool value = motion && same_frame<To, F>;
};

/// A tangent perturbing X<To, From> on the right (x * exp(tau)) is of From, on the left
/// (exp(tau) * x) of To.
template <bool OnTheRight, class To, class From, class F>
struct tangent_must_perturb_its_side {
  static_assert(!OnTheRight || same_frame<From, F>,
                "rtf: frame mismatch: x * exp(tau) perturbs x : X<A, B> on the right, by a tangent of B; "
                "this tangent is of another frame (a tangent of A perturbs on the left: exp(tau) * x)");
  static_assert(OnTheRight || same_frame<To, F>,
                "rtf: frame mismatch: exp(tau) * x perturbs x : X<A, B> on the left, by a tangent of A; "
                "this tangent is of another frame (a tangent of B perturbs on the right: x * exp(tau))");
  static constexpr bool value = OnTheRight ? same_frame<From, F> : same_frame<To, F>;
};

/// log() is the tangent of a motion X<F, F>; a map between two frames has none.
template <class To, class From>
struct log_needs_a_motion {
  static_assert(same_frame<To, From>,
                "rtf: frame mismatch: log() gives the tangent of a motion X<F, F>; a pose X<A, B> "
                "between two frames has no tangent of either: use rminus(T1, T0) or lminus(T1, T0) "
                "for the difference of two poses, or to_exp_coordinates() for its frame-free "
                "coordinates");
  static constexpr bool value = same_frame<To, From>;
};

/// A tangent of frame F carried to another frame by a map X<To, From> (the adjoint) must be
/// of From.
template <class From, class F>
struct adjoint_must_accept {
  static_assert(same_frame<From, F>,
                "rtf: frame mismatch: X<To, From> * xi carries a tangent of From into To (the "
                "adjoint); this tangent is of another frame: use the inverse, or carry it into From "
                "first");
  static constexpr bool value = same_frame<From, F>;
};

/// Operands of different scalar types (float with double): rtf never converts silently.
template <class Left, class Right>
struct scalars_must_match {
  static_assert(std::is_same_v<Left, Right>,
                "rtf: scalar mismatch: both operands must have the same scalar type; "
                "convert one explicitly with .cast<Scalar>()");
  static constexpr bool value = std::is_same_v<Left, Right>;
};

/// Every product of two maps, left : X<A, B> of dimension D1 and scalar S1 and right :
/// Y<C, D> of D2 and S2: the dimensions match, the frames chain, the scalars match, each
/// with its own message.
template <class A, class B, class C, class D, class S1, class S2, int D1, int D2>
struct maps_must_compose {
  static constexpr bool value = dimensions_must_match<D1, D2, A>::value && frames_must_chain<A, B, C, D>::value &&
                                scalars_must_match<S1, S2>::value;
};

/// Every action of a map X<A, B> (dimension D1, scalar S1) on an operand in frame F
/// (dimension D2, scalar S2): the dimensions match, F is B, the scalars match.
template <class B, class F, class S1, class S2, int D1, int D2>
struct map_must_act {
  static constexpr bool value =
      dimensions_must_match<D1, D2, F>::value && map_must_accept<B, F>::value && scalars_must_match<S1, S2>::value;
};

// composable_v, from what each type declares: a map (rotation, transform, affine or projective
// map) its product family, whose members multiply each other, and an operand (point, vector,
// batch, homogeneous point, line) the families that act on it.
enum class product_family : unsigned { rigid = 1, affine = 2, projective = 4 };
constexpr unsigned families(product_family f) noexcept { return static_cast<unsigned>(f); }
template <class... F>
constexpr unsigned families(product_family f, F... rest) noexcept {
  return static_cast<unsigned>(f) | families(rest...);
}

template <class X, class Y, class = void>
struct composable_maps : std::false_type {};
template <class X, class Y>
struct composable_maps<X, Y, std::void_t<decltype(X::family), decltype(Y::family)>>
    : std::bool_constant<X::family == Y::family && same_frame<typename X::from_frame, typename Y::to_frame> &&
                         std::is_same_v<typename X::scalar_type, typename Y::scalar_type> &&
                         X::dimension == Y::dimension> {};

template <class X, class Y, class = void>
struct composable_action : std::false_type {};
template <class X, class Y>
struct composable_action<X, Y, std::void_t<decltype(X::family), decltype(Y::acted_on_by)>>
    : std::bool_constant<
          (Y::acted_on_by & families(X::family)) != 0 && same_frame<typename X::from_frame, typename Y::frame> &&
          std::is_same_v<typename X::scalar_type, typename Y::scalar_type> && X::dimension == Y::dimension> {};

}  // namespace detail

/// True exactly when `x * y` compiles for rtf maps (rotations, transforms, affine and
/// projective maps) and what they act on (points, vectors, batches, homogeneous points,
/// lines): the frames chain, the scalars and dimensions match, and rtf defines the product.
/// For generic code that must choose without tripping rtf's static_asserts.
template <class X, class Y>
inline constexpr bool composable_v = detail::composable_maps<std::decay_t<X>, std::decay_t<Y>>::value ||
                                     detail::composable_action<std::decay_t<X>, std::decay_t<Y>>::value;

}  // namespace rtf

/// RTF_FRAME(Name): declares the frame tag `struct Name` with a readable name for
/// messages and printing. Use at namespace scope: `RTF_FRAME(Lidar);`
#define RTF_FRAME(Name)                                                             \
  struct Name {                                                                     \
    static constexpr ::std::string_view rtf_frame_name() noexcept { return #Name; } \
  }

/// RTF_NAMED_FRAME(Name, "name"): the frame tag `struct Name` named "name" in messages,
/// printing and ROS frame ids: `RTF_NAMED_FRAME(BaseLink, "base_link");`
#define RTF_NAMED_FRAME(Name, text)                                                \
  struct Name {                                                                    \
    static constexpr ::std::string_view rtf_frame_name() noexcept { return text; } \
  }
