// Tests for rtf/tree/frame_tree.hpp: the topology the compiler derives from a FrameTree's
// edges, and every lookup (up, down, across, through the root, the identity) against the
// same tree walked at run time with Eigen's Isometry3d, an independent path of code.
#include <rtf/motion.hpp>
#include <rtf/tree/frame_tree.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include "catch.hpp"
#include "dynamic_chain.hpp"
#include "rtf_test.hpp"

using namespace rtf_test;

namespace {

RTF_FRAME(Odom);
RTF_FRAME(Arm1);
RTF_FRAME(Arm2);
RTF_FRAME(Tool);
RTF_FRAME(Lidar);
RTF_FRAME(Imu);

// world -> odom -> base -> {arm1 -> arm2 -> tool, camera, lidar -> imu}
using Robot =
    rtf::FrameTree<rtf::Edge<World, Odom>, rtf::Edge<Odom, Base>, rtf::Edge<Base, Arm1>, rtf::Edge<Arm1, Arm2>,
                   rtf::Edge<Arm2, Tool>, rtf::Edge<Base, Camera>, rtf::Edge<Base, Lidar>, rtf::Edge<Lidar, Imu>>;

// The same tree for the run-time walk: each frame's slot in the walk's arrays is its position in
// Robot::frames, and parent_slot gives each slot's parent (no_parent for the root).
template <class F, class... Frames>
constexpr std::size_t position_in(rtf::detail::frame_list<Frames...>) {
  return rtf::detail::index_of<F, Frames...>();
}
template <class F>
constexpr std::size_t slot = position_in<F>(Robot::frames{});
constexpr std::size_t no_parent = rtf::detail::no_index;
// In Robot::frames order: World, Odom, Base, Arm1, Arm2, Lidar, Tool, Camera, Imu.
constexpr std::array<std::size_t, 9> parent_slot = {no_parent,  slot<World>, slot<Odom>, slot<Base>, slot<Arm1>,
                                                    slot<Base>, slot<Arm2>,  slot<Base>, slot<Lidar>};

static_assert(
    std::is_same_v<Robot::frames, rtf::detail::frame_list<World, Odom, Base, Arm1, Arm2, Lidar, Tool, Camera, Imu>>);
static_assert(Robot::frame_count == 9 && Robot::edge_count == 8);
static_assert(std::is_same_v<Robot::root, World>);
static_assert(std::is_same_v<Robot::parent_of<Tool>, Arm2>);
static_assert(std::is_same_v<Robot::parent_of<Imu>, Lidar>);
static_assert(std::is_same_v<Robot::parent_of<Odom>, World>);
static_assert(Robot::contains<Camera> && !Robot::contains<Body>);
// Tags cost nothing: the tree is its transforms, the eight edges' and the poses in the world
// of the seven frames two or more edges below it (every frame but World and Odom).
static_assert(sizeof(Robot) == (8 + 7) * sizeof(rtf::Transform<World, Odom>));
static_assert(std::is_same_v<decltype(std::declval<const Robot&>().get<Camera, Tool>()), rtf::Transform<Camera, Tool>>);
static_assert(noexcept(std::declval<const Robot&>().get<Camera, Tool>()));

/// The robot with random edges, and each frame's pose in the world composed at run time.
struct Fixture {
  Robot tree;
  std::array<Eigen::Isometry3d, 9> edge;      // edge[f]: pose of f in its parent
  std::array<Eigen::Isometry3d, 9> in_world;  // pose of f in the world

  explicit Fixture(std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    for (auto& e : edge) e = random_isometry(rng);
    edge[slot<World>] = Eigen::Isometry3d::Identity();
    tree.set(rtf::Transform<World, Odom>(edge[slot<Odom>]));
    tree.set(rtf::Transform<Odom, Base>(edge[slot<Base>]));
    tree.set(rtf::Transform<Base, Arm1>(edge[slot<Arm1>]));
    tree.set(rtf::Transform<Arm1, Arm2>(edge[slot<Arm2>]));
    tree.set(rtf::Transform<Arm2, Tool>(edge[slot<Tool>]));
    tree.set(rtf::Transform<Base, Camera>(edge[slot<Camera>]));
    tree.set(rtf::Transform<Base, Lidar>(edge[slot<Lidar>]));
    tree.set(rtf::Transform<Lidar, Imu>(edge[slot<Imu>]));
    for (std::size_t f = 0; f < 9; ++f) {
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      for (std::size_t g = f; g != no_parent; g = parent_slot[g]) pose = edge[g] * pose;
      in_world[f] = pose;
    }
  }

  /// T_to_from by the run-time walk: (world <- to)^-1 (world <- from).
  template <class To, class From>
  Eigen::Matrix4d expected() const {
    return (in_world[slot<To>].inverse() * in_world[slot<From>]).matrix();
  }
};

// Every lookup agrees with the walk to a few ulp of the composed magnitudes.
constexpr double lookup_tolerance = 1e-13;

}  // namespace

TEST_CASE("frame tree: a new tree holds the identity on every edge") {
  const Robot tree;
  CHECK(tree.get<Tool, World>().matrix() == Eigen::Matrix4d::Identity());
  CHECK(tree.get<Imu, Tool>().matrix() == Eigen::Matrix4d::Identity());
}

TEST_CASE("frame tree: a lookup between a frame and itself is the identity") {
  const Fixture f(1);
  CHECK(f.tree.get<Camera, Camera>().matrix() == Eigen::Matrix4d::Identity());
  CHECK(f.tree.get<World, World>().matrix() == Eigen::Matrix4d::Identity());
}

TEST_CASE("frame tree: an edge reads back as set, and its reverse as the inverse") {
  const Fixture f(2);
  CHECK(max_abs_diff(f.tree.get<Arm2, Tool>().matrix(), f.edge[slot<Tool>].matrix()) == 0.0);
  CHECK(max_abs_diff(f.tree.get<Tool, Arm2>().matrix(), f.edge[slot<Tool>].inverse().matrix()) < 1e-15);
}

TEST_CASE("frame tree: lookups up, down, across and through the root match the run-time walk") {
  for (std::uint64_t seed = 10; seed < 30; ++seed) {
    const Fixture f(seed);
    // Up the tree: a descendant into its ancestor.
    CHECK(max_abs_diff(f.tree.get<World, Tool>().matrix(), f.expected<World, Tool>()) < lookup_tolerance);
    CHECK(max_abs_diff(f.tree.get<Base, Imu>().matrix(), f.expected<Base, Imu>()) < lookup_tolerance);
    CHECK(max_abs_diff(f.tree.get<Odom, Arm2>().matrix(), f.expected<Odom, Arm2>()) < lookup_tolerance);
    // Down the tree: an ancestor into its descendant.
    CHECK(max_abs_diff(f.tree.get<Tool, World>().matrix(), f.expected<Tool, World>()) < lookup_tolerance);
    CHECK(max_abs_diff(f.tree.get<Imu, Odom>().matrix(), f.expected<Imu, Odom>()) < lookup_tolerance);
    // Across: through the nearest common ancestor (base for both).
    CHECK(max_abs_diff(f.tree.get<Camera, Tool>().matrix(), f.expected<Camera, Tool>()) < lookup_tolerance);
    CHECK(max_abs_diff(f.tree.get<Imu, Arm1>().matrix(), f.expected<Imu, Arm1>()) < lookup_tolerance);
    CHECK(max_abs_diff(f.tree.get<Tool, Imu>().matrix(), f.expected<Tool, Imu>()) < lookup_tolerance);
    // Siblings.
    CHECK(max_abs_diff(f.tree.get<Lidar, Camera>().matrix(), f.expected<Lidar, Camera>()) < lookup_tolerance);
  }
}

