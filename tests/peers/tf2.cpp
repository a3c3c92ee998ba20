// rtf::FrameTree against tf2::BufferCore (ROS's transform library) on the same tree, the
// same stamped transforms (inserted out of order) and the same lookups: static and dynamic
// edges, interpolation between stamps, tf2's "latest common time", and the stamps both
// refuse.
#include <rtf/tree/frame_tree.hpp>

#include <geometry_msgs/TransformStamped.h>
#include <tf2/buffer_core.h>
#include <tf2/exceptions.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "catch.hpp"
#include "dynamic_chain.hpp"
#include "rtf_test.hpp"

using namespace rtf_test;

namespace {

RTF_FRAME(Odom);
RTF_FRAME(Arm1);
RTF_FRAME(Arm2);

using Tree = rtf::FrameTree<rtf::Edge<World, Odom>, rtf::DynamicEdge<Odom, Base>, rtf::Edge<Base, Camera>,
                            rtf::DynamicEdge<Base, Arm1>, rtf::DynamicEdge<Arm1, Arm2>>;

ros::Time ros_time(std::int64_t ns) {
  return ros::Time(static_cast<std::uint32_t>(ns / 1000000000), static_cast<std::uint32_t>(ns % 1000000000));
}
rtf::TimePoint rtf_time(std::int64_t ns) { return rtf::TimePoint(std::chrono::nanoseconds(ns)); }

geometry_msgs::TransformStamped message(const std::string& parent, const std::string& child,
                                        const Eigen::Isometry3d& pose, std::int64_t ns) {
  geometry_msgs::TransformStamped m;
  m.header.frame_id = parent;
  m.child_frame_id = child;
  m.header.stamp = ros_time(ns);
  const Eigen::Quaterniond q(pose.linear());
  m.transform.rotation.w = q.w();
  m.transform.rotation.x = q.x();
  m.transform.rotation.y = q.y();
  m.transform.rotation.z = q.z();
  m.transform.translation.x = pose.translation().x();
  m.transform.translation.y = pose.translation().y();
  m.transform.translation.z = pose.translation().z();
  return m;
}

Eigen::Matrix4d matrix_of(const geometry_msgs::TransformStamped& m) {
  const auto& r = m.transform.rotation;
  const auto& t = m.transform.translation;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::Quaterniond(r.w, r.x, r.y, r.z).toRotationMatrix();
  pose.translation() = Eigen::Vector3d(t.x, t.y, t.z);
  return pose.matrix();
}

/// Both libraries holding the same tree: static edges once, each dynamic edge at 40 stamps
/// of its own, inserted in a shuffled order.
struct Twins {
  Tree tree;
  tf2::BufferCore buffer{ros::Duration(100.0)};
  std::int64_t first = 0, last = 0;  // the range every dynamic edge covers

  explicit Twins(std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    const auto add_static = [&](const std::string& parent, const std::string& child, const Eigen::Isometry3d& pose) {
      buffer.setTransform(message(parent, child, pose, 0), "rtf test", true);
    };
    const Eigen::Isometry3d world_odom = random_isometry(rng), base_camera = random_isometry(rng);
    tree.set(rtf::Transform<World, Odom>(world_odom));
    add_static("World", "Odom", world_odom);
    tree.set(rtf::Transform<Base, Camera>(base_camera));
    add_static("Base", "Camera", base_camera);

    std::uniform_int_distribution<std::int64_t> jitter(0, 200000000);  // up to 0.2 s
    first = 0;
    last = INT64_MAX;
    for (int edge = 0; edge < 3; ++edge) {
      std::vector<std::int64_t> stamps;
      std::int64_t t = 1700000000000000000 + jitter(rng);
      for (int i = 0; i < 40; ++i, t += 50000000 + jitter(rng)) stamps.push_back(t);
      first = std::max(first, stamps.front());
      last = std::min(last, stamps.back());
      std::shuffle(stamps.begin(), stamps.end(), rng);
      for (std::int64_t s : stamps) {
        const Eigen::Isometry3d pose = random_isometry(rng);
        if (edge == 0) {
          REQUIRE(tree.set(rtf::Transform<Odom, Base>(pose), rtf_time(s)));
          buffer.setTransform(message("Odom", "Base", pose, s), "rtf test");
        } else if (edge == 1) {
          REQUIRE(tree.set(rtf::Transform<Base, Arm1>(pose), rtf_time(s)));
          buffer.setTransform(message("Base", "Arm1", pose, s), "rtf test");
        } else {
          REQUIRE(tree.set(rtf::Transform<Arm1, Arm2>(pose), rtf_time(s)));
          buffer.setTransform(message("Arm1", "Arm2", pose, s), "rtf test");
        }
      }
    }
  }
};

}  // namespace

