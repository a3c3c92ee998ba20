// rtf/rotation.hpp: Rotation<To, From>, an element of SO(3) mapping From coordinates to To, with
// its parameterizations (axis-angle, rotation vector, quaternion, Euler angles).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>

#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <ostream>
#include <string_view>

#include "rtf/detail/euler.hpp"
#include "rtf/detail/quaternion.hpp"
#include "rtf/detail/rotation_base.hpp"
#include "rtf/detail/scale.hpp"
#include "rtf/detail/so3.hpp"
#include "rtf/detail/tangent_base.hpp"
#include "rtf/error.hpp"
#include "rtf/euler.hpp"
#include "rtf/frame.hpp"
#include "rtf/point.hpp"
#include "rtf/tangent.hpp"
#include "rtf/tolerance.hpp"

namespace rtf {

/// A rotation by `angle` (radians, right-hand rule) about the unit vector `axis`.
/// `Rotation::to_axis_angle()` returns angle in [0, pi]; at angle 0 the axis is
/// undetermined and reported as (1, 0, 0); at angle pi, where k and -k give the same
/// rotation, the axis's largest-magnitude component is positive.
template <class Scalar>
struct AxisAngle {
  Eigen::Matrix<Scalar, 3, 1> axis;
  Scalar angle;
};

/// The left Jacobian of SO(3) at the rotation vector w, J_l(w) = I + B [w]x + C [w]x^2 with
/// B = (1 - cos t)/t^2, C = (t - sin t)/t^3, t = |w| (Barfoot, State Estimation for Robotics,
/// eq. 7.77): exp(w + d) = exp(J_l(w) d) exp(w) to first order in d; Taylor series near 0.
/// Frame-free, on Eigen vectors; the typed form is rtf::left_jacobian(RotationVector<F>)
/// (rtf/lie/so3.hpp), which returns the same matrix as a Jacobian.
template <class Derived>
Eigen::Matrix<typename Derived::Scalar, 3, 3> so3_left_jacobian(const Eigen::MatrixBase<Derived>& w) {
  static_assert(Derived::SizeAtCompileTime == 3, "rtf: so3_left_jacobian takes a rotation vector of 3 components");
  return detail::so3_left_jacobian(Eigen::Matrix<typename Derived::Scalar, 3, 1>(w));
}

namespace detail {

// The bodies of Rotation's checked factories, each returning a Verdict for both the
// throwing and the try_ spelling, written once per scalar type rather than once per pair of
// frames (a program with many frames then compiles each only once).

template <class Scalar>
using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;

template <class Scalar>
bool is_finite_angle(Scalar angle) {
  using std::isfinite;
  return isfinite(angle);
}

template <class Scalar>
Verdict<Matrix3<Scalar>> axis_angle_matrix(const Eigen::Matrix<Scalar, 3, 1>& axis, Scalar angle) {
  constexpr const char* function = "rtf::Rotation::from_axis_angle";
  // Scaled first: the norm of (0, DBL_MAX, 0) or of (1e-200, 0, 0) is not representable
  // through its square, the direction is.
  const Eigen::Matrix<Scalar, 3, 1> scaled = scaled_to_unit(axis);
  const Scalar n = scaled.norm();
  if (!axis.allFinite() || !(n > Scalar(0)))
    return invalid<Matrix3<Scalar>>(function, "rotation axis is zero or not finite");
  if (!is_finite_angle(angle)) return invalid<Matrix3<Scalar>>(function, "rotation angle is NaN or Inf");
  return valid(rodrigues(Eigen::Matrix<Scalar, 3, 1>(scaled / n), angle));
}

template <class Scalar>
Verdict<Matrix3<Scalar>> rotation_vector_matrix(const Eigen::Matrix<Scalar, 3, 1>& r) {
  constexpr const char* function = "rtf::Rotation::from_rotation_vector";
  if (!r.allFinite()) return invalid<Matrix3<Scalar>>(function, "vector has a NaN or Inf entry");
  using std::isfinite;
  if (!isfinite(unit_scale(r) * scaled_to_unit(r).norm())) {
    return invalid<Matrix3<Scalar>>(function, "vector is longer than the largest representable angle");
  }
  return valid(so3_exp(r));
}

template <class Scalar>
Verdict<Matrix3<Scalar>> quaternion_matrix(const Eigen::Quaternion<Scalar>& q) {
  // Scaled first, as the axis above: (0, DBL_MAX, 0, 0) is the half turn about x.
  const Eigen::Matrix<Scalar, 4, 1> scaled = scaled_to_unit(q.coeffs());
  const Scalar n = scaled.norm();
  if (!q.coeffs().allFinite() || !(n > Scalar(0))) {
    return invalid<Matrix3<Scalar>>("rtf::Rotation::from_quaternion",
                                    "quaternion is zero or not finite; it has no rotation");
  }
  return valid(matrix_from_unit_quaternion(Eigen::Quaternion<Scalar>(scaled / n)));
}

template <class Seq, class Scalar>
Verdict<Matrix3<Scalar>> euler_angles_matrix(Scalar a1, Scalar a2, Scalar a3) {
  if (!is_finite_angle(a1) || !is_finite_angle(a2) || !is_finite_angle(a3)) {
    return invalid<Matrix3<Scalar>>("rtf::Rotation::from_euler", "rotation angle is NaN or Inf");
  }
  return valid(euler_matrix<Seq>(a1, a2, a3));
}

/// U diag(1, 1, det(U V^T)) V^T from the SVD M = U S V^T; see Rotation::nearest.
template <class Scalar>
Verdict<Matrix3<Scalar>> nearest_rotation_matrix(const Matrix3<Scalar>& m) {
  constexpr const char* function = "rtf::Rotation::nearest";
  if (!m.allFinite()) return invalid<Matrix3<Scalar>>(function, "matrix has a NaN or Inf entry");
  // The nearest rotation of s M is that of M for s > 0: decompose M scaled to unit size,
  // whose singular values neither overflow nor underflow.
  const Eigen::JacobiSVD<Matrix3<Scalar>> svd(scaled_to_unit(m), Eigen::ComputeFullU | Eigen::ComputeFullV);
  const auto& sigma = svd.singularValues();
  if (!(sigma(1) > std::numeric_limits<Scalar>::epsilon() * sigma(0))) {
    return invalid<Matrix3<Scalar>>(function, "matrix has rank < 2; its nearest rotation is not unique");
  }
  Matrix3<Scalar> u = svd.matrixU();
  const Matrix3<Scalar>& v = svd.matrixV();
  if ((u * v.transpose()).determinant() < Scalar(0)) u.col(2) = -u.col(2);
  return valid(Matrix3<Scalar>(u * v.transpose()));
}

/// Newton's iteration X <- (X + X^-T) / 2 for the orthogonal polar factor; see
/// Rotation::normalized.
template <class Scalar>
Matrix3<Scalar> polar_factor_near_so3(const Matrix3<Scalar>& r) {
  Matrix3<Scalar> x = r;
  for (int step = 0; step < 8; ++step) {
    const Matrix3<Scalar> next = Scalar(0.5) * (x + x.inverse().transpose());
    const Scalar change = (next - x).cwiseAbs().maxCoeff();
    x = next;
    if (!(change > std::numeric_limits<Scalar>::epsilon())) break;
  }
  return x;
}

}  // namespace detail

/// A rotation, element of SO(3), that maps coordinates in `From` to coordinates in `To`:
/// p_To = R p_From. Equally, the orientation of frame From relative to frame To: its
/// columns are From's x, y, z axes written in To (R_From^To of Spong, Hutchinson &
/// Vidyasagar, Robot Modeling and Control, 2.2). Active convention, column vectors.
///
/// Invariant: matrix() is orthonormal with det +1, to the tolerance it was checked with.
/// Composition follows the frames, `Rotation<A, B> * Rotation<B, C> -> Rotation<A, C>`;
/// any other pairing is a compile error naming the rule (rtf/detail/rotation_base.hpp
/// holds what Rotation shares with Rotation2).
template <class To, class From, class Scalar>
class Rotation : public detail::RotationBase<To, From, Scalar, 3> {
  using Base = detail::RotationBase<To, From, Scalar, 3>;

