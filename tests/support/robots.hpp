// tests/support/robots.hpp: published Denavit-Hartenberg tables of two arms, the inputs of the
// DH tests (tests/unit/dh.cpp) and of their cross-check against KDL (tests/peers/kdl.cpp), and
// their forward kinematics by rtf's links.
#pragma once

#include <rtf/dh.hpp>

#include <array>

namespace rtf_test {

RTF_FRAME(L0);
RTF_FRAME(L1);
RTF_FRAME(L2);
RTF_FRAME(L3);
RTF_FRAME(L4);
RTF_FRAME(L5);
RTF_FRAME(L6);

using Joints = std::array<double, 6>;

/// One link's parameters, in the order of the convention that reads them.
struct DhRow {
  double theta_offset;  // added to the joint variable
  double d;
  double a;
  double alpha;
};

inline constexpr double half_pi = 1.5707963267948966192313216916397514;

/// Universal Robots UR5, standard DH (Universal Robots' published table; also Hawkins,
/// "Analytic Inverse Kinematics for the Universal Robots UR-5/UR-10 Arms", 2013).
inline constexpr std::array<DhRow, 6> ur5 = {{
    {0, 0.089159, 0, half_pi},
    {0, 0, -0.425, 0},
    {0, 0, -0.39225, 0},
    {0, 0.10915, 0, half_pi},
    {0, 0.09465, 0, -half_pi},
    {0, 0.0823, 0, 0},
}};

/// PUMA 560, standard DH (Corke, Robotics, Vision and Control, the Toolbox's p560 model).
inline constexpr std::array<DhRow, 6> puma560 = {{
    {0, 0, 0, half_pi},
    {0, 0, 0.4318, 0},
    {0, 0.15005, 0.0203, -half_pi},
    {0, 0.4318, 0, half_pi},
    {0, 0, 0, -half_pi},
    {0, 0, 0, 0},
}};

/// One link in Craig's modified convention: alpha_{i-1}, a_{i-1}, then theta_i, d_i.
struct ModifiedDhRow {
  double alpha;
  double a;
  double theta_offset;
  double d;
};

/// PUMA 560, modified DH (Craig, Introduction to Robotics, 3.7; Corke's p560m model).
inline constexpr std::array<ModifiedDhRow, 6> puma560_modified = {{
    {0, 0, 0, 0},
    {-half_pi, 0, 0, 0.2435},
    {0, 0.4318, 0, -0.0934},
    {half_pi, -0.0203, 0, 0.4331},
    {-half_pi, 0, 0, 0},
    {half_pi, 0, 0, 0},
}};

/// The tool's pose in the base of a six-link arm: its standard DH links at joint angles q.
inline rtf::Transform<L0, L6> standard_chain(const std::array<DhRow, 6>& t, const Joints& q) {
  return rtf::dh<L0, L1>(q[0] + t[0].theta_offset, t[0].d, t[0].a, t[0].alpha) *
         rtf::dh<L1, L2>(q[1] + t[1].theta_offset, t[1].d, t[1].a, t[1].alpha) *
         rtf::dh<L2, L3>(q[2] + t[2].theta_offset, t[2].d, t[2].a, t[2].alpha) *
         rtf::dh<L3, L4>(q[3] + t[3].theta_offset, t[3].d, t[3].a, t[3].alpha) *
         rtf::dh<L4, L5>(q[4] + t[4].theta_offset, t[4].d, t[4].a, t[4].alpha) *
         rtf::dh<L5, L6>(q[5] + t[5].theta_offset, t[5].d, t[5].a, t[5].alpha);
}

/// The same for an arm given in Craig's modified convention.
inline rtf::Transform<L0, L6> modified_chain(const std::array<ModifiedDhRow, 6>& t, const Joints& q) {
  return rtf::modified_dh<L0, L1>(t[0].alpha, t[0].a, q[0] + t[0].theta_offset, t[0].d) *
         rtf::modified_dh<L1, L2>(t[1].alpha, t[1].a, q[1] + t[1].theta_offset, t[1].d) *
         rtf::modified_dh<L2, L3>(t[2].alpha, t[2].a, q[2] + t[2].theta_offset, t[2].d) *
         rtf::modified_dh<L3, L4>(t[3].alpha, t[3].a, q[3] + t[3].theta_offset, t[3].d) *
         rtf::modified_dh<L4, L5>(t[4].alpha, t[4].a, q[4] + t[4].theta_offset, t[4].d) *
         rtf::modified_dh<L5, L6>(t[5].alpha, t[5].a, q[5] + t[5].theta_offset, t[5].d);
}

}  // namespace rtf_test
