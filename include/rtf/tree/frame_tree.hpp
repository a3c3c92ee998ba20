// rtf/tree/frame_tree.hpp: FrameTree, a tree of frames declared as types (world, base, links,
// sensors), one rigid transform per edge, and the transform between any two of its frames
// composed along the path the compiler finds.
//
//   using Rig = rtf::FrameTree<rtf::Edge<World, Base>, rtf::Edge<Base, Arm>, rtf::Edge<Base, Camera>>;
//   Rig rig;                                  // every edge the identity
//   rig.set(T_base_camera);                   // Transform<Base, Camera>: the edge Base -> Camera
//   rig.set(T_arm_base);                      // Transform<Arm, Base>: the same edge's inverse is stored
//   rtf::Transform<Camera, Arm> T = rig.get<Camera, Arm>();
//
// The path from one frame to another runs up to their nearest common ancestor and down
// again; it is resolved when get<To, From>() is compiled, so a lookup is the compositions of
// its edges and nothing else: no strings, no search, no allocation. A declaration that is not
// one tree (a cycle, a frame with two parents, a repeated edge, two separate trees) and a
// frame that is not in the tree are compile errors naming the frames.
#pragma once

#include <cstddef>
#include <tuple>
#include <type_traits>

#include "rtf/frame.hpp"
#include "rtf/transform.hpp"
#include "rtf/tree/detail/topology.hpp"

namespace rtf {

/// An edge of a FrameTree, from Parent to Child: it holds Transform<Parent, Child, Scalar>,
/// the pose of Child in Parent (p_Parent = R p_Child + d).
template <class Parent, class Child, class Scalar = double>
struct Edge {
  using parent = Parent;
  using child = Child;
  using scalar_type = Scalar;
  using transform_type = Transform<Parent, Child, Scalar>;
};

namespace detail {
template <class E>
struct is_edge : std::false_type {};
template <class Parent, class Child, class Scalar>
struct is_edge<Edge<Parent, Child, Scalar>> : std::true_type {};
}  // namespace detail

/// A tree of frames with one Transform<Parent, Child> per Edge<Parent, Child>, each the
/// identity until set. FrameTree is a value, like the transforms it holds: copyable, no
/// heap, sizeof the sum of its edges'. Concurrent get() calls are safe; a set() concurrent
/// with any other call on the same tree is a data race, as for any object.
template <class... Edges>
class FrameTree {
  static_assert(sizeof...(Edges) > 0, "rtf: FrameTree: declare at least one Edge<Parent, Child>");
  static_assert((detail::is_edge<Edges>::value && ...),
                "rtf: FrameTree: every template argument is an rtf::Edge<Parent, Child>");

 public:
  using scalar_type = typename std::tuple_element_t<0, std::tuple<Edges...>>::scalar_type;
  static_assert((std::is_same_v<typename Edges::scalar_type, scalar_type> && ...),
                "rtf: scalar mismatch: every edge of a FrameTree has the same scalar type");

  /// The tree's frames: parents in declaration order, then the remaining children.
  using frames = typename detail::tree_topology<Edges...>::frames;
  static constexpr std::size_t frame_count = detail::tree_topology<Edges...>::frame_count;
  static constexpr std::size_t edge_count = sizeof...(Edges);

 private:
  using topology = detail::tree_topology<Edges...>;
  static constexpr auto shape = topology::shape;
  static constexpr auto finding = topology::finding;
  static constexpr detail::tree_problem problem = finding.problem;
  template <std::size_t E>
  using edge_at = std::tuple_element_t<(E < edge_count ? E : 0), std::tuple<Edges...>>;
  template <std::size_t F>
  using frame_at = detail::frame_at_t<F, frames>;
  template <class F>
  static constexpr std::size_t index = topology::template index<F>;

