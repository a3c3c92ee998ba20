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
// its edges (those of static runs done ahead, by set) and nothing else: no strings, no search,
// no allocation. A declaration that is not
// one tree (a cycle, a frame with two parents, a repeated edge, two separate trees) and a
// frame that is not in the tree are compile errors naming the frames.
//
// An edge that moves is a DynamicEdge: it keeps a history of stamped transforms
// (rtf/tree/history.hpp), set(T, stamp) inserts, and get<To, From>(stamp) interpolates each
// dynamic edge of the path at the stamp, as tf2 does (slerp and linear translation), and
// composes a run of them as quaternions, as tf2 does.
#pragma once

#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>

#include "rtf/detail/quaternion.hpp"
#include "rtf/detail/rigid_map.hpp"
#include "rtf/error.hpp"
#include "rtf/frame.hpp"
#include "rtf/transform.hpp"
#include "rtf/tree/detail/topology.hpp"
#include "rtf/tree/history.hpp"

namespace rtf {

namespace detail {
/// What every edge declares: its frames, scalar and transform.
template <class Parent, class Child, class Scalar>
struct EdgeFrames {
  using parent = Parent;
  using child = Child;
  using scalar_type = Scalar;
  using transform_type = Transform<Parent, Child, Scalar>;
};
}  // namespace detail

/// An edge of a FrameTree, from Parent to Child: it holds Transform<Parent, Child, Scalar>,
/// the pose of Child in Parent (p_Parent = R p_Child + d).
template <class Parent, class Child, class Scalar = double>
struct Edge : detail::EdgeFrames<Parent, Child, Scalar> {
  using storage_type = Transform<Parent, Child, Scalar>;
  static constexpr bool is_dynamic = false;
};

/// An edge whose transform changes over time: it keeps the transforms set with their stamps
/// (a History: how many, how old), and a lookup at a stamp interpolates between the two
/// around it. Float or double.
template <class Parent, class Child, class Scalar = double>
struct DynamicEdge : detail::EdgeFrames<Parent, Child, Scalar> {
  using storage_type = detail::TransformHistory<Scalar>;
  static constexpr bool is_dynamic = true;
};

namespace detail {
template <class E>
struct is_edge : std::false_type {};
template <class Parent, class Child, class Scalar>
struct is_edge<Edge<Parent, Child, Scalar>> : std::true_type {};
template <class Parent, class Child, class Scalar>
struct is_edge<DynamicEdge<Parent, Child, Scalar>> : std::true_type {};

/// A static edge is set without a stamp, a dynamic one with one.
template <class Parent, class Child, bool Ok>
struct static_edge_takes_no_stamp {
  static_assert(Ok,
                "rtf: FrameTree: this edge is a static Edge<Parent, Child>: set(T) without a stamp (declare it "
                "a DynamicEdge<Parent, Child> to keep stamped transforms)");
};
template <class Parent, class Child, bool Ok>
struct dynamic_edge_needs_a_stamp {
  static_assert(Ok,
                "rtf: FrameTree: this edge is a DynamicEdge<Parent, Child>: set(T, stamp) with the "
                "transform's stamp");
};

template <class T, class Scalar>
struct is_transform_of : std::false_type {};
template <class To, class From, class Scalar>
struct is_transform_of<Transform<To, From, Scalar>, Scalar> : std::true_type {};

/// The first edge of a stamped lookup that could not give a transform, and why.
struct TreeMiss {
  bool missed = false;
  bool empty = false;
  std::string_view parent, child;
  std::int64_t oldest = 0, newest = 0;
};

/// Nanoseconds since the epoch as seconds with nine decimals.
inline std::string seconds_text(std::int64_t ns) {
  const bool negative = ns < 0;
  const std::uint64_t magnitude =
      negative ? std::uint64_t(0) - static_cast<std::uint64_t>(ns) : static_cast<std::uint64_t>(ns);
  char text[40];
  std::snprintf(text, sizeof text, "%s%llu.%09llu s", negative ? "-" : "",
                static_cast<unsigned long long>(magnitude / 1000000000u),
                static_cast<unsigned long long>(magnitude % 1000000000u));
  return text;
}

/// The message of a failed lookup of To <- From at `stamp`.
inline std::string tree_miss_message(std::string_view to, std::string_view from, const TreeMiss& miss,
                                     std::optional<std::int64_t> stamp) {
  std::string message = "rtf::FrameTree::get: no transform " + std::string(to) + " <- " + std::string(from);
  message += stamp ? " at " + seconds_text(*stamp) : std::string(" at the latest common time");
  message += ": the edge " + std::string(miss.parent) + " -> " + std::string(miss.child);
  if (miss.empty) {
    message += " holds no transform yet";
  } else {
    message += " holds " + seconds_text(miss.oldest) + " to " + seconds_text(miss.newest);
  }
  return message;
}
}  // namespace detail

/// A tree of frames with one Transform<Parent, Child> per Edge<Parent, Child>, each the
/// identity until set, and a history of stamped transforms per DynamicEdge<Parent, Child>,
/// empty until set. With static edges only, FrameTree is a value like the transforms it
/// holds: copyable, no heap. A dynamic edge allocates its history once, when the tree is
/// built; such a tree moves but does not copy.
///
/// Static edges are precomposed: a run of them hangs from a top frame (the root, or the child
/// of a dynamic edge), and each frame two or more static edges below its top keeps its pose
/// in the top, recomposed by set() along the path from the top, edge by edge. A lookup that
/// meets at a top (the root into a sensor, a sensor into the root, two frames through it)
/// reads those poses instead of composing the run; the result is the same composition in
/// the same order, so it is the value the path's edges give, to the bit. Setting an edge
/// recomposes the frames below it in its run; to set several edges, give them to one
/// set(t1, t2, ...), which recomposes each frame once.
///
/// Threads: any number may call get() and try_get() at once. A dynamic edge may be set by
/// one thread while others read the tree (each history is a seqlock: readers never block and
/// never see a half-written transform); two threads must not set the same edge at once. A
/// static edge is not synchronized: set it before the tree is shared.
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
  static constexpr auto run_top = topology::run_top;

