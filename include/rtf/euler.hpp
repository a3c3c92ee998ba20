// rtf/euler.hpp: the Euler-angle sequences (all 12 axis orders, about current or fixed axes)
// and EulerAngles, the result of Rotation::to_euler with both solutions and gimbal lock.
#pragma once

#include <array>
#include <cstddef>
#include <ostream>

namespace rtf {

/// A coordinate axis of a rotation sequence.
enum class Axis { x = 0, y = 1, z = 2 };

/// A sequence of rotations about the current (body) axes: intrinsic<A1, A2, A3> with
/// angles (a1, a2, a3) is R = R_A1(a1) R_A2(a2) R_A3(a3), each rotation about an axis of
/// the frame the previous ones produced (Spong et al.'s Euler angles, 2.5.1, are z-y-z).
template <Axis A1, Axis A2, Axis A3>
struct intrinsic {
  static_assert(A1 != A2 && A2 != A3, "rtf: consecutive axes of an Euler sequence must differ");
  static constexpr std::array<Axis, 3> axes{A1, A2, A3};
  static constexpr bool is_intrinsic = true;
};

/// A sequence of rotations about the fixed axes: extrinsic<A1, A2, A3> with angles
/// (a1, a2, a3) applies R_A1(a1) first, about the fixed A1 axis, then A2, then A3:
/// R = R_A3(a3) R_A2(a2) R_A1(a1) (scipy's lower-case convention). The same matrix as
/// intrinsic<A3, A2, A1> with the angles reversed.
template <Axis A1, Axis A2, Axis A3>
struct extrinsic {
  static_assert(A1 != A2 && A2 != A3, "rtf: consecutive axes of an Euler sequence must differ");
  static constexpr std::array<Axis, 3> axes{A1, A2, A3};
  static constexpr bool is_intrinsic = false;
};

/// The classical Euler angles (phi, theta, psi): R = Rz(phi) Ry(theta) Rz(psi), about
/// current axes (Spong, Hutchinson & Vidyasagar, Robot Modeling and Control, 2.5.1).
using euler_zyz = intrinsic<Axis::z, Axis::y, Axis::z>;

/// Roll, pitch and yaw about the fixed axes x, y, z: angles (a_x, a_y, a_z) give
/// R = Rz(a_z) Ry(a_y) Rx(a_x) (Spong et al., 2.5.2). ROS (REP 103) and aerospace call
/// the x angle roll and the z angle yaw; Spong et al. name them the other way round (yaw
/// about x_0, roll about z_0). The matrix is the same; rtf's angle order is always the
/// order of application: x first.
using rpy = extrinsic<Axis::x, Axis::y, Axis::z>;

/// Which combination of the first and third angles a rotation in gimbal lock determines.
enum class EulerLock {
  none,        ///< not in lock: all three angles are determined
  sum,         ///< only a1 + a3 is determined
  difference,  ///< only a1 - a3 is determined
};

/// The result of `Rotation::to_euler<Seq>()`, angles in the sequence's order.
///
/// `angles` is in the canonical ranges: a1, a3 in (-pi, pi]; a2 in [-pi/2, pi/2] for
/// Tait-Bryan sequences (three different axes), in [0, pi] for proper Euler sequences
/// (first axis = third). `alternate` is the other solution (a1 + pi, pi - a2, a3 + pi)
/// resp. (a1 + pi, -a2, a3 + pi), wrapped; its middle angle is outside the canonical range.
///
/// In gimbal lock (middle angle at +-pi/2 resp. 0 or pi, to within 64 epsilon in its
/// cosine resp. sine) `angles` is one exact solution with the third angle 0,
/// `alternate` equals it, and `lock` says whether a1 + a3 or a1 - a3 is what R
/// determines. Near lock the angles are exact solutions (R is reproduced to rounding)
/// but a1 and a3 are individually ill-conditioned: R fixes them only to about
/// epsilon / cos(a2) (Tait-Bryan) or epsilon / sin(a2) (proper).
///
/// `to_euler<Seq>()` returns EulerAngles<Scalar, Seq>, which is an EulerAngles<Scalar> that
/// knows its sequence: for rpy (extrinsic x-y-z, angles (roll, pitch, yaw)) and for
/// intrinsic<z, y, x> (the same matrix, angles (yaw, pitch, roll)) it names them: roll() about
/// x, pitch() about y, yaw() about z (REP 103's names; in gimbal lock, of `angles`).
template <class Scalar, class Sequence = void>
struct EulerAngles;

template <class Scalar>
struct EulerAngles<Scalar, void> {
  std::array<Scalar, 3> angles;
  std::array<Scalar, 3> alternate;
  bool gimbal_lock;
  EulerLock lock;
};

namespace detail {
/// Where a sequence keeps roll (about x), pitch (y) and yaw (z), or -1 if it is not one that
/// names them: rpy = extrinsic x-y-z and its intrinsic twin z-y-x.
template <class Sequence>
inline constexpr std::array<int, 3> roll_pitch_yaw_index{-1, -1, -1};
template <>
inline constexpr std::array<int, 3> roll_pitch_yaw_index<extrinsic<Axis::x, Axis::y, Axis::z>>{0, 1, 2};
template <>
inline constexpr std::array<int, 3> roll_pitch_yaw_index<intrinsic<Axis::z, Axis::y, Axis::x>>{2, 1, 0};
}  // namespace detail

template <class Scalar, class Sequence>
struct EulerAngles : EulerAngles<Scalar, void> {
  using sequence = Sequence;
  /// The angle about x, of rpy or intrinsic<z, y, x>.
  Scalar roll() const { return named<0>(); }
  /// The angle about y, of rpy or intrinsic<z, y, x>.
  Scalar pitch() const { return named<1>(); }
  /// The angle about z, of rpy or intrinsic<z, y, x>.
  Scalar yaw() const { return named<2>(); }

 private:
  template <int Which>
  Scalar named() const {
    constexpr int index = detail::roll_pitch_yaw_index<Sequence>[Which];
    static_assert(index >= 0,
                  "rtf: roll(), pitch() and yaw() name the angles of rtf::rpy (extrinsic x-y-z) and of "
                  "intrinsic<z, y, x>; for this sequence read angles[0], angles[1], angles[2]");
    return this->angles[static_cast<std::size_t>(index < 0 ? 0 : index)];
  }
};

/// Prints e.g. "EulerAngles(0.1, 0.2, 0.3 rad)", and in gimbal lock which combination is
/// determined: "EulerAngles(0.5, 1.5708, 0 rad; gimbal lock: only a1 + a3 determined)".
template <class Scalar>
std::ostream& operator<<(std::ostream& os, const EulerAngles<Scalar>& e) {
  os << "EulerAngles(" << e.angles[0] << ", " << e.angles[1] << ", " << e.angles[2] << " rad";
  if (e.gimbal_lock) {
    os << "; gimbal lock: only a1 " << (e.lock == EulerLock::difference ? "-" : "+") << " a3 determined";
  }
  return os << ")";
}

}  // namespace rtf
