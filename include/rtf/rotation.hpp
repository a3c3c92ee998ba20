// rtf/rotation.hpp: Rotation<To, From>, an element of SO(3) mapping From coordinates to To.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <array>
#include <cmath>
#include <optional>
#include <ostream>
#include <string>
#include <type_traits>

#include "rtf/detail/rotation_check.hpp"
#include "rtf/error.hpp"
#include "rtf/frame.hpp"
#include "rtf/parameterize/axis_angle.hpp"
#include "rtf/parameterize/euler.hpp"
#include "rtf/parameterize/quaternion.hpp"
#include "rtf/point.hpp"
#include "rtf/tolerance.hpp"

namespace rtf {

namespace detail {
/// Tag of the constructors that skip validation: products and inverses of rotations are
/// rotations by construction, and checking them again would cost on the hot path.
struct trusted_t {
  explicit trusted_t() = default;
};
inline constexpr trusted_t trusted{};
}  // namespace detail

/// A rotation, element of SO(3), that maps coordinates in `From` to coordinates in `To`:
/// p_To = R p_From. Equally, the orientation of frame From relative to frame To: its
/// columns are From's x, y, z axes written in To (the lecture's R_From^To, "Rotations
/// in Three Dimensions"). Active convention, column vectors.
///
/// Invariant: matrix() is orthonormal with det +1, to the tolerance it was checked with.
/// Composition follows the frames, `Rotation<A, B> * Rotation<B, C> -> Rotation<A, C>`;
/// any other pairing is a compile error naming both frames.
template <class To, class From, class Scalar = double>
class Rotation {
 public:
  using scalar_type = Scalar;
  using to_frame = To;
  using from_frame = From;
  using matrix_type = Eigen::Matrix<Scalar, 3, 3>;

  /// The identity.
  Rotation() : r_(matrix_type::Identity()) {}

  /// From a 3x3 matrix, checked like `from_matrix` (throws rtf::InvalidArgument).
  template <class Derived>
  explicit Rotation(const Eigen::MatrixBase<Derived>& m) : Rotation(from_matrix(m)) {}

  /// From a quaternion, as from_quaternion (normalized; zero or non-finite throws).
  explicit Rotation(const Eigen::Quaternion<Scalar>& q) : Rotation(from_quaternion(q)) {}

  /// From an Eigen angle-axis, as from_axis_angle. The axis is normalized (Eigen requires
  /// the caller to do it); a zero or non-finite axis or angle throws rtf::InvalidArgument.
  explicit Rotation(const Eigen::AngleAxis<Scalar>& aa) : Rotation(from_axis_angle(aa.axis(), aa.angle())) {}

  /// Unvalidated construction for rtf's own operations (see detail::trusted_t).
  template <class Derived>
  Rotation(detail::trusted_t, const Eigen::MatrixBase<Derived>& m) : r_(m) {}

  /// Rotations of other frames or scalars never convert implicitly; this overload exists
  /// to say why (use inverse(), relabel<>() or cast<>()).
  template <class OtherTo, class OtherFrom, class OtherScalar>
  Rotation(const Rotation<OtherTo, OtherFrom, OtherScalar>&) {
    static_assert(detail::frames_must_be_equal<To, From, OtherTo, OtherFrom>::value);
    static_assert(detail::scalars_must_match<Scalar, OtherScalar>::value);
  }

  static Rotation identity() { return Rotation(); }

  /// Checked construction: M must be finite, max |M^T M - I| <= tolerance and
  /// |det M - 1| <= tolerance. Throws rtf::InvalidArgument naming the defect and its size.
  template <class Derived>
  static Rotation from_matrix(const Eigen::MatrixBase<Derived>& m,
                              Scalar tolerance = default_tolerance<Scalar>()) {
    check_shape<Derived>();
    const std::string defect = detail::rotation_matrix_defect(m, tolerance);
    if (!defect.empty()) throw InvalidArgument("rtf::Rotation::from_matrix: " + defect);
    return Rotation(detail::trusted, m);
  }

