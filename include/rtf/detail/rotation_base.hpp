// rtf/detail/rotation_base.hpp: RotationBase, what SO(2) and SO(3) share: the matrix and its
// checked construction, inverse, relabel, cast and comparison (composition and action on
// points, shared with the transforms, are in rigid_map.hpp).
#pragma once

#include <Eigen/Core>

#include <optional>
#include <string>
#include <string_view>
#include <type_traits>

#include "rtf/detail/rigid_map.hpp"
#include "rtf/detail/rotation_check.hpp"
#include "rtf/detail/space.hpp"
#include "rtf/error.hpp"
#include "rtf/frame.hpp"
#include "rtf/tolerance.hpp"

namespace rtf::detail {

/// M, if it is a rotation within `tolerance`; else rtf::InvalidArgument naming
/// rtf::<kind>::from_matrix, the defect and its size (rotation_matrix_defect). Frame-free, so that each pair of frames
/// adds no code of its own.
template <class Scalar, int Dim>
Eigen::Matrix<Scalar, Dim, Dim> rotation_or_fail(const Eigen::Matrix<Scalar, Dim, Dim>& m, Scalar tolerance,
                                                 std::string_view kind) {
  const std::string defect = rotation_matrix_defect(m, tolerance);
  if (!defect.empty()) fail("rtf::" + std::string(kind) + "::from_matrix: " + defect);
  return m;
}
template <class Scalar, int Dim>
bool is_rotation(const Eigen::Matrix<Scalar, Dim, Dim>& m, Scalar tolerance) {
  return rotation_matrix_defect(m, tolerance).empty();
}

/// The matrix of a rotation, without frames: one class per scalar type and dimension, shared
/// by the rotations between every pair of frames (as CoordinateStorage is by points), so that
/// matrix(), which every operation reads, is compiled once and not once per pair: g++ -O2
/// spends a few million instructions on each instance of even a one-line member function.
template <class Scalar, int Dim>
class RotationStorage {
 public:
  using matrix_type = Eigen::Matrix<Scalar, Dim, Dim>;

  /// The matrix R_From^To: its columns are From's axes written in To.
  const matrix_type& matrix() const noexcept { return r_; }

 protected:
  explicit RotationStorage(const matrix_type& m) noexcept : r_(m) {}
  RTF_ALWAYS_INLINE explicit RotationStorage(const RotationFactors<Scalar, Dim>& f) noexcept
      : r_(rotation_product(f.left, f.right)) {}

  matrix_type r_;
};

/// An element of SO(Dim), Dim = 2 or 3, mapping coordinates in From to coordinates in To:
/// p_To = R p_From (active convention, column vectors). The public classes Rotation2 and
/// Rotation derive from it and add what only their dimension has (angles, quaternions, ...).
///
/// Invariant: matrix() is orthonormal with det +1, to the tolerance it was checked with
/// (or by construction, for rtf's own products, inverses and parameterizations).
template <class To, class From, class Scalar, int Dim>
class RotationBase : public RigidMap<rotation_kind, To, From, Scalar, Dim>, public RotationStorage<Scalar, Dim> {
  using Storage = RotationStorage<Scalar, Dim>;

 public:
  using typename RigidMap<rotation_kind, To, From, Scalar, Dim>::self_type;
  using typename Storage::matrix_type;
  /// The rotation class of this dimension between other frames or scalars.
  template <class NewTo, class NewFrom, class NewScalar = Scalar>
  using rotation_t = typename space<Dim>::template rotation<NewTo, NewFrom, NewScalar>;

  static self_type identity() { return self_type(); }

  /// Checked construction: M must be finite, max |M^T M - I| <= tolerance and
  /// |det M - 1| <= tolerance. Throws rtf::InvalidArgument naming the defect and its size.
  template <class Derived>
  static self_type from_matrix(const Eigen::MatrixBase<Derived>& m, Scalar tolerance = default_tolerance<Scalar>()) {
    check_shape<Derived>();
    return self_type(trusted, rotation_or_fail(matrix_type(m), tolerance, self_type::kind_name));
  }
  /// As from_matrix, but std::nullopt instead of an exception.
  template <class Derived>
  static std::optional<self_type> try_from_matrix(const Eigen::MatrixBase<Derived>& m,
                                                  Scalar tolerance = default_tolerance<Scalar>()) {
    check_shape<Derived>();
    const matrix_type r = m;
    if (!is_rotation(r, tolerance)) return std::nullopt;
    return self_type(trusted, r);
  }
  /// For callers who guarantee M is a rotation: checked by an assertion in debug builds
  /// only. Garbage in gives garbage out in release builds.
  template <class Derived>
  static self_type from_matrix_unchecked(const Eigen::MatrixBase<Derived>& m) {
    check_shape<Derived>();
    RTF_ASSERT(rotation_matrix_defect(m, default_tolerance<Scalar>()).empty() &&
               "rtf: from_matrix_unchecked: the matrix is not a rotation");
    return self_type(trusted, m);
  }

