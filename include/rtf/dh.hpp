// rtf/dh.hpp: the transform of one link of a kinematic chain from its Denavit-Hartenberg
// parameters, in the standard convention (Spong, Hutchinson & Vidyasagar, Robot Modeling and
// Control, 3.2) and in Craig's modified one (Introduction to Robotics, 3.4).
//
// Each link is Transform<Parent, Child>: the pose of frame i in frame i - 1. Written with the
// basic motions, a link's four factors are all motions X<L, L> of one frame, and any order of
// them compiles; here the order is the convention's, and the links of a chain compose only
// in their order, T_0_1 * T_1_2 * ... .
//
// Angles in radians, lengths in the chain's unit. Like the basic rotations, the functions take
// any value: a NaN or Inf parameter gives a NaN transform (documented propagation, as
// std::cos does).
#pragma once

#include <cmath>

#include "rtf/transform.hpp"

namespace rtf {

namespace detail {
template <class Scalar>
constexpr void check_dh_scalar() {
  static_assert(!std::is_integral_v<Scalar>,
                "rtf: Denavit-Hartenberg parameters are floating-point (or autodiff) scalars; write 0.0, not 0");
}
}  // namespace detail

/// Standard DH: Rot_z,theta Trans_z,d Trans_x,a Rot_x,alpha (Spong et al., 3.10):
///   [ c_theta  -s_theta c_alpha   s_theta s_alpha   a c_theta ]
///   [ s_theta   c_theta c_alpha  -c_theta s_alpha   a s_theta ]
///   [    0          s_alpha           c_alpha           d     ]
/// theta is about z_{i-1}, d along z_{i-1}, a along x_i, alpha about x_i. The scalar type is
/// theta's (the joint variable of a revolute joint; pass d as a Scalar for a prismatic one).
template <class Parent, class Child, class Scalar>
Transform<Parent, Child, Scalar> dh(Scalar theta, typename Transform<Parent, Child, Scalar>::scalar_type d,
                                    typename Transform<Parent, Child, Scalar>::scalar_type a,
                                    typename Transform<Parent, Child, Scalar>::scalar_type alpha) {
  detail::check_dh_scalar<Scalar>();
  using std::cos;
  using std::sin;
  const Scalar ct = cos(theta), st = sin(theta), ca = cos(alpha), sa = sin(alpha);
  Eigen::Matrix<Scalar, 3, 3> r;
  r << ct, -st * ca, st * sa,  //
      st, ct * ca, -ct * sa,   //
      Scalar(0), sa, ca;
  return Transform<Parent, Child, Scalar>(detail::trusted, r, Eigen::Matrix<Scalar, 3, 1>(a * ct, a * st, d));
}

/// Modified (Craig's) DH: Rot_x,alpha Trans_x,a Rot_z,theta Trans_z,d (Craig, 3.6):
///   [ c_theta            -s_theta             0         a            ]
///   [ s_theta c_alpha     c_theta c_alpha    -s_alpha  -s_alpha d    ]
///   [ s_theta s_alpha     c_theta s_alpha     c_alpha   c_alpha d    ]
/// alpha is about x_{i-1}, a along x_{i-1}, theta about z_i, d along z_i. The scalar type is
/// theta's; the parameters come in the order of the convention's own tables.
template <class Parent, class Child, class Scalar>
Transform<Parent, Child, Scalar> modified_dh(typename Transform<Parent, Child, Scalar>::scalar_type alpha,
                                             typename Transform<Parent, Child, Scalar>::scalar_type a, Scalar theta,
                                             typename Transform<Parent, Child, Scalar>::scalar_type d) {
  detail::check_dh_scalar<Scalar>();
  using std::cos;
  using std::sin;
  const Scalar ct = cos(theta), st = sin(theta), ca = cos(alpha), sa = sin(alpha);
  Eigen::Matrix<Scalar, 3, 3> r;
  r << ct, -st, Scalar(0),    //
      st * ca, ct * ca, -sa,  //
      st * sa, ct * sa, ca;
  return Transform<Parent, Child, Scalar>(detail::trusted, r, Eigen::Matrix<Scalar, 3, 1>(a, -sa * d, ca * d));
}

}  // namespace rtf
