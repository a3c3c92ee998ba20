// rtf/rotation.hpp: Rotation<To, From>, an element of SO(3) mapping From coordinates to To.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <cmath>
#include <optional>
#include <ostream>
#include <string>
#include <type_traits>

#include "rtf/detail/so3_check.hpp"
#include "rtf/error.hpp"
#include "rtf/frame.hpp"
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

  /// From a quaternion (Hamilton convention, as Eigen's). A non-unit quaternion is
  /// normalized; a zero or non-finite one throws rtf::InvalidArgument.
  explicit Rotation(const Eigen::Quaternion<Scalar>& q) : r_(checked_unit(q).toRotationMatrix()) {}

  /// From an Eigen angle-axis. The axis is normalized (Eigen requires the caller to do
  /// it); a zero or non-finite axis or angle throws rtf::InvalidArgument.
  explicit Rotation(const Eigen::AngleAxis<Scalar>& aa)
      : r_(Eigen::AngleAxis<Scalar>(checked_angle(aa.angle()), checked_axis(aa.axis())).toRotationMatrix()) {}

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
    const std::string defect = detail::so3_defect(m, tolerance);
    if (!defect.empty()) throw InvalidArgument("rtf::Rotation::from_matrix: " + defect);
    return Rotation(detail::trusted, m);
  }

  /// As from_matrix, but std::nullopt instead of an exception.
  template <class Derived>
  static std::optional<Rotation> try_from_matrix(const Eigen::MatrixBase<Derived>& m,
                                                 Scalar tolerance = default_tolerance<Scalar>()) {
    check_shape<Derived>();
    if (!detail::so3_defect(m, tolerance).empty()) return std::nullopt;
    return Rotation(detail::trusted, m);
  }

  /// For callers who guarantee M is in SO(3): checked by an assertion in debug builds
  /// only. Garbage in gives garbage out in release builds.
  template <class Derived>
  static Rotation from_matrix_unchecked(const Eigen::MatrixBase<Derived>& m) {
    check_shape<Derived>();
    RTF_ASSERT(detail::so3_defect(m, default_tolerance<Scalar>()).empty() &&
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
  /// of rtf rotations is); for arbitrary matrices use nearest().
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

  /// Eigen's quaternion of this rotation (Hamilton convention).
  explicit operator Eigen::Quaternion<Scalar>() const { return Eigen::Quaternion<Scalar>(r_); }
  /// Eigen's angle-axis of this rotation.
  explicit operator Eigen::AngleAxis<Scalar>() const { return Eigen::AngleAxis<Scalar>(r_); }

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
    using std::isfinite;
    if (!q.coeffs().allFinite() || !(n > Scalar(0))) {
      throw InvalidArgument("rtf::Rotation: quaternion is zero or not finite; it has no rotation");
    }
    return Eigen::Quaternion<Scalar>(q.coeffs() / n);
  }
  static Eigen::Matrix<Scalar, 3, 1> checked_axis(const Eigen::Matrix<Scalar, 3, 1>& axis) {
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