TEST_CASE("frame tree: every pair of frames, both ways, chains and inverts consistently") {
  const Fixture f(7);
  const auto t_ct = f.tree.get<Camera, Tool>();
  const auto t_ti = f.tree.get<Tool, Imu>();
  const auto t_ci = f.tree.get<Camera, Imu>();
  CHECK(max_abs_diff((t_ct * t_ti).matrix(), t_ci.matrix()) < lookup_tolerance);
  CHECK(max_abs_diff(f.tree.get<Imu, Camera>().matrix(), t_ci.inverse().matrix()) < lookup_tolerance);
  // The result of a lookup is a rotation, however long the path: every product is kept
  // within 24 eps of SO(3) (rtf/detail/rotation_product.hpp).
  const Eigen::Matrix3d r = f.tree.get<Tool, Imu>().rotation().matrix();
  CHECK(max_abs_diff(r.transpose() * r, Eigen::Matrix3d::Identity()) < 24 * std::numeric_limits<double>::epsilon());
}

TEST_CASE("frame tree: set takes an edge's transform either way round") {
  Fixture f(3);
  const rtf::Transform<Camera, Base> camera_from_base(f.edge[slot<Camera>].inverse());
  Robot by_inverse = f.tree;
  by_inverse.set(rtf::Transform<Base, Camera>());
  by_inverse.set(camera_from_base);
  CHECK(max_abs_diff(by_inverse.get<Base, Camera>().matrix(), f.edge[slot<Camera>].matrix()) < 1e-15);
  CHECK(max_abs_diff(by_inverse.get<Camera, Tool>().matrix(), f.expected<Camera, Tool>()) < lookup_tolerance);
  // With the frames written out, set<A, B> takes a Transform<A, B>.
  Robot explicit_frames;
  explicit_frames.set<Camera, Base>(camera_from_base);
  CHECK(max_abs_diff(explicit_frames.get<Base, Camera>().matrix(), f.edge[slot<Camera>].matrix()) < 1e-15);
}

TEST_CASE("frame tree: set replaces one edge and leaves the others") {
  Fixture f(4);
  const Eigen::Matrix4d camera_before = f.tree.get<World, Camera>().matrix();
  const rtf::Transform<Arm1, Arm2> moved = rtf::Transform<Arm1, Arm2>(f.edge[slot<Arm2>]) * rtf::rot_z<Arm2>(0.3);
  f.tree.set(moved);
  CHECK(f.tree.get<Arm1, Arm2>() == moved);
  CHECK(f.tree.get<World, Camera>().matrix() == camera_before);
  const Eigen::Matrix4d tool_in_base =
      (f.edge[slot<Arm1>] * Eigen::Isometry3d(moved.matrix()) * f.edge[slot<Tool>]).matrix();
  CHECK(max_abs_diff(f.tree.get<Base, Tool>().matrix(), tool_in_base) < lookup_tolerance);
}

TEST_CASE("frame tree: a tree of one edge, and a tree of floats") {
  rtf::FrameTree<rtf::Edge<World, Camera>> one;
  const auto t =
      (rtf::trans<World>(rtf::Vector<World>(1.0, 2.0, 3.0)) * rtf::rot_x<World>(0.4)).relabel<World, Camera>();
  one.set(t);
  CHECK(one.get<World, Camera>() == t);
  CHECK(max_abs_diff(one.get<Camera, World>().matrix(), t.inverse().matrix()) < 1e-15);

  using Rig = rtf::FrameTree<rtf::Edge<Base, Camera, float>, rtf::Edge<Base, Link, float>>;
  static_assert(std::is_same_v<Rig::scalar_type, float>);
  Rig rig;
  rig.set((rtf::trans_x<Base>(0.1f) * rtf::rot_y<Base>(0.5f)).relabel<Base, Camera>());
  rig.set((rtf::trans_y<Base>(0.3f) * rtf::rot_z<Base>(-0.5f)).relabel<Base, Link>());
  const Eigen::Matrix4f expected = rig.get<Base, Camera>().inverse().matrix() * rig.get<Base, Link>().matrix();
  CHECK(max_abs_diff(rig.get<Camera, Link>().matrix(), expected) < 1e-6f);
}

TEST_CASE("frame tree: a tree declared in any edge order has the same lookups") {
  // The robot's edges, leaves first: the root is found, not assumed first.
  using Shuffled =
      rtf::FrameTree<rtf::Edge<Lidar, Imu>, rtf::Edge<Arm2, Tool>, rtf::Edge<Base, Lidar>, rtf::Edge<Arm1, Arm2>,
                     rtf::Edge<Base, Camera>, rtf::Edge<Odom, Base>, rtf::Edge<Base, Arm1>, rtf::Edge<World, Odom>>;
  static_assert(std::is_same_v<Shuffled::root, World>);
  const Fixture f(5);
  Shuffled s;
  s.set(f.tree.get<World, Odom>());
  s.set(f.tree.get<Odom, Base>());
  s.set(f.tree.get<Base, Arm1>());
  s.set(f.tree.get<Arm1, Arm2>());
  s.set(f.tree.get<Arm2, Tool>());
  s.set(f.tree.get<Base, Camera>());
  s.set(f.tree.get<Base, Lidar>());
  s.set(f.tree.get<Lidar, Imu>());
  CHECK(max_abs_diff(s.get<Camera, Imu>().matrix(), f.expected<Camera, Imu>()) < lookup_tolerance);
  CHECK(max_abs_diff(s.get<World, Tool>().matrix(), f.expected<World, Tool>()) < lookup_tolerance);
}

TEST_CASE("frame tree: a precomposed lookup is the composition of the path's edges, to the bit") {
  // World <- Tool and Tool <- World read the poses set() precomposed; they are the same
  // products in the same order as composing the edges by hand.
  Fixture f(8);
  const auto fold = [&] {
    return f.tree.get<World, Odom>() * f.tree.get<Odom, Base>() * f.tree.get<Base, Arm1>() * f.tree.get<Arm1, Arm2>() *
           f.tree.get<Arm2, Tool>();
  };
  CHECK(f.tree.get<World, Tool>() == fold());
  CHECK(f.tree.get<Tool, World>() == fold().inverse());
  // Two frames that meet at the root: (World <- Camera)^-1 (World <- Imu).
  const auto camera_pose = f.tree.get<World, Odom>() * f.tree.get<Odom, Base>() * f.tree.get<Base, Camera>();
  const auto imu_pose =
      f.tree.get<World, Odom>() * f.tree.get<Odom, Base>() * f.tree.get<Base, Lidar>() * f.tree.get<Lidar, Imu>();
  CHECK(max_abs_diff(f.tree.get<Camera, Imu>().matrix(), (camera_pose.inverse() * imu_pose).matrix()) <
        lookup_tolerance);
  // An edge set high in the tree moves every frame below it, and none beside it.
  const rtf::Transform<Odom, Base> moved = f.tree.get<Odom, Base>() * rtf::rot_x<Base>(0.7);
  const auto odom_before = f.tree.get<World, Odom>();
  f.tree.set(moved);
  CHECK(f.tree.get<World, Tool>() == fold());
  CHECK(f.tree.get<World, Odom>() == odom_before);
  CHECK(
      max_abs_diff(
          f.tree.get<World, Imu>().matrix(),
          (f.edge[slot<Odom>] * Eigen::Isometry3d(moved.matrix()) * f.edge[slot<Lidar>] * f.edge[slot<Imu>]).matrix()) <
      lookup_tolerance);
  // And a copy keeps its precomposed poses.
  const Robot copy = f.tree;
  CHECK(copy.get<World, Tool>() == f.tree.get<World, Tool>());
}