  template <std::size_t F>
  struct not_precomposed {};
  template <std::size_t F>
  using precomposed_slot =
      std::conditional_t<topology::precomposed(F), Transform<frame_at<run_top[F]>, frame_at<F>, scalar_type>,
                         not_precomposed<F>>;
  template <class Indices>
  struct precomposed_poses;
  template <std::size_t... F>
  struct precomposed_poses<std::index_sequence<F...>> {
    using type = std::tuple<precomposed_slot<F>...>;
  };

 public:
  /// The frame without a parent.
  using root = typename topology::root;

  /// Whether F is one of the tree's frames.
  template <class F>
  static constexpr bool contains = topology::template contains<F>;

  /// The parent of frame F (F must be in the tree and not its root).
  template <class F>
  using parent_of = typename topology::template parent_of<F>;

  /// Every static edge the identity, every dynamic edge empty, keeping `history`.
  FrameTree() : FrameTree(History{}) {}
  explicit FrameTree(History history) : edges_(storage<Edges>(history)...) {}

  /// Sets the edge between A and B: an Edge<A, B> holds t, an Edge<B, A> holds t.inverse().
  /// The type of t says which way it maps, so either is unambiguous; give the transform in
  /// the direction you have it. With explicit frames, set<A, B>(t) takes exactly a
  /// Transform<A, B> (a transform of other frames does not convert).
  template <class A, class B>
  void set(const Transform<A, B, scalar_type>& t) noexcept {
    report_unless_static_edge<A, B>();
    if constexpr (static_edge<A, B>) {
      store(t);
      recompose<child_index<A, B>>(std::make_index_sequence<frame_count>{});
    }
  }

  /// Sets several static edges, each as set(t) does, and recomposes each frame below them
  /// once: the way to update a kinematic chain from its joints.
  template <class A1, class B1, class A2, class B2, class... Rest>
  void set(const Transform<A1, B1, scalar_type>& t1, const Transform<A2, B2, scalar_type>& t2,
           const Rest&... rest) noexcept {
    static_assert((detail::is_transform_of<Rest, scalar_type>::value && ...),
                  "rtf: FrameTree::set(t1, t2, ...) takes the edges' transforms: Transform<A, B> of the tree's scalar");
    if constexpr ((detail::is_transform_of<Rest, scalar_type>::value && ...)) {
      report_unless_static_edge<A1, B1>();
      report_unless_static_edge<A2, B2>();
      (report_unless_static_edge<typename Rest::to_frame, typename Rest::from_frame>(), ...);
      if constexpr (static_edge<A1, B1> && static_edge<A2, B2> &&
                    (static_edge<typename Rest::to_frame, typename Rest::from_frame> && ...)) {
        store(t1);
        store(t2);
        (store(rest), ...);
        recompose<child_index<A1, B1>, child_index<A2, B2>,
                  child_index<typename Rest::to_frame, typename Rest::from_frame>...>(
            std::make_index_sequence<frame_count>{});
      }
    }
  }