 public:
  using typename Base::matrix_type;
  using vector_type = Eigen::Matrix<Scalar, 3, 1>;
  static constexpr std::string_view kind_name = "Rotation";
  /// The tangent of frame F of this group (a rotation vector of F): for X<To, From>, tangent_type<From>
  /// perturbs it on the right, tangent_type<To> on the left.
  template <class F>
  using tangent_type = RotationVector<F, Scalar>;

  /// The identity.
  Rotation() = default;
  /// From a 3x3 matrix, checked like `from_matrix` (throws rtf::InvalidArgument).
  template <class Derived>
  explicit Rotation(const Eigen::MatrixBase<Derived>& m) : Rotation(Base::from_matrix(m)) {}
  /// From a quaternion, as from_quaternion (normalized; zero or non-finite throws).
  explicit Rotation(const Eigen::Quaternion<Scalar>& q) : Rotation(from_quaternion(q)) {}
  /// From an Eigen angle-axis, as from_axis_angle. The axis is normalized (Eigen requires
  /// the caller to do it); a zero or non-finite axis or angle throws rtf::InvalidArgument.
  explicit Rotation(const Eigen::AngleAxis<Scalar>& aa) : Rotation(from_axis_angle(aa.axis(), aa.angle())) {}
  /// Unvalidated construction for rtf's own operations (see detail::trusted_t).
  Rotation(detail::trusted_t, const matrix_type& m) noexcept : Base(detail::trusted, m) {}
  RTF_ALWAYS_INLINE Rotation(detail::trusted_t, const detail::RotationFactors<Scalar, 3>& f) noexcept
      : Base(detail::trusted, f) {}
  /// Rotations of other frames or scalars never convert implicitly; this overload exists
  /// to say why (use inverse(), relabel<>() or cast<>()).
  template <class OtherTo, class OtherFrom, class OtherScalar>
  Rotation(const Rotation<OtherTo, OtherFrom, OtherScalar>& other) : Base(other) {}

