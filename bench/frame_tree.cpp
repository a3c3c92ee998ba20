// bench/frame_tree.cpp: rtf::FrameTree against tf2::BufferCore (libtf2-dev), the frame tree of
// ROS, on the same 7-edge chain: a static lookup, an interpolated lookup at stamps between
// the entries of every edge, and inserts; and a UR5's forward kinematics by DH links in a
// FrameTree against KDL's ChainFkSolverPos_recursive (liborocos-kdl-dev). The peers are
// optional: without one its comparison is left out.
#include <rtf/rtf.hpp>
#include <rtf/tree/frame_tree.hpp>

#include <benchmark/benchmark.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#if defined(RTF_BENCH_HAVE_TF2)
#include <geometry_msgs/TransformStamped.h>
#include <tf2/buffer_core.h>
#endif
#if defined(RTF_BENCH_HAVE_KDL)
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>
#endif

#include "ratio_reporter.hpp"

namespace {

RTF_FRAME(C0);
RTF_FRAME(C1);
RTF_FRAME(C2);
RTF_FRAME(C3);
RTF_FRAME(C4);
RTF_FRAME(C5);
RTF_FRAME(C6);
RTF_FRAME(C7);

using StaticChain = rtf::FrameTree<rtf::Edge<C0, C1>, rtf::Edge<C1, C2>, rtf::Edge<C2, C3>, rtf::Edge<C3, C4>,
                                   rtf::Edge<C4, C5>, rtf::Edge<C5, C6>, rtf::Edge<C6, C7>>;
using MovingChain = rtf::FrameTree<rtf::DynamicEdge<C0, C1>, rtf::DynamicEdge<C1, C2>, rtf::DynamicEdge<C2, C3>,
                                   rtf::DynamicEdge<C3, C4>, rtf::DynamicEdge<C4, C5>, rtf::DynamicEdge<C5, C6>,
                                   rtf::DynamicEdge<C6, C7>>;

constexpr int entries = 100;                            // stamped transforms per dynamic edge
constexpr std::int64_t step_ns = 10000000;              // 10 ms apart
constexpr std::int64_t start_ns = 1700000000000000000;  // a realistic epoch time

/// Edge k's transform at entry i: a turn about a tilted axis and a translation, both varying.
Eigen::Isometry3d edge_pose(int k, int i) {
  const double a = 0.1 * (k + 1) + 0.01 * i;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(a, Eigen::Vector3d(1, 2, 3 + k).normalized()).toRotationMatrix();
  t.translation() = Eigen::Vector3d(0.1 * k, 0.2 + 0.001 * i, 0.05 * k);
  return t;
}

rtf::TimePoint stamp_at(std::int64_t ns) { return rtf::TimePoint(std::chrono::nanoseconds(ns)); }

/// 64 query stamps strictly between entries, spread over the history.
std::vector<std::int64_t> query_stamps() {
  std::vector<std::int64_t> q;
  for (int i = 0; i < 64; ++i) q.push_back(start_ns + (i % (entries - 1)) * step_ns + step_ns / 3 + i * 7919);
  return q;
}

template <class Tree, class Set>
void fill(Tree& tree, Set&& set) {
  for (int i = 0; i < entries; ++i) {
    const rtf::TimePoint s = stamp_at(start_ns + i * step_ns);
    set(tree, s, i);
  }
}

StaticChain& static_chain() {
  static StaticChain tree = [] {
    StaticChain t;
    t.set(rtf::Transform<C0, C1>(edge_pose(0, 0)));
    t.set(rtf::Transform<C1, C2>(edge_pose(1, 0)));
    t.set(rtf::Transform<C2, C3>(edge_pose(2, 0)));
    t.set(rtf::Transform<C3, C4>(edge_pose(3, 0)));
    t.set(rtf::Transform<C4, C5>(edge_pose(4, 0)));
    t.set(rtf::Transform<C5, C6>(edge_pose(5, 0)));
    t.set(rtf::Transform<C6, C7>(edge_pose(6, 0)));
    return t;
  }();
  return tree;
}

MovingChain& moving_chain() {
  static MovingChain tree = [] {
    MovingChain t;
    fill(t, [](MovingChain& m, rtf::TimePoint s, int i) {
      m.set(rtf::Transform<C0, C1>(edge_pose(0, i)), s);
      m.set(rtf::Transform<C1, C2>(edge_pose(1, i)), s);
      m.set(rtf::Transform<C2, C3>(edge_pose(2, i)), s);
      m.set(rtf::Transform<C3, C4>(edge_pose(3, i)), s);
      m.set(rtf::Transform<C4, C5>(edge_pose(4, i)), s);
      m.set(rtf::Transform<C5, C6>(edge_pose(5, i)), s);
      m.set(rtf::Transform<C6, C7>(edge_pose(6, i)), s);
    });
    return t;
  }();
  return tree;
}

void tree_static_lookup_rtf(benchmark::State& state) {
  const StaticChain& tree = static_chain();
  for (auto _ : state) {
    auto t = tree.get<C0, C7>();
    benchmark::DoNotOptimize(t);
  }
}
BENCHMARK(tree_static_lookup_rtf);

void tree_interpolated_lookup_rtf(benchmark::State& state) {
  const MovingChain& tree = moving_chain();
  const std::vector<std::int64_t> q = query_stamps();
  std::size_t i = 0;
  for (auto _ : state) {
    auto t = tree.get<C0, C7>(stamp_at(q[i++ & 63]));
    benchmark::DoNotOptimize(t);
  }
}
BENCHMARK(tree_interpolated_lookup_rtf);

void tree_insert_rtf(benchmark::State& state) {
  using One = rtf::FrameTree<rtf::DynamicEdge<C0, C1>>;
  One tree(rtf::History{4096, std::chrono::seconds(10)});
  std::array<rtf::Transform<C0, C1>, 64> poses;
  for (int i = 0; i < 64; ++i) poses[std::size_t(i)] = rtf::Transform<C0, C1>(edge_pose(0, i));
  std::int64_t ns = start_ns;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tree.set(poses[std::size_t(ns & 63)], stamp_at(ns)));
    ns += 2500000;  // 400 Hz: 4000 entries in the 10 s both keep
  }
}
BENCHMARK(tree_insert_rtf);