  /// Inserts the transform of a dynamic edge at `stamp`, in stamp order (out-of-order inserts
  /// are allowed; one of the same stamp is replaced), either way round as set(t) does.
  /// Returns false, and keeps nothing, when the stamp is older than the edge's history keeps.
  template <class A, class B>
  bool set(const Transform<A, B, scalar_type>& t, TimePoint stamp) noexcept {
    report_unjoined<A, B>();
    if constexpr (joined<A, B>) {
      using E = edge_between<A, B>;
      (void)detail::static_edge_takes_no_stamp<typename E::parent, typename E::child, E::is_dynamic>{};
      if constexpr (E::is_dynamic) {
        const auto edge = oriented<typename E::parent>(t);
        return std::get<edge_index<A, B>()>(edges_).insert(detail::to_stamped_pose(
            edge.rotation().matrix(), edge.translation().eigen(), stamp.time_since_epoch().count()));
      }
    }
    return false;
  }

  /// Transform<To, From>: maps coordinates in From to coordinates in To, the composition of
  /// the edges on the path From -> nearest common ancestor -> To (the identity for To = From).
  /// A dynamic edge on the path is taken at the latest time all of the path's dynamic edges
  /// have (tf2's time 0); throws rtf::LookupError when there is none.
  template <class To, class From>
  Transform<To, From, scalar_type> get() const noexcept(path_is_static<To, From>()) {
    if constexpr (path_is_static<To, From>()) {
      return resolve<To, From>(nullptr, nullptr);
    } else {
      detail::TreeMiss miss;
      if (const auto t = lookup<To, From>(nullptr, miss)) return *t;
      detail::fail<LookupError>(detail::tree_miss_message(frame_name<To>(), frame_name<From>(), miss, std::nullopt));
    }
  }

  /// Transform<To, From> at `stamp`: each dynamic edge of the path interpolated at the stamp
  /// (slerp of the rotation, linear translation; an entry of that stamp as it was set), the
  /// static ones as they are. Throws rtf::LookupError, naming the edge, the stamp and the
  /// edge's history, when a dynamic edge of the path holds nothing at the stamp: never an
  /// extrapolated or stale value.
  template <class To, class From>
  Transform<To, From, scalar_type> get(TimePoint stamp) const {
    detail::TreeMiss miss;
    const std::int64_t ns = stamp.time_since_epoch().count();
    if (const auto t = lookup<To, From>(&ns, miss)) return *t;
    detail::fail<LookupError>(detail::tree_miss_message(frame_name<To>(), frame_name<From>(), miss, ns));
  }

  /// get<To, From>(stamp), or nullopt where it throws.
  template <class To, class From>
  std::optional<Transform<To, From, scalar_type>> try_get(TimePoint stamp) const noexcept {
    detail::TreeMiss miss;
    const std::int64_t ns = stamp.time_since_epoch().count();
    return lookup<To, From>(&ns, miss);
  }

  /// get<To, From>(), or nullopt where it throws.
  template <class To, class From>
  std::optional<Transform<To, From, scalar_type>> try_get() const noexcept {
    detail::TreeMiss miss;
    return lookup<To, From>(nullptr, miss);
  }

  /// The latest stamp that every dynamic edge on the path between To and From has reached
  /// (tf2's time 0): nullopt when one of them is empty or the path has none.
  template <class To, class From>
  std::optional<TimePoint> latest_common_time() const noexcept {
    detail::TreeMiss miss;
    const std::optional<std::int64_t> stamp = latest_common<To, From>(miss);
    if (miss.missed || !stamp) return std::nullopt;
    return TimePoint(std::chrono::nanoseconds(*stamp));
  }

 private:
  /// Reports a frame of A, B that is not in the tree (the callers branch on contains, not on
  /// these diagnostics, so that a missing frame is one error with every compiler).
  template <class A, class B>
  static constexpr void report_unknown() noexcept {
    (void)detail::frame_must_be_in_tree<A, frames, contains<A>>{};
    (void)detail::frame_must_be_in_tree<B, frames, contains<B>>{};
  }

  /// Whether A and B are frames of the tree joined by an edge.
  template <class A, class B>
  static constexpr bool joined = contains<A>&& contains<B>&& shape.joined(index<A>, index<B>);