  /// The rotation nearest to M in the Frobenius norm: U diag(1, 1, det(U V^T)) V^T from
  /// the SVD M = U S V^T (the polar factor, with a reflection turned into the nearest
  /// rotation). Throws rtf::InvalidArgument if M is not finite or has rank < 2, where
  /// the nearest rotation is not unique.
  template <class Derived>
  static Rotation nearest(const Eigen::MatrixBase<Derived>& m) {
    Base::template check_shape<Derived>();
    return Rotation(detail::trusted, detail::value_or_fail(detail::nearest_rotation_matrix(matrix_type(m))));
  }
  /// As nearest, but std::nullopt where it throws.
  template <class Derived>
  static std::optional<Rotation> try_nearest(const Eigen::MatrixBase<Derived>& m) {
    Base::template check_shape<Derived>();
    return Base::try_from_verdict(detail::nearest_rotation_matrix(matrix_type(m)));
  }

  /// Re-orthonormalizes a rotation that drifted from SO(3) through long chains of
  /// products: Newton's iteration X <- (X + X^-T) / 2 for the orthogonal polar factor,
  /// which is the nearest rotation when det > 0 (Higham, Functions of Matrices, 8.3).
  /// Converges quadratically; a drift of 1e-10 is gone after two steps. Precondition: the
  /// matrix is near SO(3) (any product of rtf rotations is); for arbitrary matrices use
  /// nearest(). Interval: in double, once every 1000 products keeps a chain in SO(3) to
  /// 1e-9 or better (tested over 1e5 products).
  Rotation normalized() const { return Rotation(detail::trusted, detail::polar_factor_near_so3(this->r_)); }

  // -- Axis-angle and rotation vector (Spong et al., 2.5.3) -----------------------------

