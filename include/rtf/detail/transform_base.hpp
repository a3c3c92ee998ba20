// rtf/detail/transform_base.hpp: TransformBase, what SE(2) and SE(3) share: a rotation and a
// translation, checked construction from the homogeneous matrix, inverse, composition, action.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

#include "rtf/detail/rotation_base.hpp"
#include "rtf/detail/rotation_check.hpp"
#include "rtf/detail/space.hpp"
#include "rtf/error.hpp"
#include "rtf/frame.hpp"
#include "rtf/point.hpp"
#include "rtf/tolerance.hpp"

namespace rtf::detail {

/// The rotation matrix and translation of a rigid motion, without frames: what the
/// frame-free halves of the operations below return. Every frame-typed operation is a
/// one-line forwarder to one of these, so that a program with many pairs of frames compiles
/// each operation once per scalar type, not once per pair.
template <class Scalar, int Dim>
struct RigidParts {
  Eigen::Matrix<Scalar, Dim, Dim> r;
  Eigen::Matrix<Scalar, Dim, 1> d;
};

/// [R1 d1][R2 d2] = [R1 R2, R1 d2 + d1].
template <class Scalar, int Dim>
RigidParts<Scalar, Dim> compose_rigid(const Eigen::Matrix<Scalar, Dim, Dim>& r1,
                                      const Eigen::Matrix<Scalar, Dim, 1>& d1,
                                      const Eigen::Matrix<Scalar, Dim, Dim>& r2,
                                      const Eigen::Matrix<Scalar, Dim, 1>& d2) noexcept {
  return {r1 * r2, r1 * d2 + d1};
}

/// [R d]^-1 = [R^T, -R^T d].
template <class Scalar, int Dim>
RigidParts<Scalar, Dim> invert_rigid(const Eigen::Matrix<Scalar, Dim, Dim>& r,
                                     const Eigen::Matrix<Scalar, Dim, 1>& d) noexcept {
  RigidParts<Scalar, Dim> inverse{r.transpose(), {}};
  inverse.d = -(inverse.r * d);
  return inverse;
}

/// R p + d.
template <class Scalar, int Dim>
Eigen::Matrix<Scalar, Dim, 1> apply_rigid(const Eigen::Matrix<Scalar, Dim, Dim>& r,
                                          const Eigen::Matrix<Scalar, Dim, 1>& d,
                                          const Eigen::Matrix<Scalar, Dim, 1>& p) noexcept {
  return r * p + d;
}

/// Empty if H is a rigid transform of dimension Dim within `tolerance`, otherwise a sentence
/// naming the first defect: a non-finite entry, the last row, or the rotation block's.
template <int Dim, class Derived>
std::string rigid_matrix_defect(const Eigen::MatrixBase<Derived>& h, typename Derived::Scalar tolerance) {
  using Scalar = typename Derived::Scalar;
  static_assert(Derived::RowsAtCompileTime == Dim + 1 && Derived::ColsAtCompileTime == Dim + 1,
                "rtf: a rigid transform of dimension n is built from its (n + 1) x (n + 1) homogeneous matrix");
  std::ostringstream why;
  if (!h.allFinite()) {
    why << "matrix has a NaN or Inf entry:\n" << h;
    return why.str();
  }
  Eigen::Matrix<Scalar, 1, Dim + 1> expected = Eigen::Matrix<Scalar, 1, Dim + 1>::Zero();
  expected(Dim) = Scalar(1);
  const Scalar last_row_error = (h.template bottomRows<1>() - expected).cwiseAbs().maxCoeff();
  if (!(last_row_error <= tolerance)) {
    why << "last row is (" << h.template bottomRows<1>() << "), a rigid transform has (" << expected
        << "); max deviation " << last_row_error << " exceeds the tolerance " << tolerance
        << " (a general homogeneous matrix is a Projective)";
    return why.str();
  }
  const std::string rotation_defect = rotation_matrix_defect(h.template topLeftCorner<Dim, Dim>(), tolerance);
  if (!rotation_defect.empty()) return "rotation block: " + rotation_defect;
  return {};
}

/// H, if it is a rigid transform within `tolerance`; else rtf::InvalidArgument naming
/// rtf::<kind>::from_matrix and the defect (rigid_matrix_defect).
template <int Dim, class Scalar>
Eigen::Matrix<Scalar, Dim + 1, Dim + 1> rigid_or_fail(const Eigen::Matrix<Scalar, Dim + 1, Dim + 1>& h,
                                                      Scalar tolerance, std::string_view kind) {
  const std::string defect = rigid_matrix_defect<Dim>(h, tolerance);
  if (!defect.empty()) fail("rtf::" + std::string(kind) + "::from_matrix: " + defect);
  return h;
}

/// An element of SE(Dim), Dim = 2 or 3: the rigid motion p_To = R p_From + d, homogeneous
/// matrix [R d; 0 1] (Spong, Hutchinson & Vidyasagar, Robot Modeling and Control, 2.7).
/// Equally the pose of frame From in To: rotation() holds From's axes in To, translation()
/// the position of From's origin in To. The public classes Transform2 and Transform derive
/// from it. Stored as the rotation and the translation, nothing else.
template <class To, class From, class Scalar, int Dim>
class TransformBase {
 public:
  using scalar_type = Scalar;
  using to_frame = To;
  using from_frame = From;
  static constexpr int dimension = Dim;
  static constexpr product_family family = product_family::rigid;
  using rotation_type = typename space<Dim>::template rotation<To, From, Scalar>;
  using translation_type = typename space<Dim>::template vector<To, Scalar>;
  using matrix_type = Eigen::Matrix<Scalar, Dim + 1, Dim + 1>;
  using rotation_matrix_type = Eigen::Matrix<Scalar, Dim, Dim>;
  using translation_vector_type = Eigen::Matrix<Scalar, Dim, 1>;
  /// The transform class of this dimension between other frames or scalars.
  template <class NewTo, class NewFrom, class NewScalar = Scalar>
  using transform_t = typename space<Dim>::template transform<NewTo, NewFrom, NewScalar>;
  using self_type = transform_t<To, From>;

