// rtf/tree/detail/topology.hpp: the shape of a FrameTree, worked out by the compiler from its
// list of edges: the frames, each frame's parent and edge, the root, the nearest common
// ancestor of two frames. Everything here is a constant expression over indices; the
// diagnostics name frames by their types, as the rest of rtf's frame checks do.
#pragma once

#include <array>
#include <cstddef>
#include <tuple>
#include <type_traits>

namespace rtf::detail {

/// The frames of a tree, in the order a diagnostic lists them (parents of the edges in
/// declaration order, then the children not listed yet).
template <class... Frames>
struct frame_list {};

inline constexpr std::size_t no_index = static_cast<std::size_t>(-1);

/// Position of T among Ts, or no_index.
template <class T, class... Ts>
constexpr std::size_t index_of() noexcept {
  constexpr bool same[] = {std::is_same_v<T, Ts>..., false};
  for (std::size_t i = 0; i < sizeof...(Ts); ++i) {
    if (same[i]) return i;
  }
  return no_index;
}

/// frame_list of Ts with repeats removed, first appearance kept.
template <class List, class... Ts>
struct unique_frames {
  using type = List;
};
template <class... Kept, class T, class... Ts>
struct unique_frames<frame_list<Kept...>, T, Ts...> {
  using type = typename unique_frames<
      std::conditional_t<(std::is_same_v<T, Kept> || ...), frame_list<Kept...>, frame_list<Kept..., T>>, Ts...>::type;
};

/// The I-th type of a frame_list, or void past its end (so that a diagnostic can be named
/// before it is known to fire).
template <std::size_t I, class List>
struct frame_at {
  using type = void;
};
template <std::size_t I, class... Frames>
struct frame_at<I, frame_list<Frames...>> {
  using type = typename std::conditional_t<(I < sizeof...(Frames)), std::tuple_element<I, std::tuple<Frames..., void>>,
                                           std::enable_if<true, void>>::type;
};
template <std::size_t I, class List>
using frame_at_t = typename frame_at<I, List>::type;

/// The parent and child frame indices of each edge (into `Frames`), and what follows from
/// them. Valid as a tree when `problem() == tree_problem::none`.
enum class tree_problem { none, self_edge, duplicate_edge, edge_both_ways, two_parents, cycle, two_roots };

template <std::size_t FrameCount, std::size_t EdgeCount>
struct tree_shape {
  std::array<std::size_t, EdgeCount> parent{};
  std::array<std::size_t, EdgeCount> child{};

  /// The first defect found, and the edges or frames it concerns (indices of edges for the
  /// edge defects, of frames for cycle and two_roots).
  struct finding {
    tree_problem problem = tree_problem::none;
    std::size_t first = no_index;
    std::size_t second = no_index;
  };

  constexpr finding diagnose() const noexcept {
    for (std::size_t e = 0; e < EdgeCount; ++e) {
      if (parent[e] == child[e]) return {tree_problem::self_edge, e, e};
    }
    for (std::size_t e = 0; e < EdgeCount; ++e) {
      for (std::size_t f = 0; f < e; ++f) {
        if (parent[e] == parent[f] && child[e] == child[f]) return {tree_problem::duplicate_edge, f, e};
      }
    }
    for (std::size_t e = 0; e < EdgeCount; ++e) {
      for (std::size_t f = 0; f < e; ++f) {
        if (parent[e] == child[f] && child[e] == parent[f]) return {tree_problem::edge_both_ways, f, e};
      }
    }
    for (std::size_t e = 0; e < EdgeCount; ++e) {
      for (std::size_t f = 0; f < e; ++f) {
        if (child[e] == child[f]) return {tree_problem::two_parents, f, e};
      }
    }
    // Every frame now has at most one parent, so walking up from a frame either reaches a
    // root within FrameCount steps or goes round a cycle; after FrameCount steps it is on it.
    const auto parents = parent_of_frames();
    for (std::size_t start = 0; start < FrameCount; ++start) {
      std::size_t f = start;
      for (std::size_t step = 0; step < FrameCount && f != no_index; ++step) f = parents[f];
      if (f != no_index) return {tree_problem::cycle, f, parents[f]};
    }
    std::size_t first_root = no_index;
    for (std::size_t f = 0; f < FrameCount; ++f) {
      if (parents[f] != no_index) continue;
      if (first_root != no_index) return {tree_problem::two_roots, first_root, f};
      first_root = f;
    }
    return {};
  }