TEST_CASE("frame tree: set(t1, t2, ...) sets several edges, each either way round") {
  Fixture f(9);
  Robot one_by_one, at_once;
  const rtf::Transform<Arm1, Base> arm1_inverse = f.tree.get<Arm1, Base>();
  one_by_one.set(f.tree.get<Arm2, Tool>());
  one_by_one.set(f.tree.get<Arm1, Arm2>());
  one_by_one.set(arm1_inverse);
  one_by_one.set(f.tree.get<World, Odom>());
  at_once.set(f.tree.get<Arm2, Tool>(), f.tree.get<Arm1, Arm2>(), arm1_inverse, f.tree.get<World, Odom>());
  CHECK(at_once.get<World, Tool>() == one_by_one.get<World, Tool>());
  CHECK(at_once.get<Base, Tool>() == one_by_one.get<Base, Tool>());
  CHECK(at_once.get<Arm1, Base>() == arm1_inverse.inverse().inverse());
  CHECK(max_abs_diff(at_once.get<Base, Arm1>().matrix(), f.edge[slot<Arm1>].matrix()) < 1e-15);
  // The edges not given keep their transforms (here the identity).
  CHECK(at_once.get<Odom, Base>().matrix() == Eigen::Matrix4d::Identity());
  CHECK(at_once.get<Base, Imu>().matrix() == Eigen::Matrix4d::Identity());
}

// ---------------------------------------------------------------------------------------
// Dynamic edges: stamped histories, interpolation, errors.

namespace {

using namespace std::chrono_literals;
using Moving = rtf::FrameTree<rtf::Edge<World, Odom>, rtf::DynamicEdge<Odom, Base>, rtf::Edge<Base, Camera>,
                              rtf::DynamicEdge<Base, Arm1>>;

rtf::TimePoint at_seconds(double s) {
  return rtf::TimePoint(std::chrono::nanoseconds(static_cast<std::int64_t>(std::llround(s * 1e9))));
}

/// The reference of an interpolated edge: Eigen's quaternion slerp and a linear translation.
Eigen::Matrix4d eigen_interpolation(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double t) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = Eigen::Quaterniond(a.linear()).slerp(t, Eigen::Quaterniond(b.linear())).toRotationMatrix();
  out.translation() = a.translation() + t * (b.translation() - a.translation());
  return out.matrix();
}

static_assert(!std::is_copy_constructible_v<Moving> && std::is_move_constructible_v<Moving>);
static_assert(noexcept(std::declval<const Moving&>().get<Camera, Base>()));
static_assert(!noexcept(std::declval<const Moving&>().get<Camera, World>()));

}  // namespace

TEST_CASE("frame tree: a dynamic edge returns a transform at the stamp it was set") {
  Moving tree;
  std::mt19937_64 rng(50);
  std::array<Eigen::Isometry3d, 5> poses;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    poses[i] = random_isometry(rng);
    CHECK(tree.set(rtf::Transform<Odom, Base>(poses[i]), at_seconds(10.0 + 0.1 * double(i))));
  }
  for (std::size_t i = 0; i < poses.size(); ++i) {
    CHECK(max_abs_diff(tree.get<Odom, Base>(at_seconds(10.0 + 0.1 * double(i))).matrix(), poses[i].matrix()) < 1e-15);
  }
}

TEST_CASE("frame tree: between two stamps a dynamic edge is slerped and linearly interpolated") {
  Moving tree;
  std::mt19937_64 rng(51);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Isometry3d a = random_isometry(rng), b = random_isometry(rng);
    const double t0 = 100.0 + trial, t1 = t0 + 0.5;
    tree.set(rtf::Transform<Odom, Base>(a), at_seconds(t0));
    tree.set(rtf::Transform<Odom, Base>(b), at_seconds(t1));
    for (double f : {0.0, 0.1, 0.25, 0.5, 0.9, 1.0}) {
      CHECK(max_abs_diff(tree.get<Odom, Base>(at_seconds(t0 + 0.5 * f)).matrix(), eigen_interpolation(a, b, f)) <
            1e-14);
    }
  }
}

TEST_CASE("frame tree: a dynamic edge slerps along the shorter arc, in whatever order its entries came") {
  // Rotations far apart (consecutive quaternions often in opposite hemispheres), inserted in a
  // random order, some then replaced at their stamps; between every two neighbours the lookup
  // is Eigen's slerp of the two (which takes the shorter arc), for a lone edge and for a run of
  // seven edges each holding the same entries (read side by side, as vectors in the AVX-512
  // build), whose composition is the seventh power of one.
  using Seven = rtf_test::DynamicChain<7>;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    std::mt19937_64 rng(1000 + seed);
    constexpr int entries = 12;
    std::array<Eigen::Quaterniond, entries> set_as;
    for (auto& q : set_as) q = Eigen::Quaterniond(random_isometry(rng).linear());
    std::array<int, entries + 4> order;  // each entry once, then four replaced
    for (int i = 0; i < entries; ++i) order[std::size_t(i)] = i;
    std::shuffle(order.begin(), order.begin() + entries, rng);
    for (std::size_t r = entries; r < order.size(); ++r) order[r] = int(rng() % entries);
    const rtf::History keep_all{64, std::chrono::seconds(100)};
    Moving lone(keep_all);
    Seven run(keep_all);
    for (std::size_t n = 0; n < order.size(); ++n) {
      const int i = order[n];
      if (n >= std::size_t(entries)) set_as[std::size_t(i)] = Eigen::Quaterniond(random_isometry(rng).linear());
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.linear() = set_as[std::size_t(i)].toRotationMatrix();
      CHECK(lone.set(rtf::Transform<Odom, Base>(pose), at_seconds(i)));
      for (std::size_t e = 0; e < 7; ++e) CHECK(rtf_test::set_chain_edge(run, e, pose, at_seconds(i)));
    }
    int opposite = 0;  // neighbours whose quaternions, as set, are in opposite hemispheres
    for (int i = 0; i + 1 < entries; ++i) {
      const Eigen::Quaterniond& a = set_as[std::size_t(i)];
      const Eigen::Quaterniond& b = set_as[std::size_t(i + 1)];
      if (std::abs(a.dot(b)) < 0.05) continue;  // nearly half a turn apart: either arc is about as short
      opposite += a.dot(b) < 0 ? 1 : 0;
      for (double t : {0.3, 0.5}) {
        INFO("seed " << seed << ", between entries " << i << " and " << i + 1 << ", t " << t);
        const Eigen::Matrix3d expected = a.slerp(t, b).toRotationMatrix();
        CHECK(max_abs_diff(lone.get<Odom, Base>(at_seconds(i + t)).rotation().matrix(), expected) < 1e-12);
        Eigen::Matrix3d seventh = Eigen::Matrix3d::Identity();
        for (int e = 0; e < 7; ++e) seventh = seventh * expected;
        CHECK(max_abs_diff(run.get<D0, D7>(at_seconds(i + t)).rotation().matrix(), seventh) < 1e-11);
      }
    }
    CHECK(opposite > 0);  // the case the hemispheres are kept for
  }
}