  static self_type identity() { return self_type(); }
  /// A pure translation by d (in To).
  static self_type from_translation(const translation_type& translation) {
    return self_type(rotation_type(), translation);
  }

  /// Checked construction from the homogeneous matrix: finite, the rotation block a
  /// rotation (see rotation_matrix_defect) and the last row (0 ... 0 1), each within
  /// `tolerance`. Throws rtf::InvalidArgument naming the defect and its size.
  template <class Derived>
  static self_type from_matrix(const Eigen::MatrixBase<Derived>& h, Scalar tolerance = default_tolerance<Scalar>()) {
    check_shape<Derived>();
    return unchecked(rigid_or_fail<Dim>(matrix_type(h), tolerance, self_type::kind_name));
  }
  /// As from_matrix, but std::nullopt instead of an exception.
  template <class Derived>
  static std::optional<self_type> try_from_matrix(const Eigen::MatrixBase<Derived>& h,
                                                  Scalar tolerance = default_tolerance<Scalar>()) {
    check_shape<Derived>();
    const matrix_type m = h;
    if (!rigid_matrix_defect<Dim>(m, tolerance).empty()) return std::nullopt;
    return unchecked(m);
  }
  /// For callers who guarantee H is a rigid transform: checked by an assertion in debug
  /// builds only.
  template <class Derived>
  static self_type from_matrix_unchecked(const Eigen::MatrixBase<Derived>& h) {
    check_shape<Derived>();
    RTF_ASSERT(rigid_matrix_defect<Dim>(h, default_tolerance<Scalar>()).empty() &&
               "rtf: from_matrix_unchecked: the matrix is not a rigid transform");
    return unchecked(h);
  }

  const rotation_type& rotation() const noexcept { return rotation_; }
  /// The translation d: the origin of From, written in To.
  const translation_type& translation() const noexcept { return translation_; }
  /// The origin of From as a point of To (the same coordinates as translation()).
  point_t<To, Scalar, Dim> origin() const { return point_t<To, Scalar, Dim>(translation_.eigen()); }

  /// The homogeneous matrix [R d; 0 ... 0 1].
  matrix_type matrix() const {
    matrix_type h = matrix_type::Identity();
    h.template topLeftCorner<Dim, Dim>() = rotation_.matrix();
    h.template topRightCorner<Dim, 1>() = translation_.eigen();
    return h;
  }

  /// H^-1 = [R^T, -R^T d], with the frames swapped.
  transform_t<From, To> inverse() const {
    return transform_t<From, To>(trusted, invert_rigid(rotation_.matrix(), translation_.eigen()));
  }

  /// Re-orthonormalizes the rotation after long chains of products (see normalized() of
  /// the rotation class).
  self_type normalized() const { return self_type(rotation_.normalized(), translation_); }