  /// Each frame's parent, no_index for the root.
  constexpr std::array<std::size_t, FrameCount> parent_of_frames() const noexcept {
    std::array<std::size_t, FrameCount> p{};
    for (std::size_t f = 0; f < FrameCount; ++f) p[f] = no_index;
    for (std::size_t e = 0; e < EdgeCount; ++e) p[child[e]] = parent[e];
    return p;
  }

  /// Each frame's edge to its parent (the edge whose child it is), no_index for the root.
  constexpr std::array<std::size_t, FrameCount> edge_of_frames() const noexcept {
    std::array<std::size_t, FrameCount> edge{};
    for (std::size_t f = 0; f < FrameCount; ++f) edge[f] = no_index;
    for (std::size_t e = 0; e < EdgeCount; ++e) edge[child[e]] = e;
    return edge;
  }

  /// The root: the one frame without a parent (of a valid tree).
  constexpr std::size_t root() const noexcept {
    const auto parents = parent_of_frames();
    for (std::size_t f = 0; f < FrameCount; ++f) {
      if (parents[f] == no_index) return f;
    }
    return no_index;
  }

  /// Number of edges from the root to f (of a valid tree).
  constexpr std::size_t depth(std::size_t f) const noexcept {
    const auto parents = parent_of_frames();
    std::size_t d = 0;
    for (; parents[f] != no_index; f = parents[f]) ++d;
    return d;
  }

  /// The nearest common ancestor of frames a and b (of a valid tree): the first frame on
  /// both paths to the root.
  constexpr std::size_t common_ancestor(std::size_t a, std::size_t b) const noexcept {
    const auto parents = parent_of_frames();
    std::size_t da = depth(a), db = depth(b);
    for (; da > db; --da) a = parents[a];
    for (; db > da; --db) b = parents[b];
    while (a != b) {
      a = parents[a];
      b = parents[b];
    }
    return a;
  }

  /// The top of each frame's static run: walking up from f while the edge into the frame is
  /// static (not dynamic[e]), the frame where the walk stops (f itself when its own edge is
  /// dynamic, the root in a tree of static edges). At most FrameCount steps, so that a cycle
  /// is left to its diagnostic.
  constexpr std::array<std::size_t, FrameCount> run_tops(const std::array<bool, EdgeCount>& dynamic) const noexcept {
    const auto parents = parent_of_frames();
    const auto edge = edge_of_frames();
    std::array<std::size_t, FrameCount> top{};
    for (std::size_t f = 0; f < FrameCount; ++f) {
      std::size_t g = f;
      for (std::size_t step = 0; step < FrameCount && parents[g] != no_index && !dynamic[edge[g]]; ++step) {
        g = parents[g];
      }
      top[f] = g;
    }
    return top;
  }

  /// Whether the walk up from d to the top of its static run (top) passes frame c (d included,
  /// the top not).
  constexpr bool run_passes(std::size_t d, std::size_t c, std::size_t top) const noexcept {
    const auto parents = parent_of_frames();
    for (std::size_t step = 0; step < FrameCount && d != top && d != no_index; ++step, d = parents[d]) {
      if (d == c) return true;
    }
    return false;
  }

  /// Every frame once, each after its parent (frames on a cycle, of an invalid tree, last).
  constexpr std::array<std::size_t, FrameCount> parents_first() const noexcept {
    const auto parents = parent_of_frames();
    std::array<std::size_t, FrameCount> order{};
    std::array<bool, FrameCount> placed{};
    std::size_t n = 0;
    for (std::size_t round = 0; round < FrameCount; ++round) {
      for (std::size_t f = 0; f < FrameCount; ++f) {
        if (!placed[f] && (parents[f] == no_index || placed[parents[f]])) {
          placed[f] = true;
          order[n++] = f;
        }
      }
    }
    for (std::size_t f = 0; f < FrameCount; ++f) {
      if (!placed[f]) order[n++] = f;
    }
    return order;
  }

  /// Whether an edge joins a and b, either way.
  constexpr bool joined(std::size_t a, std::size_t b) const noexcept {
    for (std::size_t e = 0; e < EdgeCount; ++e) {
      if ((parent[e] == a && child[e] == b) || (parent[e] == b && child[e] == a)) return true;
    }
    return false;
  }
};

/// Everything the compiler knows of a FrameTree<Edges...> before it holds a transform: its
/// frames, their indices, the shape of the edges between them and its first defect.
template <class... Edges>
struct tree_topology {
  using frames = typename unique_frames<frame_list<>, typename Edges::parent..., typename Edges::child...>::type;