TEST_CASE("frame tree: nearly equal rotations interpolate to full precision") {
  // acos of the quaternions' dot product loses half the digits here; the atan2 form does not.
  Moving tree;
  const Eigen::Isometry3d a(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  const Eigen::Isometry3d b(Eigen::AngleAxisd(0.3 + 1e-9, Eigen::Vector3d::UnitZ()));
  tree.set(rtf::Transform<Odom, Base>(a), at_seconds(1.0));
  tree.set(rtf::Transform<Odom, Base>(b), at_seconds(2.0));
  const Eigen::Matrix4d expected =
      Eigen::Isometry3d(Eigen::AngleAxisd(0.3 + 0.25e-9, Eigen::Vector3d::UnitZ())).matrix();
  CHECK(max_abs_diff(tree.get<Odom, Base>(at_seconds(1.25)).matrix(), expected) < 4e-16);
}

TEST_CASE("frame tree: out-of-order inserts, and a second insert at a stamp replaces the first") {
  std::mt19937_64 rng(52);
  std::array<Eigen::Isometry3d, 4> poses;
  for (auto& p : poses) p = random_isometry(rng);
  Moving in_order, shuffled;
  for (std::size_t i = 0; i < 4; ++i) in_order.set(rtf::Transform<Odom, Base>(poses[i]), at_seconds(double(i)));
  for (std::size_t i : {2u, 0u, 3u, 1u}) shuffled.set(rtf::Transform<Odom, Base>(poses[i]), at_seconds(double(i)));
  for (double s : {0.0, 0.4, 1.0, 1.7, 2.5, 3.0}) {
    CHECK(max_abs_diff(in_order.get<Odom, Base>(at_seconds(s)).matrix(),
                       shuffled.get<Odom, Base>(at_seconds(s)).matrix()) == 0.0);
  }
  shuffled.set(rtf::Transform<Odom, Base>(poses[0]), at_seconds(2.0));
  CHECK(max_abs_diff(shuffled.get<Odom, Base>(at_seconds(2.0)).matrix(), poses[0].matrix()) < 1e-15);
}

TEST_CASE("frame tree: a dynamic edge keeps its capacity and its duration, no more") {
  Moving by_count(rtf::History{4, std::chrono::nanoseconds(0)});
  for (int i = 0; i < 6; ++i) by_count.set(rtf::Transform<Odom, Base>(), at_seconds(i));
  CHECK_FALSE(by_count.try_get<Odom, Base>(at_seconds(1.5)));
  CHECK(by_count.try_get<Odom, Base>(at_seconds(2.0)));
  CHECK_FALSE(by_count.set(rtf::Transform<Odom, Base>(), at_seconds(0.5)));  // older than all it keeps
  CHECK(by_count.set(rtf::Transform<Odom, Base>(), at_seconds(2.5)));        // replaces the oldest
  CHECK_FALSE(by_count.try_get<Odom, Base>(at_seconds(2.0)));
  CHECK(by_count.try_get<Odom, Base>(at_seconds(2.7)));

  Moving by_time(rtf::History{100, 1s});
  for (double s : {0.0, 0.5, 1.0, 1.6}) by_time.set(rtf::Transform<Odom, Base>(), at_seconds(s));
  // 0 and 0.5 are more than 1 s before 1.6 and dropped; 1.0 is kept.
  CHECK_FALSE(by_time.try_get<Odom, Base>(at_seconds(0.8)));
  CHECK(by_time.try_get<Odom, Base>(at_seconds(1.2)));
  CHECK_FALSE(by_time.set(rtf::Transform<Odom, Base>(), at_seconds(0.5)));  // more than 1 s before the newest
  CHECK(by_time.set(rtf::Transform<Odom, Base>(), at_seconds(0.7)));        // within 1 s: inserted first
  CHECK(by_time.try_get<Odom, Base>(at_seconds(0.8)));
}

TEST_CASE("frame tree: a capacity that is not a power of two is kept exactly, across the ring's wrap") {
  // Five entries kept in a ring of eight slots, for a lone edge and for a run of seven (read
  // side by side, as vectors in the AVX-512 build); entry i is a translation by i along x, set
  // at i seconds, some of them out of order, so that an interpolated x tells which entries
  // were used.
  using Seven = rtf_test::DynamicChain<7>;
  Moving lone(rtf::History{5, std::chrono::nanoseconds(0)});
  Seven run(rtf::History{5, std::chrono::nanoseconds(0)});
  const auto entry = [](double x) { return Eigen::Isometry3d(Eigen::Translation3d(x, 0, 0)); };
  const auto set_entry = [&](int i) {
    CHECK(lone.set(rtf::Transform<Odom, Base>(entry(i)), at_seconds(i)));
    for (std::size_t e = 0; e < 7; ++e) CHECK(rtf_test::set_chain_edge(run, e, entry(i), at_seconds(i)));
  };
  for (int round = 0; round < 6; ++round) {
    const int first = 4 * round;  // entries first + 1, first, first + 3, first + 2, in that order
    for (int i : {first + 1, first, first + 3, first + 2}) set_entry(i);
    const int newest = first + 3, oldest = std::max(0, newest - 4);
    INFO("newest entry " << newest);
    for (double at = oldest; at <= newest; at += 0.25) {
      CHECK(lone.get<Odom, Base>(at_seconds(at)).translation().x() == Approx(at).margin(1e-12));
      CHECK(run.get<D0, D7>(at_seconds(at)).translation().x() == Approx(7 * at).margin(1e-11));
    }
    if (round > 0) {  // five entries kept: the one before the oldest is gone
      CHECK_FALSE(lone.try_get<Odom, Base>(at_seconds(oldest - 0.25)));
      CHECK_FALSE(run.try_get<D0, D7>(at_seconds(oldest - 0.25)));
    }
  }
}

// A dynamic edge keeps what its readers read (its counter, where its entries are, the guess's
// proportion, its ring) in the tree itself, one cache line an edge; the ring is allocated once.
static_assert(sizeof(rtf::detail::TransformHistory<double>) == 64 &&
              alignof(rtf::detail::TransformHistory<double>) == 64);
static_assert(sizeof(rtf::detail::TransformHistory<float>) == 64);
static_assert(alignof(Moving) == 64);  // the README says so

TEST_CASE("frame tree: a tree with dynamic edges moves with its histories, which go on as before") {
  // Entry i of every edge is a translation by i along x at i seconds: a lookup's x tells which
  // entries it used. Moved by construction and by assignment, for a lone edge and a run of
  // seven (read side by side, as vectors in the AVX-512 build).
  using Seven = rtf_test::DynamicChain<7>;
  const auto entry = [](double x) { return Eigen::Isometry3d(Eigen::Translation3d(x, 0, 0)); };
  const auto filled = [&](int entries) {
    std::pair<Moving, Seven> trees{Moving(rtf::History{8, std::chrono::nanoseconds(0)}),
                                   Seven(rtf::History{8, std::chrono::nanoseconds(0)})};
    for (int i = 0; i < entries; ++i) {
      CHECK(trees.first.set(rtf::Transform<Odom, Base>(entry(i)), at_seconds(i)));
      for (std::size_t e = 0; e < 7; ++e) CHECK(rtf_test::set_chain_edge(trees.second, e, entry(i), at_seconds(i)));
    }
    return trees;
  };
  const auto check_holds = [](const Moving& lone, const Seven& run, int oldest, int newest) {
    for (double at = oldest; at <= newest; at += 0.25) {
      CHECK(lone.get<Odom, Base>(at_seconds(at)).translation().x() == Approx(at).margin(1e-12));
      CHECK(run.get<D0, D7>(at_seconds(at)).translation().x() == Approx(7 * at).margin(1e-11));
    }
    CHECK_FALSE(lone.try_get<Odom, Base>(at_seconds(newest + 0.25)));
    CHECK_FALSE(run.try_get<D0, D7>(at_seconds(oldest - 0.25)));
  };
  auto source = filled(10);  // entries 2..9 kept, the ring wrapped
  std::pair<Moving, Seven> moved(std::move(source.first), std::move(source.second));
  check_holds(moved.first, moved.second, 2, 9);

  auto assigned = filled(3);
  assigned.first = std::move(moved.first);
  assigned.second = std::move(moved.second);
  check_holds(assigned.first, assigned.second, 2, 9);
  // The moved histories take new entries: 10 and 11 drop 2 and 3.
  for (int i : {11, 10}) {
    CHECK(assigned.first.set(rtf::Transform<Odom, Base>(entry(i)), at_seconds(i)));
    for (std::size_t e = 0; e < 7; ++e) CHECK(rtf_test::set_chain_edge(assigned.second, e, entry(i), at_seconds(i)));
  }
  check_holds(assigned.first, assigned.second, 4, 11);
}

TEST_CASE("frame tree: a lookup outside a dynamic edge's history names the edge, the stamp and the range") {
  Moving tree;
  const auto camera_in_world = [&](double s) { return message_of([&] { tree.get<Camera, World>(at_seconds(s)); }); };
  CHECK(camera_in_world(1.0) ==
        "rtf::FrameTree::get: no transform Camera <- World at 1.000000000 s: the edge Odom -> Base holds no transform "
        "yet");
  tree.set(rtf::Transform<Odom, Base>(), at_seconds(10.0));
  tree.set(rtf::Transform<Odom, Base>(), at_seconds(12.5));
  CHECK(
      camera_in_world(13.0) ==
      "rtf::FrameTree::get: no transform Camera <- World at 13.000000000 s: the edge Odom -> Base holds 10.000000000 s "
      "to 12.500000000 s");
  CHECK(
      camera_in_world(9.999999999) ==
      "rtf::FrameTree::get: no transform Camera <- World at 9.999999999 s: the edge Odom -> Base holds 10.000000000 s "
      "to 12.500000000 s");
  bool thrown_as_lookup_error = false;
  try {
    (void)tree.get<Base, Odom>(at_seconds(20.0));
  } catch (const rtf::LookupError&) {
    thrown_as_lookup_error = true;
  }
  CHECK(thrown_as_lookup_error);
  CHECK_FALSE(tree.try_get<Camera, World>(at_seconds(13.0)));
  CHECK(tree.try_get<Camera, World>(at_seconds(12.0)));
  // The static part of the tree needs no stamp and ignores one.
  CHECK(tree.get<Camera, Base>(at_seconds(-5.0)) == tree.get<Camera, Base>());
}

TEST_CASE("frame tree: get() without a stamp takes the latest time every dynamic edge of the path has") {
  Moving tree;
  std::mt19937_64 rng(53);
  const Eigen::Isometry3d b0 = random_isometry(rng), b1 = random_isometry(rng), a0 = random_isometry(rng),
                          a1 = random_isometry(rng), camera_edge = random_isometry(rng);
  tree.set(rtf::Transform<Base, Camera>(camera_edge));
  tree.set(rtf::Transform<Odom, Base>(b0), at_seconds(1.0));
  tree.set(rtf::Transform<Odom, Base>(b1), at_seconds(3.0));
  tree.set(rtf::Transform<Base, Arm1>(a0), at_seconds(0.5));
  tree.set(rtf::Transform<Base, Arm1>(a1), at_seconds(2.0));
  REQUIRE(tree.latest_common_time<World, Arm1>() == at_seconds(2.0));
  REQUIRE(tree.latest_common_time<World, Base>() == at_seconds(3.0));
  CHECK_FALSE(tree.latest_common_time<World, Odom>());  // no dynamic edge on that path
  CHECK(tree.get<World, Arm1>() == tree.get<World, Arm1>(at_seconds(2.0)));
  CHECK(tree.get<Camera, Arm1>() == tree.get<Camera, Arm1>(at_seconds(2.0)));
  // Across a static and a dynamic edge: Camera <- Base <- Arm1 at 2 s.
  CHECK(max_abs_diff(tree.get<Camera, Arm1>().matrix(), (camera_edge.inverse() * a1).matrix()) < 1e-14);
  // Odom <- Base at 2 s: halfway between its two entries.
  CHECK(max_abs_diff(tree.get<Odom, Arm1>(at_seconds(2.0)).matrix(), eigen_interpolation(b0, b1, 0.5) * a1.matrix()) <
        1e-14);
  const Moving empty;
  CHECK(message_of([&] { empty.get<World, Arm1>(); }) ==
        "rtf::FrameTree::get: no transform World <- Arm1 at the latest common time: the edge Base -> Arm1 holds no "
        "transform yet");
  CHECK_FALSE(empty.try_get<World, Arm1>());
}

TEST_CASE("frame tree: the slerp weights' series is within a few ulp of the sines, up to its limit") {
  // sin(t theta) / sin(theta) in long double against the series at y = cos(theta) - 1, on a
  // grid of theta up to the switch-over (y = -0.17, theta = 0.5917) and of t in [0, 1].
  const long double theta_limit = std::acos(1.0L + static_cast<long double>(rtf::detail::slerp_series_limit));
  double worst = 0;
  for (int k = 1; k <= 200; ++k) {
    const long double theta = theta_limit * k / 200;
    const double y = static_cast<double>(std::cos(theta) - 1.0L);
    for (int j = 0; j <= 20; ++j) {
      const long double t = j / 20.0L;
      const long double near_reference = std::sin((1 - t) * theta) / std::sin(theta);
      const long double far_reference = std::sin(t * theta) / std::sin(theta);
      double near_weight = 0, far_weight = 0;
      rtf::detail::slerp_weights_series(static_cast<double>(t), y, near_weight, far_weight);
      worst = std::max({worst, static_cast<double>(std::abs(near_weight - near_reference)),
                        static_cast<double>(std::abs(far_weight - far_reference))});
    }
  }
  CHECK(worst < 4 * std::numeric_limits<double>::epsilon());
  // Across the switch-over the two formulas meet: the same interpolation on either side.
  for (double y : {rtf::detail::slerp_series_limit + 1e-12, rtf::detail::slerp_series_limit - 1e-12}) {
    const double theta = std::acos(1.0 + y);
    const rtf::detail::Pose<double> a{{1, 0, 0, 0}, {0, 0, 0}};
    const rtf::detail::Pose<double> b{{std::cos(theta), 0, 0, std::sin(theta)}, {0, 0, 0}};
    const auto mid = rtf::detail::interpolate_poses(a, b, 0.3);
    CHECK(std::abs(mid.q[0] - std::cos(0.3 * theta)) < 4e-16);
    CHECK(std::abs(mid.q[3] - std::sin(0.3 * theta)) < 4e-16);
  }
}

namespace {
/// The long double reference and the series at y = cos(theta) - 1 for theta on a grid halving
/// from the series' limit down to 2^-40 of it (so that every count of terms is taken) and t
/// in [0, 1]: the worst absolute difference of the two weights.
template <class Scalar>
long double worst_series_weight(int halvings) {
  const long double theta_limit = std::acos(1.0L + static_cast<long double>(rtf::detail::slerp_series_limit));
  long double worst = 0;
  for (int h = 0; h <= halvings; ++h) {
    for (int k = 0; k < 8; ++k) {
      const long double theta = std::ldexp(theta_limit, -h) * (1.0L - k / 16.0L);
      const Scalar y = static_cast<Scalar>(std::cos(theta) - 1.0L);
      // theta as the series sees it, from y rounded to Scalar
      const long double seen = std::acos(1.0L + static_cast<long double>(y));
      for (int j = 0; j <= 20; ++j) {
        const Scalar t = static_cast<Scalar>(j / 20.0L);
        Scalar near_weight = 0, far_weight = 0;
        rtf::detail::slerp_weights_series(t, y, near_weight, far_weight);
        const long double near_reference = seen == 0
                                               ? 1 - static_cast<long double>(t)
                                               : std::sin((1 - static_cast<long double>(t)) * seen) / std::sin(seen);
        const long double far_reference =
            seen == 0 ? static_cast<long double>(t) : std::sin(static_cast<long double>(t) * seen) / std::sin(seen);
        worst = std::max({worst, std::abs(near_weight - near_reference), std::abs(far_weight - far_reference)});
      }
    }
  }
  return worst;
}

/// Whether slerp_term_threshold<Scalar>[i - 1] is the largest power of two T at which
/// P_i T^i <= 2^-(p + 4), P_i the product of j / (2 j + 1) for j = 1..i, for every i.
template <class Scalar>
bool thresholds_are_the_largest_powers_of_two() {
  const long double negligible = std::ldexp(1.0L, -(std::numeric_limits<Scalar>::digits + 4));
  long double product = 1;
  for (int i = 1; i <= int(rtf::detail::slerp_series_terms); ++i) {
    product *= static_cast<long double>(i) / (2 * i + 1);
    const long double threshold = rtf::detail::slerp_term_threshold<Scalar>[i - 1];
    int exponent = 0;
    if (std::frexp(threshold, &exponent) != 0.5L) return false;  // a power of two
    if (product * std::pow(threshold, i) > negligible) return false;
    if (product * std::pow(2 * threshold, i) <= negligible) return false;
  }
  return true;
}
}  // namespace

TEST_CASE("frame tree: the series takes the terms a lane's own y needs, and they are enough") {
  CHECK(thresholds_are_the_largest_powers_of_two<double>());
  CHECK(thresholds_are_the_largest_powers_of_two<float>());
  // Down to theta of 2^-40 of the limit (y about -1e-25), through every count of terms.
  CHECK(worst_series_weight<double>(40) < 2 * std::numeric_limits<double>::epsilon());
  CHECK(worst_series_weight<float>(40) < 2 * std::numeric_limits<float>::epsilon());
  // Eight lanes of mixed angles (some beyond the limit, which the series leaves to the sines
  // and reports) give each lane's weights as it has them alone, to the bit.
  std::mt19937_64 rng(62);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int beyond = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    rtf::detail::LaneArray<double, 8> t, y, near_weight, far_weight;
    bool any_beyond = false;
    for (std::size_t k = 0; k < 8; ++k) {
      t[k] = unit(rng);
      y[k] = -0.2 * std::pow(unit(rng), 12.0);  // from -0.2 down to tiny
      any_beyond |= y[k] < rtf::detail::slerp_series_limit;
    }
    CHECK(rtf::detail::slerp_weights_series(t, y, near_weight, far_weight) == any_beyond);
    beyond += any_beyond ? 1 : 0;
    for (std::size_t k = 0; k < 8; ++k) {
      double near_alone = 0, far_alone = 0;
      rtf::detail::slerp_weights_series(t[k], y[k], near_alone, far_alone);
      CHECK(near_weight[k] == near_alone);
      CHECK(far_weight[k] == far_alone);
    }
  }
  CHECK(beyond > 100);  // the grid reached past the limit
}