  /// The rotation by `angle` (radians, right-hand rule) about `axis` (any non-zero
  /// length; normalized here), by Rodrigues' formula. Throws rtf::InvalidArgument for a
  /// zero or non-finite axis or a NaN or Inf angle.
  template <class Derived>
  static Rotation from_axis_angle(const Eigen::MatrixBase<Derived>& axis, Scalar angle) {
    static_assert(Derived::SizeAtCompileTime == 3, "rtf: a rotation axis is a 3-vector");
    return Rotation(detail::trusted, detail::value_or_fail(detail::axis_angle_matrix(vector_type(axis), angle)));
  }
  static Rotation from_axis_angle(const AxisAngle<Scalar>& aa) { return from_axis_angle(aa.axis, aa.angle); }
  /// As from_axis_angle, but std::nullopt where it throws.
  template <class Derived>
  static std::optional<Rotation> try_from_axis_angle(const Eigen::MatrixBase<Derived>& axis, Scalar angle) {
    static_assert(Derived::SizeAtCompileTime == 3, "rtf: a rotation axis is a 3-vector");
    return Base::try_from_verdict(detail::axis_angle_matrix(vector_type(axis), angle));
  }
  static std::optional<Rotation> try_from_axis_angle(const AxisAngle<Scalar>& aa) {
    return try_from_axis_angle(aa.axis, aa.angle);
  }

  /// Axis and angle with the angle in [0, pi] (see AxisAngle for the axis at 0 and pi).
  /// Exact at every angle: see detail::so3_log for the method near 0 and near pi.
  AxisAngle<Scalar> to_axis_angle() const {
    AxisAngle<Scalar> aa;
    detail::so3_axis_angle(this->r_, aa.axis, aa.angle);
    return aa;
  }

  /// The rotation angle in [0, pi].
  Scalar angle() const { return to_axis_angle().angle; }

  /// From the rotation vector r = angle * axis. Throws rtf::InvalidArgument if r has a NaN
  /// or Inf component; r = 0 is the identity.
  template <class Derived>
  static Rotation from_rotation_vector(const Eigen::MatrixBase<Derived>& r) {
    static_assert(Derived::SizeAtCompileTime == 3, "rtf: a rotation vector is a 3-vector");
    return Rotation(detail::trusted, detail::value_or_fail(detail::rotation_vector_matrix(vector_type(r))));
  }
  /// As from_rotation_vector, but std::nullopt where it throws.
  template <class Derived>
  static std::optional<Rotation> try_from_rotation_vector(const Eigen::MatrixBase<Derived>& r) {
    static_assert(Derived::SizeAtCompileTime == 3, "rtf: a rotation vector is a 3-vector");
    return Base::try_from_verdict(detail::rotation_vector_matrix(vector_type(r)));
  }
  /// The rotation vector angle * axis with angle in [0, pi], frame-free (the axis has the
  /// same coordinates in To and From), exact near 0 and near pi; for a motion Rotation<F, F>,
  /// log() gives it as a RotationVector<F>.
  vector_type to_rotation_vector() const { return detail::so3_log(this->r_); }

  /// As from_rotation_vector, unchecked, for optimizers: the rotation by |r| about r, with
  /// the Taylor series near 0 so that autodiff scalars stay finite at the identity. A NaN or
  /// Inf component gives NaN entries. The coordinates are frame-free (R r = r: the axis has
  /// the same coordinates in To and From); for a motion of a frame, exp(RotationVector<F>).
  template <class Derived>
  static Rotation from_rotation_vector_unchecked(const Eigen::MatrixBase<Derived>& r) {
    static_assert(Derived::SizeAtCompileTime == 3, "rtf: a rotation vector is a 3-vector");
    return Rotation(detail::trusted, detail::so3_exp(vector_type(r)));
  }

  /// exp of so(3) for a motion of frame F (Rotation<F, F>): the rotation by |w| about the
  /// axis w of F; unchecked as from_rotation_vector_unchecked. Rotation<A, B>::exp with
  /// A != B, or of a tangent of another frame, does not compile. Same as rtf::exp(w).
  template <class F>
  static Rotation exp(const RotationVector<F, Scalar>& w) {
    if constexpr (detail::exp_must_give_motion_of_its_frame<To, From, F>::value) {
      return Rotation(detail::trusted, detail::so3_exp(w.eigen()));
    } else {
      return Rotation();
    }
  }
  /// log of SO(3) for a motion Rotation<F, F>: its rotation vector, angle in [0, pi], exact
  /// near 0 and near pi (detail::so3_log). Same as rtf::log(R). A rotation between two
  /// frames has no tangent of either: to_rotation_vector() gives its frame-free coordinates.
  // (A template, so that an explicit instantiation of a pose's class leaves it out.)
  template <int Deferred = 0>
  RotationVector<To, Scalar> log() const {
    if constexpr (detail::log_needs_a_motion<To, From>::value) {
      return RotationVector<To, Scalar>(detail::so3_log(this->r_));
    } else {
      return {};
    }
  }