#if defined(RTF_BENCH_HAVE_TF2)
const char* const names[] = {"c0", "c1", "c2", "c3", "c4", "c5", "c6", "c7"};

ros::Time ros_time(std::int64_t ns) {
  return ros::Time(static_cast<std::uint32_t>(ns / 1000000000), static_cast<std::uint32_t>(ns % 1000000000));
}

geometry_msgs::TransformStamped message(int k, const Eigen::Isometry3d& pose, std::int64_t ns) {
  geometry_msgs::TransformStamped m;
  m.header.frame_id = names[k];
  m.child_frame_id = names[k + 1];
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

void tree_static_lookup_tf2(benchmark::State& state) {
  tf2::BufferCore buffer;
  for (int k = 0; k < 7; ++k) buffer.setTransform(message(k, edge_pose(k, 0), 0), "bench", true);
  for (auto _ : state) {
    auto t = buffer.lookupTransform("c0", "c7", ros::Time(0));
    benchmark::DoNotOptimize(t);
  }
}
BENCHMARK(tree_static_lookup_tf2);

void tree_interpolated_lookup_tf2(benchmark::State& state) {
  tf2::BufferCore buffer(ros::Duration(100.0));
  for (int i = 0; i < entries; ++i) {
    for (int k = 0; k < 7; ++k) buffer.setTransform(message(k, edge_pose(k, i), start_ns + i * step_ns), "bench");
  }
  const std::vector<std::int64_t> q = query_stamps();
  std::size_t i = 0;
  for (auto _ : state) {
    auto t = buffer.lookupTransform("c0", "c7", ros_time(q[i++ & 63]));
    benchmark::DoNotOptimize(t);
  }
}
BENCHMARK(tree_interpolated_lookup_tf2);

void tree_insert_tf2(benchmark::State& state) {
  tf2::BufferCore buffer(ros::Duration(10.0));
  std::array<geometry_msgs::TransformStamped, 64> messages;
  for (int i = 0; i < 64; ++i) messages[std::size_t(i)] = message(0, edge_pose(0, i), 0);
  std::int64_t ns = start_ns;
  for (auto _ : state) {
    geometry_msgs::TransformStamped& m = messages[std::size_t(ns & 63)];
    m.header.stamp = ros_time(ns);
    benchmark::DoNotOptimize(buffer.setTransform(m, "bench"));
    ns += 2500000;
  }
}
BENCHMARK(tree_insert_tf2);
#endif

// A UR5 (Universal Robots' DH table) at changing joint angles: its six links set in a
// FrameTree in one call and the tool's pose looked up, against KDL's recursive solver.
RTF_FRAME(L0);
RTF_FRAME(L1);
RTF_FRAME(L2);
RTF_FRAME(L3);
RTF_FRAME(L4);
RTF_FRAME(L5);
RTF_FRAME(L6);
using Ur5 = rtf::FrameTree<rtf::Edge<L0, L1>, rtf::Edge<L1, L2>, rtf::Edge<L2, L3>, rtf::Edge<L3, L4>,
                           rtf::Edge<L4, L5>, rtf::Edge<L5, L6>>;
constexpr double half_pi = 1.5707963267948966;
constexpr double ur5_d[6] = {0.089159, 0, 0, 0.10915, 0.09465, 0.0823};
constexpr double ur5_a[6] = {0, -0.425, -0.39225, 0, 0, 0};
constexpr double ur5_alpha[6] = {half_pi, 0, 0, half_pi, -half_pi, 0};

std::vector<std::array<double, 6>> joint_samples() {
  std::vector<std::array<double, 6>> q(64);
  for (int i = 0; i < 64; ++i) {
    for (int j = 0; j < 6; ++j) q[std::size_t(i)][std::size_t(j)] = std::sin(0.37 * i + 1.3 * j);
  }
  return q;
}

void dh_forward_kinematics_rtf(benchmark::State& state) {
  Ur5 arm;
  const rtf::DhLink<L0, L1> l1(ur5_d[0], ur5_a[0], ur5_alpha[0]);
  const rtf::DhLink<L1, L2> l2(ur5_d[1], ur5_a[1], ur5_alpha[1]);
  const rtf::DhLink<L2, L3> l3(ur5_d[2], ur5_a[2], ur5_alpha[2]);
  const rtf::DhLink<L3, L4> l4(ur5_d[3], ur5_a[3], ur5_alpha[3]);
  const rtf::DhLink<L4, L5> l5(ur5_d[4], ur5_a[4], ur5_alpha[4]);
  const rtf::DhLink<L5, L6> l6(ur5_d[5], ur5_a[5], ur5_alpha[5]);
  const auto q = joint_samples();
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& j = q[i++ & 63];
    arm.set(l1(j[0]), l2(j[1]), l3(j[2]), l4(j[3]), l5(j[4]), l6(j[5]));
    auto tool = arm.get<L0, L6>();
    benchmark::DoNotOptimize(tool);
  }
}
BENCHMARK(dh_forward_kinematics_rtf);