  /// Reports a frame of A, B not in the tree, or that no edge joins them (the callers branch
  /// on joined, not on these diagnostics).
  template <class A, class B>
  static constexpr void report_unjoined() noexcept {
    report_unknown<A, B>();
    if constexpr (contains<A> && contains<B>) {
      (void)detail::frames_must_be_joined_by_an_edge<A, B, joined<A, B>>{};
    }
  }

  /// The edge joining A and B (joined<A, B>), and its index.
  template <class A, class B>
  static constexpr std::size_t edge_index() noexcept {
    return parents[index<B>] == index<A> ? edge_of[index<B>] : edge_of[index<A>];
  }
  template <class A, class B>
  using edge_between = edge_at<edge_index<A, B>()>;
  template <class A, class B>
  static constexpr std::size_t child_index = index<typename edge_between<A, B>::child>;

  /// Reports a frame of A, B not in the tree, frames no edge joins, and a dynamic edge (which
  /// is set with a stamp). The callers branch on static_edge, not on these diagnostics.
  template <class A, class B>
  static constexpr void report_unless_static_edge() noexcept {
    report_unjoined<A, B>();
    if constexpr (joined<A, B>) {
      using E = edge_between<A, B>;
      (void)detail::dynamic_edge_needs_a_stamp<typename E::parent, typename E::child, !E::is_dynamic>{};
    }
  }

  /// Whether a static edge joins A and B.
  template <class A, class B>
  static constexpr bool static_edge_joins() noexcept {
    if constexpr (joined<A, B>) {
      return !edge_between<A, B>::is_dynamic;
    } else {
      return false;
    }
  }
  template <class A, class B>
  static constexpr bool static_edge = static_edge_joins<A, B>();

  /// Stores t as the static edge between its frames, oriented as the edge is.
  template <class A, class B>
  void store(const Transform<A, B, scalar_type>& t) noexcept {
    std::get<edge_index<A, B>()>(edges_) = oriented<typename edge_between<A, B>::parent>(t);
  }

  /// Recomposes the pose in its run's top of every precomposed frame whose walk up to that top
  /// passes a frame of Changed (the children of edges just set), parents before children: the
  /// pose of the frame's parent (its edge, when the parent is the top's child) times its edge.
  template <std::size_t... Changed, std::size_t... I>
  void recompose(std::index_sequence<I...>) noexcept {
    (recompose_frame<topology::parents_first[I], Changed...>(), ...);
  }
  template <std::size_t F, std::size_t... Changed>
  void recompose_frame() noexcept {
    if constexpr (topology::precomposed(F) && (shape.run_passes(F, Changed, run_top[F]) || ...)) {
      std::get<F>(precomposed_) = detail::compose_inlined(from_run_top<parents[F]>(), std::get<edge_of[F]>(edges_));
    }
  }

  /// The pose of frame F, a frame of a static run, in its run's top.
  template <std::size_t F>
  const Transform<frame_at<run_top[F]>, frame_at<F>, scalar_type>& from_run_top() const noexcept {
    if constexpr (topology::precomposed(F)) {
      return std::get<F>(precomposed_);
    } else {
      return std::get<edge_of[F]>(edges_);
    }
  }

  /// t as the transform its edge holds, Parent first.
  template <class Parent, class A, class B>
  static auto oriented(const Transform<A, B, scalar_type>& t) noexcept {
    if constexpr (std::is_same_v<Parent, A>) {
      return t;
    } else {
      return t.inverse();
    }
  }

  template <class E>
  static typename E::storage_type storage(const History& history) {
    if constexpr (E::is_dynamic) {
      return typename E::storage_type(history);
    } else {
      return typename E::storage_type();
    }
  }

  /// Whether every edge on the path between frames a and b is static.
  static constexpr bool static_path(std::size_t a, std::size_t b) noexcept {
    constexpr bool dynamic[] = {Edges::is_dynamic...};
    const std::size_t ancestor = shape.common_ancestor(a, b);
    for (std::size_t f : {a, b}) {
      for (; f != ancestor; f = parents[f]) {
        if (dynamic[edge_of[f]]) return false;
      }
    }
    return true;
  }
  template <class To, class From>
  static constexpr bool path_is_static() noexcept {
    if constexpr (contains<To> && contains<From>) {
      return static_path(index<To>, index<From>);
    } else {
      return true;
    }
  }

