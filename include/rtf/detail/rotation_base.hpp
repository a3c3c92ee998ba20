// rtf/detail/rotation_base.hpp: RotationBase, what SO(2) and SO(3) share: the matrix and its
// checked construction, inverse, relabel, cast, comparison, composition and action on points.
#pragma once

#include <Eigen/Core>

#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

#include "rtf/detail/rotation_check.hpp"
#include "rtf/detail/space.hpp"
#include "rtf/error.hpp"
#include "rtf/frame.hpp"
#include "rtf/point.hpp"
#include "rtf/tolerance.hpp"

namespace rtf::detail {

/// Tag of the constructors that skip validation: products and inverses of rotations are
/// rotations by construction, and checking them again would cost on the hot path.
struct trusted_t {
  explicit trusted_t() = default;
};
inline constexpr trusted_t trusted{};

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

/// An element of SO(Dim), Dim = 2 or 3, mapping coordinates in From to coordinates in To:
/// p_To = R p_From (active convention, column vectors). The public classes Rotation2 and
/// Rotation derive from it and add what only their dimension has (angles, quaternions, ...).
///
/// Invariant: matrix() is orthonormal with det +1, to the tolerance it was checked with
/// (or by construction, for rtf's own products, inverses and parameterizations).
template <class To, class From, class Scalar, int Dim>
class RotationBase {
 public:
  using scalar_type = Scalar;
  using to_frame = To;
  using from_frame = From;
  static constexpr int dimension = Dim;
  static constexpr product_family family = product_family::rigid;
  using matrix_type = Eigen::Matrix<Scalar, Dim, Dim>;
  /// The rotation class of this dimension between other frames or scalars.
  template <class NewTo, class NewFrom, class NewScalar = Scalar>
  using rotation_t = typename space<Dim>::template rotation<NewTo, NewFrom, NewScalar>;
  using self_type = rotation_t<To, From>;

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

  /// The matrix R_From^To: its columns are From's axes written in To.
  const matrix_type& matrix() const noexcept { return r_; }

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
    return rotation_t<F1, F1>(trusted, r01.matrix().transpose() * r_ * r01.matrix());
  }

  /// x = x * motion, for a motion of the From frame (a rotation about the current axes).
  template <class RightTo, class RightFrom, class RightScalar>
  self_type& operator*=(const RotationBase<RightTo, RightFrom, RightScalar, Dim>& motion) {
    if constexpr (compound_must_keep_frames<To, From, RightTo, RightFrom>::value &&
                  scalars_must_match<Scalar, RightScalar>::value) {
      r_ = r_ * motion.matrix();
    }
    return static_cast<self_type&>(*this);
  }

 protected:
  static std::optional<self_type> try_from_verdict(Verdict<matrix_type>&& verdict) {
    if (!verdict.value) return std::nullopt;
    return self_type(trusted, *verdict.value);
  }

  RotationBase() : r_(matrix_type::Identity()) {}
  RotationBase(trusted_t, const matrix_type& m) noexcept : r_(m) {}
  /// Rotations of other frames or scalars never convert implicitly; the public classes'
  /// converting constructors call this only to say why (use inverse(), relabel<>() or cast<>()).
  template <class OtherTo, class OtherFrom, class OtherScalar>
  explicit RotationBase(const RotationBase<OtherTo, OtherFrom, OtherScalar, Dim>&) : r_(matrix_type::Identity()) {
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

  matrix_type r_;
};

}  // namespace rtf::detail

namespace rtf {

/// Rotation<A, B> * Rotation<B, C> -> Rotation<A, C>, in the plane or in space: R_C^A =
/// R_B^A R_C^B (Spong, Hutchinson & Vidyasagar, Robot Modeling and Control, 2.4).
template <class A, class B, class C, class D, class S1, class S2, int D1, int D2>
typename detail::space<D1>::template rotation<A, D, S1> operator*(const detail::RotationBase<A, B, S1, D1>& left,
                                                                  const detail::RotationBase<C, D, S2, D2>& right) {
  using Result = typename detail::space<D1>::template rotation<A, D, S1>;
  constexpr bool ok = detail::maps_must_compose<A, B, C, D, S1, S2, D1, D2>::value;
  if constexpr (ok) {
    return Result(detail::trusted, left.matrix() * right.matrix());
  } else {
    return Result();
  }
}

/// Rotation<A, B> applied to a point or a free vector of B, of the same dimension: the same
/// position or direction with coordinates in A (a point rotates about the common origin).
template <class A, class B, class S1, int D1, template <class, class> class Kind, class F, class S2, int D2>
Kind<A, S1> operator*(const detail::RotationBase<A, B, S1, D1>& r, const detail::Coordinates<Kind, F, S2, D2>& x) {
  constexpr bool ok = detail::map_must_act<B, F, S1, S2, D1, D2>::value;
  if constexpr (ok) {
    return Kind<A, S1>(Eigen::Matrix<S1, D1, 1>(r.matrix() * x.eigen()));
  } else {
    return Kind<A, S1>();
  }
}

/// Rotation<A, B> applied to a batch of points of B, as one matrix product.
template <class A, class B, class S1, int D1, class F, class S2>
Points<A, S1> operator*(const detail::RotationBase<A, B, S1, D1>& r, const Points<F, S2>& p) {
  constexpr bool ok = detail::dimensions_must_match<D1, 3, F>::value && detail::map_must_accept<B, F>::value &&
                      detail::scalars_must_match<S1, S2>::value;
  if constexpr (ok) {
    return Points<A, S1>(r.matrix() * p.eigen());
  } else {
    return Points<A, S1>();
  }
}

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