  // Exactly one of these fires for an invalid declaration: the first defect found. (Named as
  // types, not as values, so that the failed assertion is the only error.)
  using self_edge_check = decltype(detail::edge_must_join_two_frames<problem != detail::tree_problem::self_edge,
                                                                     typename edge_at<finding.first>::parent>{});
  using duplicate_check = decltype(detail::edge_must_be_declared_once<problem != detail::tree_problem::duplicate_edge,
                                                                      typename edge_at<finding.second>::parent,
                                                                      typename edge_at<finding.second>::child>{});
  using both_ways_check = decltype(detail::edge_must_have_one_direction<problem != detail::tree_problem::edge_both_ways,
                                                                        typename edge_at<finding.first>::parent,
                                                                        typename edge_at<finding.first>::child>{});
  using parents_check = decltype(detail::frame_must_have_one_parent<
                                 problem != detail::tree_problem::two_parents, typename edge_at<finding.second>::child,
                                 typename edge_at<finding.first>::parent, typename edge_at<finding.second>::parent>{});
  using cycle_check =
      decltype(detail::edges_must_not_form_a_cycle<problem != detail::tree_problem::cycle, frame_at<finding.first>,
                                                   frame_at<finding.second>>{});
  using roots_check = decltype(detail::tree_must_have_one_root<problem != detail::tree_problem::two_roots,
                                                               frame_at<finding.first>, frame_at<finding.second>>{});

  static constexpr auto parents = topology::parents;
  static constexpr auto edge_of = topology::edge_of;

 public:
  /// The frame without a parent.
  using root = typename topology::root;

  /// Whether F is one of the tree's frames.
  template <class F>
  static constexpr bool contains = topology::template contains<F>;

  /// The parent of frame F (F must be in the tree and not its root).
  template <class F>
  using parent_of = typename topology::template parent_of<F>;

  /// Every edge the identity.
  FrameTree() = default;

  /// Sets the edge between A and B: an Edge<A, B> holds t, an Edge<B, A> holds t.inverse().
  /// The type of t says which way it maps, so either is unambiguous; give the transform in
  /// the direction you have it. With explicit frames, set<A, B>(t) takes exactly a
  /// Transform<A, B> (a transform of other frames does not convert).
  template <class A, class B>
  void set(const Transform<A, B, scalar_type>& t) noexcept {
    report_unknown<A, B>();
    if constexpr (contains<A> && contains<B>) {
      constexpr std::size_t a = index<A>, b = index<B>;
      (void)detail::frames_must_be_joined_by_an_edge<A, B, shape.joined(a, b)>{};
      if constexpr (shape.joined(a, b)) {
        if constexpr (parents[b] == a) {
          std::get<edge_of[b]>(edges_) = t;
        } else {
          std::get<edge_of[a]>(edges_) = t.inverse();
        }
      }
    }
  }

  /// Transform<To, From>: maps coordinates in From to coordinates in To, the composition of
  /// the edges on the path From -> nearest common ancestor -> To (the identity for To = From).
  template <class To, class From>
  Transform<To, From, scalar_type> get() const noexcept {
    report_unknown<To, From>();
    if constexpr (contains<To> && contains<From>) {
      constexpr std::size_t to = index<To>, from = index<From>;
      constexpr std::size_t ancestor = shape.common_ancestor(to, from);
      if constexpr (to == from) {
        return Transform<To, From, scalar_type>();
      } else if constexpr (ancestor == to) {
        return down<to, from>();
      } else if constexpr (ancestor == from) {
        return down<from, to>().inverse();
      } else {
        return down<ancestor, to>().inverse() * down<ancestor, from>();
      }
    } else {
      return Transform<To, From, scalar_type>();
    }
  }

 private:
  /// Reports a frame of A, B that is not in the tree (the callers branch on contains, not on
  /// these diagnostics, so that a missing frame is one error with every compiler).
  template <class A, class B>
  static constexpr void report_unknown() noexcept {
    (void)detail::frame_must_be_in_tree<A, frames, contains<A>>{};
    (void)detail::frame_must_be_in_tree<B, frames, contains<B>>{};
  }

  /// Transform<frame Ancestor, frame F> along the edges from the ancestor down to F.
  template <std::size_t Ancestor, std::size_t F>
  Transform<frame_at<Ancestor>, frame_at<F>, scalar_type> down() const noexcept {
    constexpr std::size_t parent = parents[F];
    const auto& edge = std::get<edge_of[F]>(edges_);
    if constexpr (parent == Ancestor) {
      return edge;
    } else {
      return down<Ancestor, parent>() * edge;
    }
  }

  std::tuple<typename Edges::transform_type...> edges_;
};

}  // namespace rtf