TEST_CASE("frame tree: static runs below a dynamic edge are precomposed from that edge's child") {
  // World -> Odom (static), Odom -> Base (dynamic), Base -> Arm1 -> Arm2 -> Tool (static).
  using Arm = rtf::FrameTree<rtf::Edge<World, Odom>, rtf::DynamicEdge<Odom, Base>, rtf::Edge<Base, Arm1>,
                             rtf::Edge<Arm1, Arm2>, rtf::Edge<Arm2, Tool>>;
  std::mt19937_64 rng(54);
  const rtf::Transform<World, Odom> world_odom(random_isometry(rng));
  const rtf::Transform<Base, Arm1> base_arm1(random_isometry(rng));
  const rtf::Transform<Arm1, Arm2> arm1_arm2(random_isometry(rng));
  const rtf::Transform<Arm2, Tool> arm2_tool(random_isometry(rng));
  const Eigen::Isometry3d b0 = random_isometry(rng), b1 = random_isometry(rng);
  Arm arm;
  arm.set(world_odom, base_arm1, arm1_arm2, arm2_tool);
  arm.set(rtf::Transform<Odom, Base>(b0), rtf::TimePoint(std::chrono::seconds(1)));
  arm.set(rtf::Transform<Odom, Base>(b1), rtf::TimePoint(std::chrono::seconds(2)));
  const rtf::TimePoint mid(std::chrono::milliseconds(1250));
  const rtf::Transform<Odom, Base> odom_base = arm.get<Odom, Base>(mid);
  CHECK(max_abs_diff(odom_base.matrix(), eigen_interpolation(b0, b1, 0.25)) < 1e-14);
  CHECK(arm.get<Base, Tool>() == base_arm1 * arm1_arm2 * arm2_tool);
  CHECK(arm.get<World, Tool>(mid) == world_odom * odom_base * (base_arm1 * arm1_arm2 * arm2_tool));
  CHECK(arm.get<Tool, World>(mid) == (world_odom * odom_base * (base_arm1 * arm1_arm2 * arm2_tool)).inverse());
  // Below the run's top the path is composed edge by edge: Arm1 <- Tool is its two edges.
  CHECK(arm.get<Arm1, Tool>() == arm1_arm2 * arm2_tool);
  CHECK(arm.get<Arm2, Tool>() == arm2_tool);
}

