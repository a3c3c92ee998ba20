// rtf/interpolation.hpp: slerp of rotations and screw interpolation of rigid
// transforms, both along the group's geodesic (exp/log).
#pragma once

#include <cmath>
#include <string>

#include "rtf/error.hpp"
#include "rtf/rotation.hpp"
#include "rtf/rotation2.hpp"
#include "rtf/transform.hpp"

namespace rtf {

namespace detail {
template <class Scalar>
void check_interpolation_parameter(Scalar t, const char* function) {
  using std::isfinite;
  if (!isfinite(t)) fail(std::string(function) + ": interpolation parameter is NaN or Inf");
}
}  // namespace detail

/// Spherical linear interpolation: R(t) = R0 exp(t log(R0^-1 R1)), R(0) = R0, R(1) = R1,
/// at constant angular speed along the shortest path (the relative angle is in [0, pi]).
/// t in [0, 1] interpolates; other finite t extrapolate along the same geodesic. For
/// antipodal inputs (relative angle exactly pi) both ways round are shortest; the one
/// taken is about the canonical axis of to_axis_angle. Throws rtf::InvalidArgument for
/// a NaN or Inf t.
template <class To, class From, class Scalar>
Rotation<To, From, Scalar> slerp(const Rotation<To, From, Scalar>& r0, const Rotation<To, From, Scalar>& r1,
                                 typename Rotation<To, From, Scalar>::scalar_type t) {
  detail::check_interpolation_parameter(t, "rtf::slerp");
  const Rotation<From, From, Scalar> relative = r0.inverse() * r1;
  return r0 * exp(t * relative.log());
}

/// Interpolation of plane rotations along the shorter arc: R0 exp(t log(R0^-1 R1)).
/// Throws rtf::InvalidArgument for a NaN or Inf t. At exactly half a turn apart the
/// arc taken is the counter-clockwise one (log returns +pi).
template <class To, class From, class Scalar>
Rotation2<To, From, Scalar> slerp(const Rotation2<To, From, Scalar>& r0, const Rotation2<To, From, Scalar>& r1,
                                  typename Rotation2<To, From, Scalar>::scalar_type t) {
  detail::check_interpolation_parameter(t, "rtf::slerp");
  return r0 * Rotation2<From, From, Scalar>::exp(t * (r0.inverse() * r1).angle());
}

/// Screw interpolation of rigid motions: T(t) = T0 exp(t log(T0^-1 T1)), which moves
/// along the screw from T0 to T1 at constant speed (rotation and translation together,
/// as one rigid motion, unlike interpolating rotation and translation separately).
/// T(0) = T0, T(1) = T1. Throws rtf::InvalidArgument for a NaN or Inf t.
template <class To, class From, class Scalar>
Transform<To, From, Scalar> interpolate(const Transform<To, From, Scalar>& t0, const Transform<To, From, Scalar>& t1,
                                        typename Transform<To, From, Scalar>::scalar_type t) {
  detail::check_interpolation_parameter(t, "rtf::interpolate");
  const Transform<From, From, Scalar> relative = t0.inverse() * t1;
  return t0 * exp(t * relative.log());
}

}  // namespace rtf