  /// The lookup of To <- From at *stamp, or at the latest common time of the path's dynamic
  /// edges when stamp is null; nullopt, with the first edge that had no transform in miss,
  /// when there is none.
  template <class To, class From>
  std::optional<Transform<To, From, scalar_type>> lookup(const std::int64_t* stamp,
                                                         detail::TreeMiss& miss) const noexcept {
    std::optional<std::int64_t> latest;
    if (stamp == nullptr) {
      latest = latest_common<To, From>(miss);
      if (latest) stamp = &*latest;
    }
    if (miss.missed) return std::nullopt;
    const Transform<To, From, scalar_type> t = resolve<To, From>(stamp, &miss);
    if (miss.missed) return std::nullopt;
    return t;
  }

  /// The lookup of To <- From, each dynamic edge taken at *stamp (static paths: stamp may be
  /// null). A dynamic edge that cannot give a transform is recorded in *miss (the first one)
  /// and stands in as the identity.
  template <class To, class From>
  Transform<To, From, scalar_type> resolve(const std::int64_t* stamp, detail::TreeMiss* miss) const noexcept {
    report_unknown<To, From>();
    if constexpr (contains<To> && contains<From>) {
      constexpr std::size_t to = index<To>, from = index<From>;
      constexpr std::size_t ancestor = shape.common_ancestor(to, from);
      if constexpr (to == from) {
        return Transform<To, From, scalar_type>();
      } else if constexpr (ancestor == to) {
        return down<to, from>(stamp, miss);
      } else if constexpr (ancestor == from) {
        return down<from, to>(stamp, miss).inverse();
      } else {
        return down<ancestor, to>(stamp, miss).inverse() * down<ancestor, from>(stamp, miss);
      }
    } else {
      return Transform<To, From, scalar_type>();
    }
  }

  /// Transform<frame Ancestor, frame F> along the edges from the ancestor down to F.
  /// A static run of the path that starts at or below the ancestor is read precomposed.
  template <std::size_t Ancestor, std::size_t F>
  Transform<frame_at<Ancestor>, frame_at<F>, scalar_type> down(const std::int64_t* stamp,
                                                               detail::TreeMiss* miss) const noexcept {
    constexpr std::size_t parent = parents[F];
    constexpr std::size_t top = run_top[F];
    if constexpr (top != F && shape.depth(top) >= shape.depth(Ancestor)) {
      if constexpr (top == Ancestor) {
        return from_run_top<F>();
      } else {
        return down<Ancestor, top>(stamp, miss) * from_run_top<F>();
      }
    } else if constexpr (edge_at<edge_of[F]>::is_dynamic) {
      constexpr std::size_t run = dynamic_run_top(F, Ancestor);
      if constexpr (run == Ancestor) {
        return dynamic_run<Ancestor, F>(stamp, miss);
      } else {
        return down<Ancestor, run>(stamp, miss) * dynamic_run<run, F>(stamp, miss);
      }
    } else if constexpr (parent == Ancestor) {
      return edge_value<F>(stamp, miss);
    } else {
      return down<Ancestor, parent>(stamp, miss) * edge_value<F>(stamp, miss);
    }
  }

  /// The transform of the edge into frame F, a static one.
  template <std::size_t F>
  const Transform<frame_at<parents[F]>, frame_at<F>, scalar_type>& edge_value(const std::int64_t*,
                                                                              detail::TreeMiss*) const noexcept {
    return std::get<edge_of[F]>(edges_);
  }

  /// The highest frame reached from F up over dynamic edges, stopping at the ancestor.
  static constexpr std::size_t dynamic_run_top(std::size_t f, std::size_t ancestor) noexcept {
    constexpr bool dynamic[] = {Edges::is_dynamic...};
    while (f != ancestor && dynamic[edge_of[f]]) f = parents[f];
    return f;
  }

  /// The frames of the dynamic run from G down to F: the child of G first, F last.
  template <std::size_t G, std::size_t F>
  static constexpr auto run_frames() noexcept {
    std::array<std::size_t, shape.depth(F) - shape.depth(G)> run{};
    std::size_t f = F;
    for (std::size_t k = run.size(); k-- > 0; f = parents[f]) run[k] = f;
    return run;
  }