TEST_CASE("frame tree: a chain of dynamic edges interpolates each and composes them") {
  // World -> Odom -> Base -> Arm1, every edge dynamic, each with its own stamps.
  using Chain = rtf::FrameTree<rtf::DynamicEdge<World, Odom>, rtf::DynamicEdge<Odom, Base>,
                               rtf::DynamicEdge<Base, Arm1>, rtf::Edge<Arm1, Tool>>;
  std::mt19937_64 rng(55);
  Chain chain;
  std::array<std::array<Eigen::Isometry3d, 2>, 3> poses;
  for (auto& edge : poses) edge = {random_isometry(rng), random_isometry(rng)};
  const std::array<double, 3> starts = {1.0, 1.2, 0.9};  // each edge from start to start + 1 s
  for (int k = 0; k < 2; ++k) {
    chain.set(rtf::Transform<World, Odom>(poses[0][std::size_t(k)]), at_seconds(starts[0] + k));
    chain.set(rtf::Transform<Odom, Base>(poses[1][std::size_t(k)]), at_seconds(starts[1] + k));
    chain.set(rtf::Transform<Base, Arm1>(poses[2][std::size_t(k)]), at_seconds(starts[2] + k));
  }
  const rtf::Transform<Arm1, Tool> arm1_tool(random_isometry(rng));
  chain.set(arm1_tool);
  for (double s : {1.2, 1.5, 1.9}) {
    Eigen::Matrix4d expected = Eigen::Matrix4d::Identity();
    for (std::size_t e = 0; e < 3; ++e)
      expected = expected * eigen_interpolation(poses[e][0], poses[e][1], s - starts[e]);
    CHECK(max_abs_diff(chain.get<World, Arm1>(at_seconds(s)).matrix(), expected) < 1e-14);
    CHECK(max_abs_diff(chain.get<Odom, Arm1>(at_seconds(s)).matrix(),
                       eigen_interpolation(poses[1][0], poses[1][1], s - starts[1]) *
                           eigen_interpolation(poses[2][0], poses[2][1], s - starts[2])) < 1e-14);
    CHECK(max_abs_diff(chain.get<Tool, World>(at_seconds(s)).matrix(), (expected * arm1_tool.matrix()).inverse()) <
          1e-14);
  }
  // The rotation of a composed chain is a rotation to rounding: R^T R - I over 300 chains of
  // random edges at 19 stamps each, the dynamic run alone and with the static Arm1 -> Tool
  // after it (one matrix product more).
  double worst_run = 0, worst_path = 0;
  for (int trial = 0; trial < 300; ++trial) {
    Chain random_chain;
    random_chain.set(arm1_tool);
    for (int k = 0; k < 2; ++k) {
      random_chain.set(rtf::Transform<World, Odom>(random_isometry(rng)), at_seconds(1.0 + k));
      random_chain.set(rtf::Transform<Odom, Base>(random_isometry(rng)), at_seconds(1.0 + k));
      random_chain.set(rtf::Transform<Base, Arm1>(random_isometry(rng)), at_seconds(1.0 + k));
    }
    for (int j = 1; j < 20; ++j) {
      const Eigen::Matrix3d run = random_chain.get<World, Arm1>(at_seconds(1.0 + 0.05 * j)).rotation().matrix();
      const Eigen::Matrix3d path = random_chain.get<World, Tool>(at_seconds(1.0 + 0.05 * j)).rotation().matrix();
      worst_run = std::max(worst_run, max_abs_diff(run.transpose() * run, Eigen::Matrix3d::Identity()));
      worst_path = std::max(worst_path, max_abs_diff(path.transpose() * path, Eigen::Matrix3d::Identity()));
    }
  }
  CHECK(worst_run <= 12 * std::numeric_limits<double>::epsilon());
  CHECK(worst_path <= 16 * std::numeric_limits<double>::epsilon());
  CHECK_FALSE(chain.try_get<World, Arm1>(at_seconds(1.1)));  // before Odom -> Base's history
  CHECK(chain.latest_common_time<World, Tool>() == at_seconds(1.9));
}