TEST_CASE("frame tree: lookups at stamps between the entries equal tf2::BufferCore's") {
  for (std::uint64_t seed = 60; seed < 65; ++seed) {
    Twins twins(seed);
    std::mt19937_64 rng(seed);
    std::uniform_int_distribution<std::int64_t> within(twins.first, twins.last);
    for (int i = 0; i < 100; ++i) {
      const std::int64_t s = within(rng);
      CHECK(max_abs_diff(twins.tree.get<Camera, Arm2>(rtf_time(s)).matrix(),
                         matrix_of(twins.buffer.lookupTransform("Camera", "Arm2", ros_time(s)))) < 1e-12);
      CHECK(max_abs_diff(twins.tree.get<World, Arm1>(rtf_time(s)).matrix(),
                         matrix_of(twins.buffer.lookupTransform("World", "Arm1", ros_time(s)))) < 1e-12);
      CHECK(max_abs_diff(twins.tree.get<Arm2, Odom>(rtf_time(s)).matrix(),
                         matrix_of(twins.buffer.lookupTransform("Arm2", "Odom", ros_time(s)))) < 1e-12);
    }
  }
}

TEST_CASE("frame tree: the latest common time and static lookups equal tf2::BufferCore's") {
  Twins twins(70);
  CHECK(max_abs_diff(twins.tree.get<Camera, Arm2>().matrix(),
                     matrix_of(twins.buffer.lookupTransform("Camera", "Arm2", ros::Time(0)))) < 1e-12);
  CHECK(max_abs_diff(twins.tree.get<Camera, Odom>().matrix(),
                     matrix_of(twins.buffer.lookupTransform("Camera", "Odom", ros::Time(0)))) < 1e-12);
  CHECK(max_abs_diff(twins.tree.get<World, Odom>().matrix(),
                     matrix_of(twins.buffer.lookupTransform("World", "Odom", ros::Time(0)))) < 1e-12);
  const std::int64_t latest = twins.tree.latest_common_time<Camera, Arm2>()->time_since_epoch().count();
  CHECK(ros_time(latest) == twins.buffer.lookupTransform("Camera", "Arm2", ros::Time(0)).header.stamp);
}

TEST_CASE("frame tree: tf2::BufferCore and rtf both refuse a stamp outside an edge's history") {
  Twins twins(71);
  for (std::int64_t s : {twins.first - 300000000, twins.last + 300000000}) {
    CHECK_FALSE(twins.tree.try_get<Camera, Arm2>(rtf_time(s)));
    bool tf2_refused = false;
    try {
      (void)twins.buffer.lookupTransform("Camera", "Arm2", ros_time(s));
    } catch (const tf2::TransformException&) {
      tf2_refused = true;
    }
    CHECK(tf2_refused);
  }
}

namespace {

// A run of seven dynamic edges D0 -> D1 -> ... -> D7 (dynamic_chain.hpp), the bench's
// interpolated lookup: eight lanes, read a slot at a time where the build has AVX-512
// (tests/tree_rows builds this file so).
using Run = DynamicChain<7>;

}  // namespace

TEST_CASE("frame tree: a run of seven dynamic edges equals tf2::BufferCore's, both ways") {
  std::mt19937_64 rng(72);
  Run run(rtf::History{64, std::chrono::seconds(100)});
  tf2::BufferCore buffer{ros::Duration(100.0)};
  const std::string names[] = {"D0", "D1", "D2", "D3", "D4", "D5", "D6", "D7"};
  std::uniform_int_distribution<std::int64_t> jitter(0, 200000000);  // up to 0.2 s
  std::int64_t first = 0, last = INT64_MAX;
  for (std::size_t edge = 0; edge < 7; ++edge) {
    // 80 stamps an edge in rings of 64: the first 16 are dropped, and the rings wrap.
    std::vector<std::int64_t> stamps;
    std::int64_t t = 1700000000000000000 + jitter(rng);
    for (int i = 0; i < 80; ++i, t += 50000000 + jitter(rng)) stamps.push_back(t);
    first = std::max(first, stamps[16]);
    last = std::min(last, stamps.back());
    for (std::int64_t s : stamps) {
      const Eigen::Isometry3d pose = random_isometry(rng);
      REQUIRE(set_chain_edge(run, edge, pose, rtf_time(s)));
      buffer.setTransform(message(names[edge], names[edge + 1], pose, s), "rtf test");
    }
  }
  std::uniform_int_distribution<std::int64_t> within(first, last);
  for (int i = 0; i < 300; ++i) {
    const std::int64_t s = within(rng);
    CHECK(max_abs_diff(run.get<D0, D7>(rtf_time(s)).matrix(),
                       matrix_of(buffer.lookupTransform("D0", "D7", ros_time(s)))) < 1e-12);
    CHECK(max_abs_diff(run.get<D7, D0>(rtf_time(s)).matrix(),
                       matrix_of(buffer.lookupTransform("D7", "D0", ros_time(s)))) < 1e-12);
    CHECK(max_abs_diff(run.get<D2, D6>(rtf_time(s)).matrix(),
                       matrix_of(buffer.lookupTransform("D2", "D6", ros_time(s)))) < 1e-12);
  }
}