  /// The pose of frame F in frame G at *stamp, every edge between them dynamic: the edges
  /// interpolated side by side, a lane each, then composed as quaternions in path order (the
  /// motion tf2 accumulates from G down), by halves of the lanes (compose_lanes), and made a
  /// matrix once.
  template <std::size_t G, std::size_t F>
  Transform<frame_at<G>, frame_at<F>, scalar_type> dynamic_run(const std::int64_t* stamp,
                                                               detail::TreeMiss* miss) const noexcept {
    constexpr auto run = run_frames<G, F>();
    constexpr std::size_t lanes = detail::interpolation_lanes<scalar_type>(run.size());
    detail::InterpolationLanes<scalar_type, lanes> entries;  // bracket_run fills every lane
    bracket_run<G, F>(*stamp, entries, miss, std::make_index_sequence<run.size()>());
    detail::LaneArray<scalar_type, lanes> q[4], d[3];
    detail::interpolate_lanes(entries, q, d);
    const detail::Pose<scalar_type> pose = detail::compose_lanes(q, d);
    // An entry alone is as it was set (its quaternion made unit when it was stored).
    const scalar_type s =
        run.size() > 1 || entries.elapsed[0] != 0.0 ? detail::two_over_squared_norm(pose) : scalar_type(2);
    const Eigen::Quaternion<scalar_type> rotation(pose.q[0], pose.q[1], pose.q[2], pose.q[3]);
    return Transform<frame_at<G>, frame_at<F>, scalar_type>(
        detail::trusted, detail::matrix_from_quaternion(rotation, s),
        Eigen::Matrix<scalar_type, 3, 1>(pose.d[0], pose.d[1], pose.d[2]));
  }

  /// The lanes of `entries` from the edges of the run from G down to F, lane J from the edge
  /// into frame run[edge_in_lane(J)] (the order compose_lanes composes them in), the lanes
  /// past the run the identity; the first edge of the run (in path order) without a transform
  /// at the stamp is recorded in *miss, and its lane stays the identity.
  template <std::size_t G, std::size_t F, std::size_t Lanes, std::size_t... J>
  void bracket_run(std::int64_t stamp, detail::InterpolationLanes<scalar_type, Lanes>& entries, detail::TreeMiss* miss,
                   std::index_sequence<J...>) const noexcept {
    constexpr auto run = run_frames<G, F>();
    constexpr std::size_t n = sizeof...(J);
    constexpr std::size_t edge[] = {detail::edge_in_lane(J, n, Lanes)...};
    const detail::TransformHistory<scalar_type>* const histories[] = {&std::get<edge_of[run[edge[J]]]>(edges_)...};
    detail::HistoryMiss found[n];
    detail::TransformHistory<scalar_type>::bracket_all(histories, stamp, entries, found);
    // J standing for the edges K = 0..n-1 here, in path order:
    (record_miss<edge_at<edge_of[run[J]]>>(found[detail::lane_of_edge(J, n, Lanes)], miss), ...);
  }
  template <class E>
  static void record_miss(const detail::HistoryMiss& found, detail::TreeMiss* miss) noexcept {
    if (found.reason != detail::HistoryMiss::Reason::none && !miss->missed) {
      *miss = {true,
               found.reason == detail::HistoryMiss::Reason::empty,
               frame_name<typename E::parent>(),
               frame_name<typename E::child>(),
               found.oldest,
               found.newest};
    }
  }

  /// The latest stamp every dynamic edge on the path between To and From has (nullopt: none
  /// on the path); an empty one is recorded in miss.
  template <class To, class From>
  std::optional<std::int64_t> latest_common(detail::TreeMiss& miss) const noexcept {
    report_unknown<To, From>();
    std::optional<std::int64_t> latest;
    if constexpr (contains<To> && contains<From>) {
      constexpr std::size_t ancestor = shape.common_ancestor(index<To>, index<From>);
      newest_up<ancestor, index<To>>(latest, miss);
      newest_up<ancestor, index<From>>(latest, miss);
    }
    return latest;
  }

  template <std::size_t Ancestor, std::size_t F>
  void newest_up(std::optional<std::int64_t>& latest, detail::TreeMiss& miss) const noexcept {
    if constexpr (F != Ancestor) {
      constexpr std::size_t e = edge_of[F];
      using E = edge_at<e>;
      if constexpr (E::is_dynamic) {
        std::int64_t newest = 0;
        if (!std::get<e>(edges_).newest(newest)) {
          if (!miss.missed) {
            miss = {true, true, frame_name<typename E::parent>(), frame_name<typename E::child>(), 0, 0};
          }
        } else if (!latest || newest < *latest) {
          latest = newest;
        }
      }
      newest_up<Ancestor, parents[F]>(latest, miss);
    }
  }

  std::tuple<typename Edges::storage_type...> edges_;
  typename precomposed_poses<std::make_index_sequence<frame_count>>::type precomposed_;
};

}  // namespace rtf