// The chains of dynamic edges below run through the frames D0 -> D1 -> ... -> D10
// (dynamic_chain.hpp).

TEST_CASE("frame tree: the lanes of a run of dynamic edges compose in path order, for every run length") {
  // A run of n edges is interpolated in 1, 4, 8 or 16 lanes and composed by halves, the lanes
  // holding the edges in bit-reversed order: the runs D0 <- Dn (n = 1..10), D3 <- D10 and
  // D2 <- D9, both ways, against the product of the edges' own one-lane lookups and of Eigen's
  // interpolations.
  static_assert(rtf::detail::interpolation_lanes<double>(1) == 1 && rtf::detail::interpolation_lanes<double>(4) == 4 &&
                rtf::detail::interpolation_lanes<double>(5) == 8 && rtf::detail::interpolation_lanes<double>(9) == 16 &&
                rtf::detail::interpolation_lanes<float>(3) == 8 && rtf::detail::interpolation_lanes<float>(9) == 16);
  // Eight lanes: positions 0 4 2 6 1 5 3 7; with seven edges lane 7 (position 7) is the identity.
  static_assert(rtf::detail::edge_in_lane(0, 7, 8) == 0 && rtf::detail::edge_in_lane(1, 7, 8) == 4 &&
                rtf::detail::edge_in_lane(2, 7, 8) == 2 && rtf::detail::edge_in_lane(3, 7, 8) == 6 &&
                rtf::detail::edge_in_lane(4, 7, 8) == 1 && rtf::detail::edge_in_lane(6, 7, 8) == 3);
  // Five edges in eight lanes take positions 0 4 2 6 1 in lanes 0..4: edges 0 3 2 4 1.
  static_assert(rtf::detail::edge_in_lane(1, 5, 8) == 3 && rtf::detail::edge_in_lane(3, 5, 8) == 4 &&
                rtf::detail::edge_in_lane(4, 5, 8) == 1 && rtf::detail::lane_of_edge(1, 5, 8) == 4);
  using Long = rtf_test::DynamicChain<10>;
  std::mt19937_64 rng(58);
  Long chain;
  std::array<std::array<Eigen::Isometry3d, 2>, 10> poses;
  for (auto& edge : poses) edge = {random_isometry(rng), random_isometry(rng)};
  const auto set_entry = [&](std::size_t k) {
    const double s = 1.0 + 1.05 * double(k);  // edge e's entries at 1 + 0.01 e and 2.05 + 0.01 e
    for (std::size_t e = 0; e < 10; ++e)
      rtf_test::set_chain_edge(chain, e, poses[e][k], at_seconds(s + 0.01 * double(e)));
  };

  set_entry(0);
  set_entry(1);  // (the fractions at a stamp differ from edge to edge)
  const rtf::TimePoint stamp = at_seconds(1.6);
  std::array<Eigen::Matrix4d, 10> edge_alone, edge_expected;
  edge_alone[0] = chain.get<D0, D1>(stamp).matrix();
  edge_alone[1] = chain.get<D1, D2>(stamp).matrix();
  edge_alone[2] = chain.get<D2, D3>(stamp).matrix();
  edge_alone[3] = chain.get<D3, D4>(stamp).matrix();
  edge_alone[4] = chain.get<D4, D5>(stamp).matrix();
  edge_alone[5] = chain.get<D5, D6>(stamp).matrix();
  edge_alone[6] = chain.get<D6, D7>(stamp).matrix();
  edge_alone[7] = chain.get<D7, D8>(stamp).matrix();
  edge_alone[8] = chain.get<D8, D9>(stamp).matrix();
  edge_alone[9] = chain.get<D9, D10>(stamp).matrix();
  for (std::size_t e = 0; e < 10; ++e) {
    edge_expected[e] = eigen_interpolation(poses[e][0], poses[e][1], (1.6 - 1.0 - 0.01 * double(e)) / 1.05);
    CHECK(max_abs_diff(edge_alone[e], edge_expected[e]) < 1e-14);
  }
  const auto product = [&](std::size_t from, std::size_t to) {
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    for (std::size_t e = from; e < to; ++e) m = m * edge_expected[e];
    return m;
  };
  const std::array<Eigen::Matrix4d, 10> run = {chain.get<D0, D1>(stamp).matrix(), chain.get<D0, D2>(stamp).matrix(),
                                               chain.get<D0, D3>(stamp).matrix(), chain.get<D0, D4>(stamp).matrix(),
                                               chain.get<D0, D5>(stamp).matrix(), chain.get<D0, D6>(stamp).matrix(),
                                               chain.get<D0, D7>(stamp).matrix(), chain.get<D0, D8>(stamp).matrix(),
                                               chain.get<D0, D9>(stamp).matrix(), chain.get<D0, D10>(stamp).matrix()};
  for (std::size_t n = 1; n <= 10; ++n) {
    INFO("run of " << n << " edges");
    CHECK(max_abs_diff(run[n - 1], product(0, n)) < 1e-13);
  }
  CHECK(max_abs_diff(chain.get<D3, D10>(stamp).matrix(), product(3, 10)) < 1e-13);
  CHECK(max_abs_diff(chain.get<D10, D3>(stamp).matrix(), product(3, 10).inverse()) < 1e-13);
  CHECK(max_abs_diff(chain.get<D2, D9>(stamp).matrix(), product(2, 9)) < 1e-13);
  // A miss is reported for the first edge of the path that misses, whatever its lane: the
  // edges D5 -> D6 to D9 -> D10 begin at 1.05 s to 1.09 s, and at 1.045 s the first of them
  // on the path is named.
  const rtf::TimePoint early = at_seconds(1.045);
  CHECK(chain.try_get<D0, D4>(early));
  CHECK_FALSE(chain.try_get<D0, D10>(early));
  CHECK(message_of([&] { chain.get<D0, D10>(early); }).find("the edge D5 -> D6") != std::string::npos);
}