  /// As from_matrix, but std::nullopt instead of an exception.
  template <class Derived>
  static std::optional<Rotation> try_from_matrix(const Eigen::MatrixBase<Derived>& m,
                                                 Scalar tolerance = default_tolerance<Scalar>()) {
    check_shape<Derived>();
    if (!detail::rotation_matrix_defect(m, tolerance).empty()) return std::nullopt;
    return Rotation(detail::trusted, m);
  }

  /// For callers who guarantee M is in SO(3): checked by an assertion in debug builds
  /// only. Garbage in gives garbage out in release builds.
  template <class Derived>
  static Rotation from_matrix_unchecked(const Eigen::MatrixBase<Derived>& m) {
    check_shape<Derived>();
    RTF_ASSERT(detail::rotation_matrix_defect(m, default_tolerance<Scalar>()).empty() &&
               "rtf::Rotation::from_matrix_unchecked: matrix is not in SO(3)");
    return Rotation(detail::trusted, m);
  }

  /// The rotation nearest to M in the Frobenius norm: U diag(1, 1, det(U V^T)) V^T from
  /// the SVD M = U S V^T (the polar factor, with a reflection turned into the nearest
  /// rotation). Throws rtf::InvalidArgument if M is not finite or has rank < 2, where
  /// the nearest rotation is not unique.
  template <class Derived>
  static Rotation nearest(const Eigen::MatrixBase<Derived>& m) {
    check_shape<Derived>();
    if (!m.allFinite()) throw InvalidArgument("rtf::Rotation::nearest: matrix has a NaN or Inf entry");
    const matrix_type a = m;
    const Eigen::JacobiSVD<matrix_type> svd(a, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const auto& sigma = svd.singularValues();
    if (!(sigma(1) > std::numeric_limits<Scalar>::epsilon() * sigma(0))) {
      throw InvalidArgument("rtf::Rotation::nearest: matrix has rank < 2; its nearest rotation is not unique");
    }
    matrix_type u = svd.matrixU();
    const matrix_type& v = svd.matrixV();
    if ((u * v.transpose()).determinant() < Scalar(0)) u.col(2) = -u.col(2);
    return Rotation(detail::trusted, u * v.transpose());
  }

  /// Re-orthonormalizes a rotation that drifted from SO(3) through long chains of
  /// products: Newton's iteration X <- (X + X^-T) / 2 for the orthogonal polar factor,
  /// which is the nearest rotation when det > 0. Converges quadratically; a drift of
  /// 1e-10 is gone after two steps. Precondition: the matrix is near SO(3) (any product
  /// of rtf rotations is); for arbitrary matrices use nearest(). Interval: in double,
  /// once every 1000 products keeps a chain in SO(3) to 1e-9 or better (tested over 1e5
  /// products).
  Rotation normalized() const {
    using std::abs;
    matrix_type x = r_;
    for (int step = 0; step < 8; ++step) {
      const matrix_type next = Scalar(0.5) * (x + x.inverse().transpose());
      const Scalar change = (next - x).cwiseAbs().maxCoeff();
      x = next;
      if (!(change > std::numeric_limits<Scalar>::epsilon())) break;
    }
    return Rotation(detail::trusted, x);
  }

  // -- Axis-angle and rotation vector (DESIGN 5; lecture "Axis/Angle Representation") ----

  /// The rotation by `angle` (radians, right-hand rule) about `axis` (any non-zero
  /// length; normalized here), by Rodrigues' formula R_k,theta. Throws
  /// rtf::InvalidArgument for a zero or non-finite axis or a NaN or Inf angle.
  template <class Derived>
  static Rotation from_axis_angle(const Eigen::MatrixBase<Derived>& axis, Scalar angle) {
    const Eigen::Matrix<Scalar, 3, 1> k = checked_axis(axis);
    return Rotation(detail::trusted, detail::rodrigues(k, checked_angle(angle)));
  }
  static Rotation from_axis_angle(const AxisAngle<Scalar>& aa) { return from_axis_angle(aa.axis, aa.angle); }

  /// Axis and angle with the angle in [0, pi] (see AxisAngle for the axis at 0 and pi).
  /// Exact at every angle: see detail::so3_log for the method near 0 and near pi.
  AxisAngle<Scalar> to_axis_angle() const { return detail::axis_angle_from_matrix(r_); }

  /// The rotation angle in [0, pi].
  Scalar angle() const { return to_axis_angle().angle; }

  /// From the rotation vector r = angle * axis (the lecture's r = theta k). Throws
  /// rtf::InvalidArgument if r has a NaN or Inf component; r = 0 is the identity.
  template <class Derived>
  static Rotation from_rotation_vector(const Eigen::MatrixBase<Derived>& r) {
    if (!r.allFinite()) throw InvalidArgument("rtf::Rotation::from_rotation_vector: vector has a NaN or Inf entry");
    return exp(r);
  }
  /// The rotation vector angle * axis, with angle in [0, pi].
  Eigen::Matrix<Scalar, 3, 1> to_rotation_vector() const { return detail::so3_log(r_); }

  /// exp of so(3): the rotation by |omega| about omega, Taylor series near 0 so that
  /// autodiff scalars stay finite at the identity. Unchecked, for optimizers: a NaN or
  /// Inf component gives NaN entries (use from_rotation_vector for checked input).
  template <class Derived>
  static Rotation exp(const Eigen::MatrixBase<Derived>& omega) {
    static_assert(Derived::SizeAtCompileTime == 3, "rtf: Rotation::exp takes a 3-vector");
    return Rotation(detail::trusted, detail::so3_exp(Eigen::Matrix<Scalar, 3, 1>(omega)));
  }
  /// log of SO(3): the rotation vector omega with |omega| in [0, pi], exact near 0 and pi.
  Eigen::Matrix<Scalar, 3, 1> log() const { return detail::so3_log(r_); }

  // -- Quaternions (Hamilton convention, as Eigen's: v' = q v q*) ---------------------

  /// From a quaternion. A non-unit quaternion is normalized (its rotation is that of
  /// q / |q|); a zero or non-finite one throws rtf::InvalidArgument.
  static Rotation from_quaternion(const Eigen::Quaternion<Scalar>& q) {
    return Rotation(detail::trusted, detail::matrix_from_unit_quaternion(checked_unit(q)));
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
  /// The unit quaternion, canonical w >= 0, by Shepperd's method (stable in all four
  /// branches; see detail::quaternion_from_matrix).
  Eigen::Quaternion<Scalar> to_quaternion() const { return detail::quaternion_from_matrix(r_); }

  // -- Euler angles (DESIGN 5; lecture "Euler Angles" and "Roll, Pitch, Yaw") -----------

  /// From Euler angles in the order the rotations are applied: intrinsic<A, B, C> gives
  /// R_A(a1) R_B(a2) R_C(a3), extrinsic<A, B, C> gives R_C(a3) R_B(a2) R_A(a1). Throws
  /// rtf::InvalidArgument for a NaN or Inf angle.
  template <class Seq>
  static Rotation from_euler(Scalar a1, Scalar a2, Scalar a3) {
    checked_angle(a1);
    checked_angle(a2);
    checked_angle(a3);
    return Rotation(detail::trusted, detail::euler_matrix<Seq>(a1, a2, a3));
  }
  template <class Seq>
  static Rotation from_euler(const std::array<Scalar, 3>& a) {
    return from_euler<Seq>(a[0], a[1], a[2]);
  }
  /// Both Euler-angle solutions for the sequence, and gimbal lock (see EulerAngles).
  template <class Seq>
  EulerAngles<Scalar> to_euler() const {
    return detail::euler_from_matrix<Seq>(r_);
  }

  /// The 3x3 matrix R_From^To.
  const matrix_type& matrix() const noexcept { return r_; }

  /// From's axes written in To: the columns of the matrix (the lecture's n, s, a).
  Vector<To, Scalar> x_axis() const { return Vector<To, Scalar>(r_.col(0)); }
  Vector<To, Scalar> y_axis() const { return Vector<To, Scalar>(r_.col(1)); }
  Vector<To, Scalar> z_axis() const { return Vector<To, Scalar>(r_.col(2)); }

  /// R^-1 = R^T, with the frames swapped.
  Rotation<From, To, Scalar> inverse() const {
    return Rotation<From, To, Scalar>(detail::trusted, r_.transpose());
  }

  /// The same motion written in another frame (similarity transformation, lecture
  /// "Similarity Transformations"): for this A : Rotation<F0, F0> and R01 : Rotation<F0, F1>,
  /// A.expressed_in(R01) = R01^-1 A R01 : Rotation<F1, F1>.
  template <class F1>
  Rotation<F1, F1, Scalar> expressed_in(const Rotation<To, F1, Scalar>& r01) const {
    static_assert(detail::same_frame<To, From>,
                  "rtf: frame mismatch: expressed_in applies to a motion Rotation<F, F>, "
                  "not to a rotation between two frames");
    return Rotation<F1, F1, Scalar>(detail::trusted, r01.matrix().transpose() * r_ * r01.matrix());
  }

  /// The same matrix with other frame tags: the one explicit, greppable way to say that
  /// a rotation between two frames also relates two others.
  template <class NewTo, class NewFrom>
  Rotation<NewTo, NewFrom, Scalar> relabel() const {
    return Rotation<NewTo, NewFrom, Scalar>(detail::trusted, r_);
  }

  /// The same rotation in another scalar type (float <-> double, or an autodiff type).
  template <class NewScalar>
  Rotation<To, From, NewScalar> cast() const {
    return Rotation<To, From, NewScalar>(detail::trusted, r_.template cast<NewScalar>());
  }

  /// True if every entry of the two matrices differs by at most `tolerance`.
  bool is_approx(const Rotation& other, Scalar tolerance = default_tolerance<Scalar>()) const {
    return (r_ - other.r_).cwiseAbs().maxCoeff() <= tolerance;
  }

  /// Eigen's quaternion of this rotation (to_quaternion: Hamilton, w >= 0).
  explicit operator Eigen::Quaternion<Scalar>() const { return to_quaternion(); }
  /// Eigen's angle-axis of this rotation (to_axis_angle: angle in [0, pi]).
  explicit operator Eigen::AngleAxis<Scalar>() const {
    const AxisAngle<Scalar> aa = to_axis_angle();
    return Eigen::AngleAxis<Scalar>(aa.angle, aa.axis);
  }

 private:
  template <class Derived>
  static constexpr void check_shape() {
    static_assert(Derived::RowsAtCompileTime == 3 && Derived::ColsAtCompileTime == 3,
                  "rtf: a Rotation is built from a 3x3 matrix");
    static_assert(std::is_same_v<typename Derived::Scalar, Scalar>,
                  "rtf: scalar mismatch: the matrix's scalar type differs from the Rotation's; "
                  "cast the matrix first");
  }

  static Eigen::Quaternion<Scalar> checked_unit(const Eigen::Quaternion<Scalar>& q) {
    const Scalar n = q.norm();
    if (!q.coeffs().allFinite() || !(n > Scalar(0))) {
      throw InvalidArgument("rtf::Rotation: quaternion is zero or not finite; it has no rotation");
    }
    return Eigen::Quaternion<Scalar>(q.coeffs() / n);
  }
  template <class Derived>
  static Eigen::Matrix<Scalar, 3, 1> checked_axis(const Eigen::MatrixBase<Derived>& axis_in) {
    static_assert(Derived::SizeAtCompileTime == 3, "rtf: a rotation axis is a 3-vector");
    const Eigen::Matrix<Scalar, 3, 1> axis = axis_in;
    const Scalar n = axis.norm();
    if (!axis.allFinite() || !(n > Scalar(0))) {
      throw InvalidArgument("rtf::Rotation: rotation axis is zero or not finite");
    }
    return axis / n;
  }
  static Scalar checked_angle(Scalar angle) {
    using std::isfinite;
    if (!isfinite(angle)) throw InvalidArgument("rtf::Rotation: rotation angle is NaN or Inf");
    return angle;
  }

  matrix_type r_;
};

/// Rotation<A, B> * Rotation<B, C> -> Rotation<A, C> (the lecture's R_2^0 = R_1^0 R_2^1).
template <class A, class B, class C, class D, class S1, class S2>
Rotation<A, D, S1> operator*(const Rotation<A, B, S1>& left, const Rotation<C, D, S2>& right) {
  constexpr bool ok = detail::frames_must_chain<A, B, C, D>::value && detail::scalars_must_match<S1, S2>::value;
  if constexpr (ok) {
    return Rotation<A, D, S1>(detail::trusted, left.matrix() * right.matrix());
  } else {
    return {};
  }
}

/// Rotation<A, B> applied to a free vector in B gives the same vector in A.
template <class A, class B, class F, class S1, class S2>
Vector<A, S1> operator*(const Rotation<A, B, S1>& r, const Vector<F, S2>& v) {
  constexpr bool ok = detail::map_must_accept<B, F>::value && detail::scalars_must_match<S1, S2>::value;
  if constexpr (ok) {
    return Vector<A, S1>(Eigen::Matrix<S1, 3, 1>(r.matrix() * v.eigen()));
  } else {
    return {};
  }
}

/// Rotation<A, B> applied to a point in B (about the common origin of A and B).
template <class A, class B, class F, class S1, class S2>
Point<A, S1> operator*(const Rotation<A, B, S1>& r, const Point<F, S2>& p) {
  constexpr bool ok = detail::map_must_accept<B, F>::value && detail::scalars_must_match<S1, S2>::value;
  if constexpr (ok) {
    return Point<A, S1>(Eigen::Matrix<S1, 3, 1>(r.matrix() * p.eigen()));
  } else {
    return {};
  }
}

/// Rotation<A, B> applied to a batch of points in B, as one matrix product.
template <class A, class B, class F, class S1, class S2>
Points<A, S1> operator*(const Rotation<A, B, S1>& r, const Points<F, S2>& p) {
  constexpr bool ok = detail::map_must_accept<B, F>::value && detail::scalars_must_match<S1, S2>::value;
  if constexpr (ok) {
    return Points<A, S1>(r.matrix() * p.eigen());
  } else {
    return {};
  }
}

/// Exact equality of the matrices (use is_approx to compare computed rotations).
template <class To, class From, class S>
bool operator==(const Rotation<To, From, S>& a, const Rotation<To, From, S>& b) {
  return a.matrix() == b.matrix();
}
template <class To, class From, class S>
bool operator!=(const Rotation<To, From, S>& a, const Rotation<To, From, S>& b) {
  return !(a == b);
}

/// Prints "Rotation<To, From>" and the matrix.
template <class To, class From, class S>
std::ostream& operator<<(std::ostream& os, const Rotation<To, From, S>& r) {
  const Eigen::IOFormat format(Eigen::StreamPrecision, 0, ", ", "\n", "  [", "]");
  return os << "Rotation<" << frame_name<To>() << ", " << frame_name<From>() << ">\n"
            << r.matrix().format(format);
}

/// Frame-free aliases, all on rtf::DefaultFrame.
using Rotation3d = Rotation<DefaultFrame, DefaultFrame, double>;
using Rotation3f = Rotation<DefaultFrame, DefaultFrame, float>;

}  // namespace rtf
