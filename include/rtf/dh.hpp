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
// std::cos does). The sines and cosines of float and double angles are rtf's own, inline
// (rtf/detail/sin_cos.hpp: within 1 ulp, as libm's are, though not always libm's bits), so
// that a chain's joints are computed side by side; other scalars (autodiff types such as
// ceres::Jet, long double) find theirs by argument-dependent lookup.
#pragma once

#include <cmath>
#include <type_traits>

#include "rtf/detail/sin_cos.hpp"
#include "rtf/transform.hpp"

namespace rtf {

namespace detail {
template <class Scalar>
constexpr void check_dh_scalar() {
  static_assert(!std::is_integral_v<Scalar>,
                "rtf: Denavit-Hartenberg parameters are floating-point (or autodiff) scalars; write 0.0, not 0");
}

/// The standard link from the cosines and sines of theta and alpha (Spong et al., 3.10).
template <class Parent, class Child, class Scalar>
Transform<Parent, Child, Scalar> standard_dh_link(const Scalar& ct, const Scalar& st, const Scalar& ca,
                                                  const Scalar& sa, const Scalar& d, const Scalar& a) {
  // Entry by entry: g++ -O2 leaves Eigen's comma initializer out of line in a large function,
  // nine calls a link.
  Eigen::Matrix<Scalar, 3, 3> r;
  r(0, 0) = ct;
  r(0, 1) = -st * ca;
  r(0, 2) = st * sa;
  r(1, 0) = st;
  r(1, 1) = ct * ca;
  r(1, 2) = -ct * sa;
  r(2, 0) = Scalar(0);
  r(2, 1) = sa;
  r(2, 2) = ca;
  return Transform<Parent, Child, Scalar>(trusted, r, Eigen::Matrix<Scalar, 3, 1>(a * ct, a * st, d));
}

/// The modified link from the cosines and sines of theta and alpha (Craig, 3.6).
template <class Parent, class Child, class Scalar>
Transform<Parent, Child, Scalar> modified_dh_link(const Scalar& ct, const Scalar& st, const Scalar& ca,
                                                  const Scalar& sa, const Scalar& a, const Scalar& d) {
  Eigen::Matrix<Scalar, 3, 3> r;  // entry by entry, as standard_dh_link
  r(0, 0) = ct;
  r(0, 1) = -st;
  r(0, 2) = Scalar(0);
  r(1, 0) = st * ca;
  r(1, 1) = ct * ca;
  r(1, 2) = -sa;
  r(2, 0) = st * sa;
  r(2, 1) = ct * sa;
  r(2, 2) = ca;
  return Transform<Parent, Child, Scalar>(trusted, r, Eigen::Matrix<Scalar, 3, 1>(a, -sa * d, ca * d));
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
  const auto t = detail::sin_cos(theta);
  const auto al = detail::sin_cos(alpha);
  return detail::standard_dh_link<Parent, Child, Scalar>(t.cos, t.sin, al.cos, al.sin, d, a);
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
  const auto t = detail::sin_cos(theta);
  const auto al = detail::sin_cos(alpha);
  return detail::modified_dh_link<Parent, Child, Scalar>(t.cos, t.sin, al.cos, al.sin, a, d);
}

/// How a DhLink reads its parameters: standard (dh) or modified (modified_dh).
enum class DhConvention { standard, modified };

/// A revolute link of a chain, its fixed parameters given once: link(q) is the link at joint
/// angle q, the same bits as dh<Parent, Child>(q + theta_offset, d, a, alpha) (or, for
/// DhConvention::modified, modified_dh<Parent, Child>(alpha, a, q + theta_offset, d)), with
/// the cosine and sine of alpha computed once instead of on every call.
template <class Parent, class Child, class Scalar = double, DhConvention Convention = DhConvention::standard>
class DhLink {
  static_assert(!std::is_integral_v<Scalar>, "rtf: a DhLink's parameters are floating-point scalars");

 public:
  DhLink(Scalar d, Scalar a, Scalar alpha, Scalar theta_offset = Scalar(0))
      : DhLink(d, a, detail::sin_cos(alpha), theta_offset) {}

  /// The link's transform at joint angle q.
  Transform<Parent, Child, Scalar> operator()(Scalar q) const {
    const auto t = detail::sin_cos(Scalar(q + theta_offset_));
    if constexpr (Convention == DhConvention::standard) {
      return detail::standard_dh_link<Parent, Child, Scalar>(t.cos, t.sin, cos_alpha_, sin_alpha_, d_, a_);
    } else {
      return detail::modified_dh_link<Parent, Child, Scalar>(t.cos, t.sin, cos_alpha_, sin_alpha_, a_, d_);
    }
  }

 private:
  DhLink(Scalar d, Scalar a, const detail::SinCos<Scalar>& alpha, Scalar theta_offset)
      : d_(d), a_(a), cos_alpha_(alpha.cos), sin_alpha_(alpha.sin), theta_offset_(theta_offset) {}

  Scalar d_, a_, cos_alpha_, sin_alpha_, theta_offset_;
};

}  // namespace rtf