  /// R^-1 = R^T, with the frames swapped.
  rotation_t<From, To> inverse() const { return rotation_t<From, To>(trusted, r_.transpose()); }

  /// The same matrix with other frame tags: the one explicit, greppable way to say that a
  /// rotation between two frames also relates two others.
  template <class NewTo, class NewFrom>
  rotation_t<NewTo, NewFrom> relabel() const {
    return rotation_t<NewTo, NewFrom>(trusted, r_);
  }
  /// The same rotation in another scalar type (float <-> double, or an autodiff type).
  template <class NewScalar>
  rotation_t<To, From, NewScalar> cast() const {
    return rotation_t<To, From, NewScalar>(trusted, r_.template cast<NewScalar>());
  }
  /// True if every entry of the two matrices differs by at most `tolerance`.
  bool is_approx(const self_type& other, Scalar tolerance = default_tolerance<Scalar>()) const {
    return (r_ - other.matrix()).cwiseAbs().maxCoeff() <= tolerance;
  }

  /// The same motion written in another frame (similarity transformation, Spong,
  /// Hutchinson & Vidyasagar, Robot Modeling and Control, 2.3.1): for this A : X<F0, F0>
  /// and R01 : X<F0, F1>, A.expressed_in(R01) = R01^-1 A R01 : X<F1, F1>.
  template <class F1>
  rotation_t<F1, F1> expressed_in(const RotationBase<To, F1, Scalar, Dim>& r01) const {
    static_assert(same_frame<To, From>,
                  "rtf: frame mismatch: expressed_in applies to a motion X<F, F>, not to a map "
                  "between two frames");
    const matrix_type r10 = r01.matrix().transpose();
    return rotation_t<F1, F1>(trusted, rotation_product(rotation_product(r10, r_), r01.matrix()));
  }

  /// x = x * motion, for a motion of the From frame (a rotation about the current axes).
  template <class RightTo, class RightFrom, class RightScalar>
  self_type& operator*=(const RotationBase<RightTo, RightFrom, RightScalar, Dim>& motion) {
    if constexpr (compound_must_keep_frames<To, From, RightTo, RightFrom>::value &&
                  scalars_must_match<Scalar, RightScalar>::value) {
      r_ = rotation_product(r_, motion.matrix());
    }
    return static_cast<self_type&>(*this);
  }

 protected:
  static std::optional<self_type> try_from_verdict(Verdict<matrix_type>&& verdict) {
    if (!verdict.value) return std::nullopt;
    return self_type(trusted, *verdict.value);
  }

  RotationBase() : Storage(matrix_type::Identity()) {}
  RotationBase(trusted_t, const matrix_type& m) noexcept : Storage(m) {}
  RTF_ALWAYS_INLINE RotationBase(trusted_t, const RotationFactors<Scalar, Dim>& f) noexcept : Storage(f) {}
  /// Rotations of other frames or scalars never convert implicitly; the public classes'
  /// converting constructors call this only to say why (use inverse(), relabel<>() or cast<>()).
  template <class OtherTo, class OtherFrom, class OtherScalar>
  explicit RotationBase(const RotationBase<OtherTo, OtherFrom, OtherScalar, Dim>&) : Storage(matrix_type::Identity()) {
    static_assert(frames_must_be_equal<To, From, OtherTo, OtherFrom>::value);
    static_assert(scalars_must_match<Scalar, OtherScalar>::value);
  }

  template <class Derived>
  static constexpr void check_shape() {
    static_assert(Derived::RowsAtCompileTime == Dim && Derived::ColsAtCompileTime == Dim,
                  "rtf: a rotation of dimension n is built from an n x n matrix");
    static_assert(std::is_same_v<typename Derived::Scalar, Scalar>,
                  "rtf: scalar mismatch: the matrix's scalar type differs from the rotation's; "
                  "cast the matrix first");
  }

  using Storage::r_;
};

}  // namespace rtf::detail

namespace rtf {

/// Exact equality of the matrices (use is_approx to compare computed rotations).
template <class To, class From, class S, int Dim>
bool operator==(const detail::RotationBase<To, From, S, Dim>& a, const detail::RotationBase<To, From, S, Dim>& b) {
  return a.matrix() == b.matrix();
}
template <class To, class From, class S, int Dim>
bool operator!=(const detail::RotationBase<To, From, S, Dim>& a, const detail::RotationBase<To, From, S, Dim>& b) {
  return !(a == b);
}

}  // namespace rtf
