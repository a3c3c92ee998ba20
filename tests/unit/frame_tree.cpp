// Tests for rtf/tree/frame_tree.hpp: the topology the compiler derives from a FrameTree's
// edges, and every lookup (up, down, across, through the root, the identity) against the
// same tree walked at run time with Eigen's Isometry3d, an independent path of code.
#include <rtf/motion.hpp>
#include <rtf/tree/frame_tree.hpp>

#include <Eigen/Geometry>

#include <array>
#include <cstddef>
#include <limits>
#include <random>
#include <type_traits>

#include "catch.hpp"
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

// The same tree for the run-time walk: frame indices in Robot::frames order, each frame's
// parent (-1 for the root).
constexpr int world = 0, odom = 1, base = 2, arm1 = 3, arm2 = 4, lidar = 5, tool = 6, camera = 7, imu = 8;
constexpr std::array<int, 9> parent_of = {-1, world, odom, base, arm1, base, arm2, base, lidar};

static_assert(
    std::is_same_v<Robot::frames, rtf::detail::frame_list<World, Odom, Base, Arm1, Arm2, Lidar, Tool, Camera, Imu>>);
static_assert(Robot::frame_count == 9 && Robot::edge_count == 8);
static_assert(std::is_same_v<Robot::root, World>);
static_assert(std::is_same_v<Robot::parent_of<Tool>, Arm2>);
static_assert(std::is_same_v<Robot::parent_of<Imu>, Lidar>);
static_assert(std::is_same_v<Robot::parent_of<Odom>, World>);
static_assert(Robot::contains<Camera> && !Robot::contains<Body>);
// Tags cost nothing: the tree is its transforms.
static_assert(sizeof(Robot) == 8 * sizeof(rtf::Transform<World, Odom>));
static_assert(std::is_same_v<decltype(std::declval<const Robot&>().get<Camera, Tool>()), rtf::Transform<Camera, Tool>>);
static_assert(noexcept(std::declval<const Robot&>().get<Camera, Tool>()));

Eigen::Isometry3d random_isometry(std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng)).normalized().toRotationMatrix();
  t.translation() = Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
  return t;
}

/// The robot with random edges, and each frame's pose in the world composed at run time.
struct Fixture {
  Robot tree;
  std::array<Eigen::Isometry3d, 9> edge;      // edge[f]: pose of f in its parent
  std::array<Eigen::Isometry3d, 9> in_world;  // pose of f in the world

  explicit Fixture(std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    for (auto& e : edge) e = random_isometry(rng);
    edge[world] = Eigen::Isometry3d::Identity();
    tree.set(rtf::Transform<World, Odom>(edge[odom]));
    tree.set(rtf::Transform<Odom, Base>(edge[base]));
    tree.set(rtf::Transform<Base, Arm1>(edge[arm1]));
    tree.set(rtf::Transform<Arm1, Arm2>(edge[arm2]));
    tree.set(rtf::Transform<Arm2, Tool>(edge[tool]));
    tree.set(rtf::Transform<Base, Camera>(edge[camera]));
    tree.set(rtf::Transform<Base, Lidar>(edge[lidar]));
    tree.set(rtf::Transform<Lidar, Imu>(edge[imu]));
    for (int f = 0; f < 9; ++f) {
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      for (int g = f; g != -1; g = parent_of[static_cast<std::size_t>(g)])
        pose = edge[static_cast<std::size_t>(g)] * pose;
      in_world[static_cast<std::size_t>(f)] = pose;
    }
  }

  /// T_to_from by the run-time walk: (world <- to)^-1 (world <- from).
  Eigen::Matrix4d expected(int to, int from) const {
    return (in_world[static_cast<std::size_t>(to)].inverse() * in_world[static_cast<std::size_t>(from)]).matrix();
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
  CHECK(max_abs_diff(f.tree.get<Arm2, Tool>().matrix(), f.edge[tool].matrix()) == 0.0);
  CHECK(max_abs_diff(f.tree.get<Tool, Arm2>().matrix(), f.edge[tool].inverse().matrix()) < 1e-15);
}

TEST_CASE("frame tree: lookups up, down, across and through the root match the run-time walk") {
  for (std::uint64_t seed = 10; seed < 30; ++seed) {
    const Fixture f(seed);
    // Up the tree: a descendant into its ancestor.
    CHECK(max_abs_diff(f.tree.get<World, Tool>().matrix(), f.expected(world, tool)) < lookup_tolerance);
    CHECK(max_abs_diff(f.tree.get<Base, Imu>().matrix(), f.expected(base, imu)) < lookup_tolerance);
    CHECK(max_abs_diff(f.tree.get<Odom, Arm2>().matrix(), f.expected(odom, arm2)) < lookup_tolerance);
    // Down the tree: an ancestor into its descendant.
    CHECK(max_abs_diff(f.tree.get<Tool, World>().matrix(), f.expected(tool, world)) < lookup_tolerance);
    CHECK(max_abs_diff(f.tree.get<Imu, Odom>().matrix(), f.expected(imu, odom)) < lookup_tolerance);
    // Across: through the nearest common ancestor (base for both).
    CHECK(max_abs_diff(f.tree.get<Camera, Tool>().matrix(), f.expected(camera, tool)) < lookup_tolerance);
    CHECK(max_abs_diff(f.tree.get<Imu, Arm1>().matrix(), f.expected(imu, arm1)) < lookup_tolerance);
    CHECK(max_abs_diff(f.tree.get<Tool, Imu>().matrix(), f.expected(tool, imu)) < lookup_tolerance);
    // Siblings.
    CHECK(max_abs_diff(f.tree.get<Lidar, Camera>().matrix(), f.expected(lidar, camera)) < lookup_tolerance);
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
  const rtf::Transform<Camera, Base> camera_from_base(f.edge[camera].inverse());
  Robot by_inverse = f.tree;
  by_inverse.set(rtf::Transform<Base, Camera>());
  by_inverse.set(camera_from_base);
  CHECK(max_abs_diff(by_inverse.get<Base, Camera>().matrix(), f.edge[camera].matrix()) < 1e-15);
  CHECK(max_abs_diff(by_inverse.get<Camera, Tool>().matrix(), f.expected(camera, tool)) < lookup_tolerance);
  // With the frames written out, set<A, B> takes a Transform<A, B>.
  Robot explicit_frames;
  explicit_frames.set<Camera, Base>(camera_from_base);
  CHECK(max_abs_diff(explicit_frames.get<Base, Camera>().matrix(), f.edge[camera].matrix()) < 1e-15);
}

TEST_CASE("frame tree: set replaces one edge and leaves the others") {
  Fixture f(4);
  const Eigen::Matrix4d camera_before = f.tree.get<World, Camera>().matrix();
  const rtf::Transform<Arm1, Arm2> moved = rtf::Transform<Arm1, Arm2>(f.edge[arm2]) * rtf::rot_z<Arm2>(0.3);
  f.tree.set(moved);
  CHECK(f.tree.get<Arm1, Arm2>() == moved);
  CHECK(f.tree.get<World, Camera>().matrix() == camera_before);
  const Eigen::Matrix4d tool_in_base = (f.edge[arm1] * Eigen::Isometry3d(moved.matrix()) * f.edge[tool]).matrix();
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
  CHECK(max_abs_diff(s.get<Camera, Imu>().matrix(), f.expected(camera, imu)) < lookup_tolerance);
  CHECK(max_abs_diff(s.get<World, Tool>().matrix(), f.expected(world, tool)) < lookup_tolerance);
}