  // -- Quaternions (Hamilton convention, as Eigen's: v' = q v q*) ---------------------

  /// From a quaternion. A non-unit quaternion is normalized (its rotation is that of
  /// q / |q|); a zero or non-finite one throws rtf::InvalidArgument.
  static Rotation from_quaternion(const Eigen::Quaternion<Scalar>& q) {
    return Rotation(detail::trusted, detail::value_or_fail(detail::quaternion_matrix(q)));
  }
  /// From the quaternion w + x i + y j + z k, scalar first (normalized, as from_quaternion).
  static Rotation from_wxyz(Scalar w, Scalar x, Scalar y, Scalar z) {
    return from_quaternion(Eigen::Quaternion<Scalar>(w, x, y, z));
  }
  /// From the quaternion stored scalar last, (x, y, z, w), as ROS, scipy and Eigen's
  /// coeffs() do (normalized, as from_quaternion).
  static Rotation from_xyzw(Scalar x, Scalar y, Scalar z, Scalar w) {
    return from_quaternion(Eigen::Quaternion<Scalar>(w, x, y, z));
  }
  /// As from_quaternion, from_wxyz and from_xyzw, but std::nullopt where they throw.
  static std::optional<Rotation> try_from_quaternion(const Eigen::Quaternion<Scalar>& q) {
    return Base::try_from_verdict(detail::quaternion_matrix(q));
  }
  static std::optional<Rotation> try_from_wxyz(Scalar w, Scalar x, Scalar y, Scalar z) {
    return try_from_quaternion(Eigen::Quaternion<Scalar>(w, x, y, z));
  }
  static std::optional<Rotation> try_from_xyzw(Scalar x, Scalar y, Scalar z, Scalar w) {
    return try_from_quaternion(Eigen::Quaternion<Scalar>(w, x, y, z));
  }
  /// The unit quaternion by Shepperd's method (stable in all four branches; see
  /// detail::quaternion_from_matrix), in scipy's canonical form: w >= 0, and for a half turn
  /// (w = 0) the first non-zero of (x, y, z) positive.
  Eigen::Quaternion<Scalar> to_quaternion() const { return detail::quaternion_from_matrix(this->r_); }
  /// to_quaternion() as {w, x, y, z}, scalar first.
  std::array<Scalar, 4> to_wxyz() const {
    const Eigen::Quaternion<Scalar> q = to_quaternion();
    return {q.w(), q.x(), q.y(), q.z()};
  }
  /// to_quaternion() as {x, y, z, w}, scalar last, as ROS messages, scipy and Eigen's coeffs() store it.
  std::array<Scalar, 4> to_xyzw() const {
    const Eigen::Quaternion<Scalar> q = to_quaternion();
    return {q.x(), q.y(), q.z(), q.w()};
  }

  // -- Euler angles (Spong et al., 2.5.1 and 2.5.2; all 12 sequences) -------------------

  /// From Euler angles in the order the rotations are applied: intrinsic<A, B, C> gives
  /// R_A(a1) R_B(a2) R_C(a3), extrinsic<A, B, C> gives R_C(a3) R_B(a2) R_A(a1). Throws
  /// rtf::InvalidArgument for a NaN or Inf angle.
  template <class Seq>
  static Rotation from_euler(Scalar a1, Scalar a2, Scalar a3) {
    return Rotation(detail::trusted, detail::value_or_fail(detail::euler_angles_matrix<Seq>(a1, a2, a3)));
  }
  template <class Seq>
  static Rotation from_euler(const std::array<Scalar, 3>& a) {
    return from_euler<Seq>(a[0], a[1], a[2]);
  }
  /// As from_euler, but std::nullopt where it throws.
  template <class Seq>
  static std::optional<Rotation> try_from_euler(Scalar a1, Scalar a2, Scalar a3) {
    return Base::try_from_verdict(detail::euler_angles_matrix<Seq>(a1, a2, a3));
  }
  template <class Seq>
  static std::optional<Rotation> try_from_euler(const std::array<Scalar, 3>& a) {
    return try_from_euler<Seq>(a[0], a[1], a[2]);
  }
  /// Both Euler-angle solutions for the sequence, and gimbal lock (see EulerAngles).
  template <class Seq>
  EulerAngles<Scalar, Seq> to_euler() const {
    return {detail::euler_from_matrix<Seq>(this->r_)};
  }