 private:
  template <class List>
  struct indexer;
  template <class... Frames>
  struct indexer<frame_list<Frames...>> {
    static constexpr std::size_t count = sizeof...(Frames);
    template <class F>
    static constexpr std::size_t index = index_of<F, Frames...>();
  };

 public:
  static constexpr std::size_t frame_count = indexer<frames>::count;
  template <class F>
  static constexpr std::size_t index = indexer<frames>::template index<F>;
  template <class F>
  static constexpr bool contains = index<F> != no_index;

  using shape_type = tree_shape<frame_count, sizeof...(Edges)>;
  static constexpr shape_type shape{{index<typename Edges::parent>...}, {index<typename Edges::child>...}};
  static constexpr typename shape_type::finding finding = shape.diagnose();
  static constexpr auto parents = shape.parent_of_frames();
  static constexpr auto edge_of = shape.edge_of_frames();
  /// Each frame's static run top (tree_shape::run_tops), and the frames parents first.
  static constexpr auto run_top = shape.run_tops({Edges::is_dynamic...});
  static constexpr auto parents_first = shape.parents_first();
  /// Whether frame f keeps its pose in its run's top: two or more static edges below it.
  static constexpr bool precomposed(std::size_t f) noexcept { return run_top[f] != f && run_top[f] != parents[f]; }

  using root = frame_at_t<shape.root(), frames>;
  template <class F>
  using parent_of = frame_at_t<(contains<F> ? parents[index<F>] : no_index), frames>;
};

// The diagnostics of a tree's declaration. Each is a class template whose arguments are the
// frames involved, so that the compiler's "in instantiation of" line names them; `Ok` is
// false only for the one defect that fires, the first one diagnose() finds.

template <bool Ok, class Frame>
struct edge_must_join_two_frames {
  static_assert(Ok,
                "rtf: FrameTree: an edge joins a frame to itself (Edge<F, F>); the transform of a frame "
                "to itself is the identity, which get<F, F>() gives without an edge");
  static constexpr bool value = Ok;
};

template <bool Ok, class Parent, class Child>
struct edge_must_be_declared_once {
  static_assert(Ok,
                "rtf: FrameTree: the same edge Edge<Parent, Child> is declared twice; declare each "
                "edge once");
  static constexpr bool value = Ok;
};

template <bool Ok, class Parent, class Child>
struct edge_must_have_one_direction {
  static_assert(Ok,
                "rtf: FrameTree: Edge<Parent, Child> and Edge<Child, Parent> are both declared, a "
                "cycle of two frames; one edge holds the transform both ways (get<Child, Parent>() "
                "inverts it)");
  static constexpr bool value = Ok;
};

template <bool Ok, class Child, class FirstParent, class SecondParent>
struct frame_must_have_one_parent {
  static_assert(Ok,
                "rtf: FrameTree: a frame has two parents (the first template argument is the frame, "
                "then its two parents); in a tree every frame but the root has exactly one parent");
  static constexpr bool value = Ok;
};

template <bool Ok, class Frame, class Parent>
struct edges_must_not_form_a_cycle {
  static_assert(Ok,
                "rtf: FrameTree: the edges form a cycle (the template arguments are a frame on it and "
                "its parent); a tree has no cycle, so that the path between two frames is unique");
  static constexpr bool value = Ok;
};

template <bool Ok, class FirstRoot, class SecondRoot>
struct tree_must_have_one_root {
  static_assert(Ok,
                "rtf: FrameTree: the edges form two trees, not one (the template arguments are their "
                "roots, frames without a parent); add the edge that joins them");
  static constexpr bool value = Ok;
};

/// A frame named in get<>() or set<>() must be one of the tree's.
template <class Frame, class TreeFrames, bool InTree>
struct frame_must_be_in_tree {
  static_assert(InTree,
                "rtf: FrameTree: frame not in this tree (the first template argument is the frame "
                "asked for, the frame_list after it holds the tree's frames)");
  static constexpr bool value = InTree;
};

/// set() updates one edge: its frames must be joined by an edge, either way.
template <class A, class B, bool Joined>
struct frames_must_be_joined_by_an_edge {
  static_assert(Joined,
                "rtf: FrameTree: no edge joins these two frames; set() updates one edge, given "
                "Transform<Parent, Child> or Transform<Child, Parent> of an Edge<Parent, Child>");
  static constexpr bool value = Joined;
};

}  // namespace rtf::detail