TEST_CASE("frame tree: a run of eight lanes gives its edges' own lookups, whatever bracket each edge is in") {
  // The runs of five to eight edges of doubles are read a slot at a time where the build has
  // AVX-512 (TransformHistory::reads_rows_as_vectors; tests/tree_rows builds this file so), as
  // values elsewhere. Seven edges of four-entry rings, each in another situation at the stamps
  // below: wrapped rings, stamps on an entry, on the oldest and the newest entry, a single
  // entry, irregular stamps that defeat the proportional guess, and stamps outside some
  // histories. The run D0 <- D7 and its inverse against the product of the edges' one-lane
  // lookups, and a miss where and only where one of those misses, naming the first such edge.
  using Seven = rtf_test::DynamicChain<7>;
  std::mt19937_64 rng(61);
  Seven run(rtf::History{4, std::chrono::seconds(100)});
  const auto insert = [&](std::size_t edge, const std::vector<double>& seconds) {
    for (double t : seconds) CHECK(rtf_test::set_chain_edge(run, edge, random_isometry(rng), at_seconds(t)));
  };
  insert(0, {0, 1, 2, 3, 4, 5, 6});  // kept: 3 4 5 6
  insert(1, {2, 3, 4, 5});
  insert(2, {1, 2.5, 4, 5});
  insert(3, {4});  // one entry
  insert(4, {2, 2.001, 2.002, 5.5});
  insert(5, {1.5, 3.25, 3.5, 6, 7, 8});                      // kept: 3.5 6 7 8
  insert(6, {2.5, 2.75, 3, 3.25, 3.5, 3.75, 4.25, 5, 5.5});  // kept: 3.75 4.25 5 5.5
  const char* const edge_names[] = {"D0 -> D1", "D1 -> D2", "D2 -> D3", "D3 -> D4", "D4 -> D5", "D5 -> D6", "D6 -> D7"};
  int compared = 0, missed = 0;
  const auto check_at = [&](double t) {
    INFO("at " << t << " s");
    const rtf::TimePoint at = at_seconds(t);
    const auto e0 = run.try_get<D0, D1>(at);
    const auto e1 = run.try_get<D1, D2>(at);
    const auto e2 = run.try_get<D2, D3>(at);
    const auto e3 = run.try_get<D3, D4>(at);
    const auto e4 = run.try_get<D4, D5>(at);
    const auto e5 = run.try_get<D5, D6>(at);
    const auto e6 = run.try_get<D6, D7>(at);
    const bool each[] = {bool(e0), bool(e1), bool(e2), bool(e3), bool(e4), bool(e5), bool(e6)};
    const auto whole = run.try_get<D0, D7>(at);
    const auto first_miss = std::find(std::begin(each), std::end(each), false);
    if (first_miss == std::end(each)) {
      REQUIRE(whole);
      const Eigen::Matrix4d product =
          e0->matrix() * e1->matrix() * e2->matrix() * e3->matrix() * e4->matrix() * e5->matrix() * e6->matrix();
      CHECK(max_abs_diff(whole->matrix(), product) < 1e-13);
      CHECK(max_abs_diff(run.get<D7, D0>(at).matrix(), product.inverse()) < 1e-13);
      ++compared;
    } else {
      CHECK_FALSE(whole);
      const std::string edge = edge_names[first_miss - std::begin(each)];
      CHECK(message_of([&] { run.get<D0, D7>(at); }).find("the edge " + edge + " holds") != std::string::npos);
      ++missed;
    }
  };
  check_at(4.0);  // D3 -> D4's single entry; entries of D0 -> D1, D1 -> D2 and D2 -> D3
  check_at(3.9);  // D3 -> D4 holds 4 s only
  CHECK(compared == 1);
  CHECK(missed == 1);
  insert(3, {3, 5});  // now 3 4 5
  for (double t : {3.8, 3.9999, 4.0, 4.0001, 4.3, 4.5, 5.0, 3.0, 3.6, 5.2, 2.9}) check_at(t);
  CHECK(compared == 8);  // 3.8 to 5 s (at 5 s the newest entry of D1 -> D2, D2 -> D3 and D3 -> D4)
  CHECK(missed == 5);    // and before D5 -> D6, before D6 -> D7, after D1 -> D2, before D0 -> D1
}

TEST_CASE("frame tree: dynamic edges of floats interpolate to float precision, alone and in a chain") {
  // The chain's lookup runs its three edges in eight float lanes, the lone edge in one.
  using FloatChain = rtf::FrameTree<rtf::DynamicEdge<World, Odom, float>, rtf::DynamicEdge<Odom, Base, float>,
                                    rtf::DynamicEdge<Base, Arm1, float>>;
  std::mt19937_64 rng(57);
  FloatChain chain;
  std::array<std::array<Eigen::Isometry3d, 2>, 3> poses;
  for (auto& edge : poses) {
    // Rounded to float first, so that both sides start from the same transforms.
    for (auto& pose : edge) pose = random_isometry(rng).cast<float>().cast<double>();
  }
  const std::array<double, 3> starts = {1.0, 1.2, 0.9};
  for (int k = 0; k < 2; ++k) {
    const auto as_float = [&](std::size_t e) { return poses[e][std::size_t(k)].cast<float>(); };
    chain.set(rtf::Transform<World, Odom, float>(as_float(0)), at_seconds(starts[0] + k));
    chain.set(rtf::Transform<Odom, Base, float>(as_float(1)), at_seconds(starts[1] + k));
    chain.set(rtf::Transform<Base, Arm1, float>(as_float(2)), at_seconds(starts[2] + k));
  }
  for (double s : {1.2, 1.5, 1.9}) {
    Eigen::Matrix4d expected = Eigen::Matrix4d::Identity();
    for (std::size_t e = 0; e < 3; ++e)
      expected = expected * eigen_interpolation(poses[e][0], poses[e][1], s - starts[e]);
    const Eigen::Matrix4d looked_up = chain.get<World, Arm1>(at_seconds(s)).matrix().cast<double>();
    CHECK(max_abs_diff(looked_up, expected) < 2e-5);
    const Eigen::Matrix4d lone = chain.get<Odom, Base>(at_seconds(s)).matrix().cast<double>();
    CHECK(max_abs_diff(lone, eigen_interpolation(poses[1][0], poses[1][1], s - starts[1])) < 1e-5);
    const Eigen::Matrix3f r = chain.get<World, Arm1>(at_seconds(s)).rotation().matrix();
    CHECK(max_abs_diff(Eigen::Matrix3d((r.transpose() * r).cast<double>()), Eigen::Matrix3d::Identity()) <
          8 * std::numeric_limits<float>::epsilon());
  }
  // At an entry's stamp the edge is that entry (through its quaternion, as every entry is kept).
  const Eigen::Matrix4d at_entry = chain.get<Odom, Base>(at_seconds(2.2)).matrix().cast<double>();
  CHECK(max_abs_diff(at_entry, poses[1][1].matrix()) < 4 * std::numeric_limits<float>::epsilon());
}

TEST_CASE("frame tree: the bracket of a stamp is found however irregular the stamps") {
  // 600 entries with gaps from 1 ns to 10 ms, some bursts, some pauses: the proportional
  // guess is often wrong and the bisection must finish the search. Entry i is a translation
  // by i along x, so an interpolated x tells which two entries were used, and where.
  using Track = rtf::FrameTree<rtf::DynamicEdge<World, Base>>;
  Track track(rtf::History{1024, std::chrono::seconds(0)});
  std::mt19937_64 rng(56);
  std::uniform_int_distribution<std::int64_t> gap(1, 10000000);
  std::vector<std::int64_t> stamps;
  std::int64_t ns = 1000;
  for (int i = 0; i < 600; ++i) {
    ns += i % 97 < 50 ? gap(rng) / 10000 + 1 : gap(rng);  // bursts of near-equal stamps, then pauses
    stamps.push_back(ns);
    REQUIRE(track.set(
        rtf::Transform<World, Base>(rtf::Rotation<World, Base>::identity(), rtf::Vector<World>(double(i), 0, 0)),
        rtf::TimePoint(std::chrono::nanoseconds(ns))));
  }
  std::uniform_int_distribution<std::size_t> entry(0, stamps.size() - 2);
  for (int q = 0; q < 5000; ++q) {
    const std::size_t i = entry(rng);
    const std::int64_t span = stamps[i + 1] - stamps[i];
    const std::int64_t at = stamps[i] + std::uniform_int_distribution<std::int64_t>(0, span - 1)(rng);
    const double x = track.get<World, Base>(rtf::TimePoint(std::chrono::nanoseconds(at))).translation().x();
    CHECK(std::abs(x - (double(i) + double(at - stamps[i]) / double(span))) < 1e-12);
  }
  // The newest and the oldest stamps are entries, not interpolations.
  CHECK(track.get<World, Base>(rtf::TimePoint(std::chrono::nanoseconds(stamps.back()))).translation().x() == 599.0);
  CHECK(track.get<World, Base>(rtf::TimePoint(std::chrono::nanoseconds(stamps.front()))).translation().x() == 0.0);
}