#if defined(RTF_BENCH_HAVE_KDL)
void dh_forward_kinematics_kdl(benchmark::State& state) {
  KDL::Chain chain;
  for (int k = 0; k < 6; ++k) {
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame::DH(ur5_a[k], ur5_alpha[k], ur5_d[k], 0)));
  }
  KDL::ChainFkSolverPos_recursive solver(chain);
  KDL::JntArray joints(6);
  KDL::Frame tool;
  const auto q = joint_samples();
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& j = q[i++ & 63];
    for (unsigned k = 0; k < 6; ++k) joints(k) = j[k];
    benchmark::DoNotOptimize(solver.JntToCart(joints, tool));
    benchmark::DoNotOptimize(tool);
  }
}
BENCHMARK(dh_forward_kinematics_kdl);
#endif

const bool registered = [] {
#if defined(RTF_BENCH_HAVE_TF2)
  rtf_bench::compare("tree_static_lookup_rtf", "tree_static_lookup_tf2");
  rtf_bench::compare("tree_interpolated_lookup_rtf", "tree_interpolated_lookup_tf2");
  rtf_bench::compare("tree_insert_rtf", "tree_insert_tf2");
#endif
#if defined(RTF_BENCH_HAVE_KDL)
  rtf_bench::compare("dh_forward_kinematics_rtf", "dh_forward_kinematics_kdl");
#endif
  return true;
}();

}  // namespace
