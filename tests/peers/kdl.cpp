// rtf/dh.hpp against KDL (Orocos Kinematics and Dynamics Library), the forward kinematics
// most ROS arms are computed with: single links against KDL::Frame::DH and
// KDL::Frame::DH_Craig1989, and whole arms against KDL::ChainFkSolverPos_recursive.
#include <rtf/dh.hpp>

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>

#include <array>
#include <cmath>
#include <random>

#include "catch.hpp"
#include "robots.hpp"
#include "rtf_test.hpp"

using namespace rtf_test;

namespace {

Eigen::Matrix4d matrix_of(const KDL::Frame& f) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m(i, j) = f.M(i, j);
    m(i, 3) = f.p(i);
  }
  return m;
}

/// The arm as a KDL chain of revolute joints about z, each segment a standard DH frame.
KDL::Chain kdl_chain(const std::array<DhRow, 6>& table) {
  KDL::Chain chain;
  for (const DhRow& l : table) {
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame::DH(l.a, l.alpha, l.d, l.theta_offset)));
  }
  return chain;
}

Eigen::Matrix4d kdl_forward(const std::array<DhRow, 6>& table, const Joints& q) {
  const KDL::Chain chain = kdl_chain(table);
  KDL::ChainFkSolverPos_recursive solver(chain);
  KDL::JntArray joints(6);
  for (unsigned i = 0; i < 6; ++i) joints(i) = q[i];
  KDL::Frame tool;
  REQUIRE(solver.JntToCart(joints, tool) >= 0);
  return matrix_of(tool);
}

}  // namespace

TEST_CASE("dh and modified_dh equal KDL's Frame::DH and Frame::DH_Craig1989 on every link") {
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<double> angle(-pi, pi), length(-2.0, 2.0);
  for (int i = 0; i < 1000; ++i) {
    const double theta = angle(rng), d = length(rng), a = length(rng), alpha = angle(rng);
    CHECK(max_abs_diff(rtf::dh<L0, L1>(theta, d, a, alpha).matrix(), matrix_of(KDL::Frame::DH(a, alpha, d, theta))) <
          1e-15);
    CHECK(max_abs_diff(rtf::modified_dh<L0, L1>(alpha, a, theta, d).matrix(),
                       matrix_of(KDL::Frame::DH_Craig1989(a, alpha, d, theta))) < 1e-15);
  }
}

TEST_CASE("UR5 and PUMA 560 forward kinematics equal KDL's ChainFkSolverPos_recursive") {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> joint(-pi, pi);
  for (int i = 0; i < 200; ++i) {
    Joints q;
    for (double& x : q) x = joint(rng);
    CHECK(max_abs_diff(standard_chain(ur5, q).matrix(), kdl_forward(ur5, q)) < 1e-12);
    CHECK(max_abs_diff(standard_chain(puma560, q).matrix(), kdl_forward(puma560, q)) < 1e-12);
  }
}

TEST_CASE("PUMA 560 in Craig's convention equals the product of KDL's DH_Craig1989 frames") {
  std::mt19937_64 rng(43);
  std::uniform_real_distribution<double> joint(-pi, pi);
  for (int i = 0; i < 200; ++i) {
    Joints q;
    for (double& x : q) x = joint(rng);
    KDL::Frame kdl = KDL::Frame::Identity();
    for (std::size_t k = 0; k < 6; ++k) {
      const ModifiedDhRow& l = puma560_modified[k];
      kdl = kdl * KDL::Frame::DH_Craig1989(l.a, l.alpha, l.d, q[k] + l.theta_offset);
    }
    const rtf::Transform<L0, L6> chain = modified_chain(puma560_modified, q);
    CHECK(max_abs_diff(chain.matrix(), matrix_of(kdl)) < 1e-12);
  }
}
