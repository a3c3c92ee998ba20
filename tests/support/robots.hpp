// tests/support/robots.hpp: published Denavit-Hartenberg tables of two arms, the inputs of the
// DH tests (tests/unit/dh.cpp) and of their cross-check against KDL (tests/peers/kdl.cpp).
#pragma once

#include <array>

namespace rtf_test {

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

}  // namespace rtf_test