  /// The adjoint matrix of SO(3), Ad(R) = R: R exp(w) R^-1 = exp(R w), the rotation vector w
  /// of From carried into To (what R * RotationVector<From> computes).
  const matrix_type& adjoint() const noexcept { return this->r_; }

  /// From's axes written in To: the columns of the matrix (Spong et al.'s n, s, a).
  Vector<To, Scalar> x_axis() const { return Vector<To, Scalar>(this->r_.col(0)); }
  Vector<To, Scalar> y_axis() const { return Vector<To, Scalar>(this->r_.col(1)); }
  Vector<To, Scalar> z_axis() const { return Vector<To, Scalar>(this->r_.col(2)); }

  /// Eigen's quaternion of this rotation (to_quaternion: Hamilton, canonical sign).
  explicit operator Eigen::Quaternion<Scalar>() const { return to_quaternion(); }
  /// Eigen's angle-axis of this rotation (to_axis_angle: angle in [0, pi]).
  explicit operator Eigen::AngleAxis<Scalar>() const {
    const AxisAngle<Scalar> aa = to_axis_angle();
    return Eigen::AngleAxis<Scalar>(aa.angle, aa.axis);
  }
};

/// The adjoint action: R_ab * w_b is the RotationVector<A> of w_b, R w (Ad(R) = R), so that
/// R_ab exp(w_b) = exp(R_ab * w_b) R_ab. Any other frame stops at adjoint_must_accept.
template <class A, class B, class S, class F>
RotationVector<A, S> operator*(const Rotation<A, B, S>& r, const RotationVector<F, S>& w) {
  if constexpr (detail::adjoint_must_accept<B, F>::value) {
    return RotationVector<A, S>(Eigen::Matrix<S, 3, 1>(r.matrix() * w.eigen()));
  } else {
    return {};
  }
}
/// The adjoint action of a rotation (a transform without translation) on a twist:
/// R_ab * xi_b = (R rho, R omega), a Twist<A>.
template <class A, class B, class S, class F>
Twist<A, S> operator*(const Rotation<A, B, S>& r, const Twist<F, S>& xi) {
  if constexpr (detail::adjoint_must_accept<B, F>::value) {
    return Twist<A, S>(
        detail::stacked(r.matrix() * xi.eigen().template head<3>(), r.matrix() * xi.eigen().template tail<3>()));
  } else {
    return {};
  }
}

/// exp of so(3): the motion Rotation<F, F> of a rotation vector of F (Rotation::exp).
template <class F, class S>
Rotation<F, F, S> exp(const RotationVector<F, S>& w) {
  return Rotation<F, F, S>::exp(w);
}
/// log of SO(3): the rotation vector of F of a motion Rotation<F, F> (Rotation::log).
template <class F, class S>
RotationVector<F, S> log(const Rotation<F, F, S>& r) {
  return r.log();
}

/// Prints e.g. "AxisAngle(axis (0, 0, 1), 0.5 rad)".
template <class S>
std::ostream& operator<<(std::ostream& os, const AxisAngle<S>& a) {
  return os << "AxisAngle(axis (" << a.axis.x() << ", " << a.axis.y() << ", " << a.axis.z() << "), " << a.angle
            << " rad)";
}

/// Prints "Rotation<To, From>" and the matrix.
template <class To, class From, class S>
std::ostream& operator<<(std::ostream& os, const Rotation<To, From, S>& r) {
  const Eigen::IOFormat format(Eigen::StreamPrecision, 0, ", ", "\n", "  [", "]");
  return os << "Rotation<" << frame_name<To>() << ", " << frame_name<From>() << ">\n" << r.matrix().format(format);
}

/// Frame-free aliases, all on rtf::DefaultFrame.
using Rotation3d = Rotation<DefaultFrame, DefaultFrame, double>;
using Rotation3f = Rotation<DefaultFrame, DefaultFrame, float>;

}  // namespace rtf