  /// The same transform with other frame tags, said explicitly.
  template <class NewTo, class NewFrom>
  transform_t<NewTo, NewFrom> relabel() const {
    return transform_t<NewTo, NewFrom>(rotation_.template relabel<NewTo, NewFrom>(),
                                       translation_.template relabel<NewTo>());
  }
  /// The same transform in another scalar type.
  template <class NewScalar>
  transform_t<To, From, NewScalar> cast() const {
    return transform_t<To, From, NewScalar>(rotation_.template cast<NewScalar>(),
                                            translation_.template cast<NewScalar>());
  }
  /// True if the rotations agree entrywise within `tolerance` and the translations within
  /// `tolerance * max(1, |d|)` (translations carry the units of the scene).
  bool is_approx(const self_type& other, Scalar tolerance = default_tolerance<Scalar>()) const {
    using std::max;
    const Scalar scale = max(
        Scalar(1), max(translation_.eigen().cwiseAbs().maxCoeff(), other.translation().eigen().cwiseAbs().maxCoeff()));
    return rotation_.is_approx(other.rotation(), tolerance) &&
           (translation_.eigen() - other.translation().eigen()).cwiseAbs().maxCoeff() <= tolerance * scale;
  }

  /// The same rigid motion written in another frame (similarity): for this
  /// A : X<F0, F0> and H01 : X<F0, F1>, A.expressed_in(H01) = H01^-1 A H01 : X<F1, F1>.
  template <class F1>
  transform_t<F1, F1> expressed_in(const TransformBase<To, F1, Scalar, Dim>& h01) const {
    static_assert(same_frame<To, From>,
                  "rtf: frame mismatch: expressed_in applies to a motion X<F, F>, not to a map "
                  "between two frames");
    return h01.inverse() * static_cast<const self_type&>(*this) * h01;
  }

  /// x = x * motion, for a motion of the From frame (about the current axes).
  template <class RightTo, class RightFrom, class RightScalar>
  self_type& operator*=(const TransformBase<RightTo, RightFrom, RightScalar, Dim>& motion) {
    return compound(motion);
  }
  template <class RightTo, class RightFrom, class RightScalar>
  self_type& operator*=(const RotationBase<RightTo, RightFrom, RightScalar, Dim>& motion) {
    return compound(motion);
  }

 protected:
  TransformBase() = default;
  TransformBase(const rotation_type& rotation, const translation_type& translation) noexcept
      : rotation_(rotation), translation_(translation) {}
  TransformBase(trusted_t, const rotation_matrix_type& r, const translation_vector_type& d) noexcept
      : rotation_(trusted, r), translation_(d) {}
  TransformBase(trusted_t, const RigidParts<Scalar, Dim>& parts) noexcept
      : rotation_(trusted, parts.r), translation_(parts.d) {}
  /// Transforms of other frames or scalars never convert implicitly; the public classes'
  /// converting constructors call this only to say why (use inverse(), relabel<>() or cast<>()).
  template <class OtherTo, class OtherFrom, class OtherScalar>
  explicit TransformBase(const TransformBase<OtherTo, OtherFrom, OtherScalar, Dim>&) {
    static_assert(frames_must_be_equal<To, From, OtherTo, OtherFrom>::value);
    static_assert(scalars_must_match<Scalar, OtherScalar>::value);
  }

 private:
  template <class Derived>
  static constexpr void check_shape() {
    static_assert(Derived::RowsAtCompileTime == Dim + 1 && Derived::ColsAtCompileTime == Dim + 1,
                  "rtf: a rigid transform of dimension n is built from its (n + 1) x (n + 1) homogeneous matrix");
    static_assert(std::is_same_v<typename Derived::Scalar, Scalar>,
                  "rtf: scalar mismatch: the matrix's scalar type differs from the transform's; cast the matrix first");
  }

  template <class Motion>
  self_type& compound(const Motion& motion) {
    auto& self = static_cast<self_type&>(*this);
    using M = typename Motion::self_type;
    if constexpr (compound_must_keep_frames<To, From, typename M::to_frame, typename M::from_frame>::value &&
                  scalars_must_match<Scalar, typename M::scalar_type>::value) {
      self = self * motion;
    }
    return self;
  }

  template <class Derived>
  static self_type unchecked(const Eigen::MatrixBase<Derived>& h) {
    return self_type(trusted, h.template topLeftCorner<Dim, Dim>(), h.template topRightCorner<Dim, 1>());
  }

  rotation_type rotation_;
  translation_type translation_;
};

}  // namespace rtf::detail

namespace rtf {

/// Transform<A, B> * Transform<B, C> -> Transform<A, C>, in the plane or in space:
/// [R1 d1][R2 d2] = [R1 R2, R1 d2 + d1] (Spong et al., 2.7).
template <class A, class B, class C, class D, class S1, class S2, int D1, int D2>
typename detail::space<D1>::template transform<A, D, S1> operator*(const detail::TransformBase<A, B, S1, D1>& left,
                                                                   const detail::TransformBase<C, D, S2, D2>& right) {
  using Result = typename detail::space<D1>::template transform<A, D, S1>;
  constexpr bool ok = detail::maps_must_compose<A, B, C, D, S1, S2, D1, D2>::value;
  if constexpr (ok) {
    return Result(detail::trusted, detail::compose_rigid(left.rotation().matrix(), left.translation().eigen(),
                                                         right.rotation().matrix(), right.translation().eigen()));
  } else {
    return Result();
  }
}

/// Transform<A, B> * Rotation<B, C> -> Transform<A, C> (a rotation is a rigid motion with d = 0).
template <class A, class B, class C, class D, class S1, class S2, int D1, int D2>
typename detail::space<D1>::template transform<A, D, S1> operator*(const detail::TransformBase<A, B, S1, D1>& left,
                                                                   const detail::RotationBase<C, D, S2, D2>& right) {
  using Result = typename detail::space<D1>::template transform<A, D, S1>;
  constexpr bool ok = detail::maps_must_compose<A, B, C, D, S1, S2, D1, D2>::value;
  if constexpr (ok) {
    return Result(detail::trusted, left.rotation().matrix() * right.matrix(), left.translation().eigen());
  } else {
    return Result();
  }
}

/// Rotation<A, B> * Transform<B, C> -> Transform<A, C>.
template <class A, class B, class C, class D, class S1, class S2, int D1, int D2>
typename detail::space<D1>::template transform<A, D, S1> operator*(const detail::RotationBase<A, B, S1, D1>& left,
                                                                   const detail::TransformBase<C, D, S2, D2>& right) {
  using Result = typename detail::space<D1>::template transform<A, D, S1>;
  constexpr bool ok = detail::maps_must_compose<A, B, C, D, S1, S2, D1, D2>::value;
  if constexpr (ok) {
    return Result(detail::trusted, left.matrix() * right.rotation().matrix(),
                  left.matrix() * right.translation().eigen());
  } else {
    return Result();
  }
}

/// Transform<A, B> applied to a point of B, p_A = R p_B + d, or to a free vector of B,
/// which only rotates: v_A = R v_B.
template <class A, class B, class S1, int D1, template <class, class> class Kind, class F, class S2, int D2>
Kind<A, S1> operator*(const detail::TransformBase<A, B, S1, D1>& t, const detail::Coordinates<Kind, F, S2, D2>& x) {
  constexpr bool ok = detail::map_must_act<B, F, S1, S2, D1, D2>::value;
  if constexpr (!ok) {
    return Kind<A, S1>();
  } else if constexpr (Kind<F, S2>::is_position) {
    return Kind<A, S1>(detail::apply_rigid(t.rotation().matrix(), t.translation().eigen(), x.eigen()));
  } else {
    return Kind<A, S1>(Eigen::Matrix<S1, D1, 1>(t.rotation().matrix() * x.eigen()));
  }
}

/// Transform<A, B> applied to a batch of points of B: one matrix product and one broadcast
/// add over all columns, vectorized by Eigen.
template <class A, class B, class S1, int D1, class F, class S2>
Points<A, S1> operator*(const detail::TransformBase<A, B, S1, D1>& t, const Points<F, S2>& p) {
  constexpr bool ok = detail::dimensions_must_match<D1, 3, F>::value && detail::map_must_accept<B, F>::value &&
                      detail::scalars_must_match<S1, S2>::value;
  if constexpr (ok) {
    typename Points<A, S1>::eigen_type out(3, p.eigen().cols());
    out.noalias() = t.rotation().matrix() * p.eigen();
    out.colwise() += t.translation().eigen();
    return Points<A, S1>(std::move(out));
  } else {
    return Points<A, S1>();
  }
}

/// Exact equality of rotation and translation (use is_approx for computed transforms).
template <class To, class From, class S, int Dim>
bool operator==(const detail::TransformBase<To, From, S, Dim>& a, const detail::TransformBase<To, From, S, Dim>& b) {
  return a.rotation() == b.rotation() && a.translation() == b.translation();
}
template <class To, class From, class S, int Dim>
bool operator!=(const detail::TransformBase<To, From, S, Dim>& a, const detail::TransformBase<To, From, S, Dim>& b) {
  return !(a == b);
}

/// Prints "Transform<To, From>" (or Transform2) and the homogeneous matrix.
template <class To, class From, class S, int Dim>
std::ostream& operator<<(std::ostream& os, const detail::TransformBase<To, From, S, Dim>& t) {
  using Self = typename detail::TransformBase<To, From, S, Dim>::self_type;
  const Eigen::IOFormat format(Eigen::StreamPrecision, 0, ", ", "\n", "  [", "]");
  return os << Self::kind_name << "<" << frame_name<To>() << ", " << frame_name<From>() << ">\n"
            << t.matrix().format(format);
}

}  // namespace rtf
