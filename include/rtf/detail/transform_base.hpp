// rtf/detail/transform_base.hpp: TransformBase, what SE(2) and SE(3) share: a rotation and a
// translation, checked construction from the homogeneous matrix, inverse (composition and
// action, shared with the rotations, are in rigid_map.hpp).
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <string_view>
#include <type_traits>

#include "rtf/detail/rigid_map.hpp"
#include "rtf/detail/rotation_base.hpp"
#include "rtf/detail/rotation_check.hpp"
#include "rtf/detail/space.hpp"
#include "rtf/error.hpp"
#include "rtf/frame.hpp"
#include "rtf/point.hpp"
#include "rtf/tolerance.hpp"

namespace rtf::detail {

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
class TransformBase : public RigidMap<transform_kind, To, From, Scalar, Dim> {
 public:
  using typename RigidMap<transform_kind, To, From, Scalar, Dim>::self_type;
  using rotation_type = typename space<Dim>::template rotation<To, From, Scalar>;
  using translation_type = typename space<Dim>::template vector<To, Scalar>;
  using matrix_type = Eigen::Matrix<Scalar, Dim + 1, Dim + 1>;
  using rotation_matrix_type = Eigen::Matrix<Scalar, Dim, Dim>;
  using translation_vector_type = Eigen::Matrix<Scalar, Dim, 1>;
  /// The transform class of this dimension between other frames or scalars.
  template <class NewTo, class NewFrom, class NewScalar = Scalar>
  using transform_t = typename space<Dim>::template transform<NewTo, NewFrom, NewScalar>;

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
  // From the parts' matrices rather than by copy: the copy constructors of a pair's rotation
  // and vector would be more functions of that pair to compile, the trusted constructors are
  // needed anyway.
  TransformBase(const rotation_type& rotation, const translation_type& translation) noexcept
      : rotation_(trusted, rotation.matrix()), translation_(translation.eigen()) {}
  TransformBase(trusted_t, const rotation_matrix_type& r, const translation_vector_type& d) noexcept
      : rotation_(trusted, r), translation_(d) {}
  template <class Translation>
  RTF_ALWAYS_INLINE TransformBase(trusted_t, const RotationFactors<Scalar, Dim>& f, const Translation& t) noexcept
      : rotation_(trusted, f), translation_(product_translation(t)) {}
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

  // Composition and the action on points read the parts as members (see rigid_map.hpp).
  template <class K1, class K2, class A, class B, class C, class D, class S1, class S2, int D1, int D2>
  friend rigid_product_t<K1, K2, A, D, S1, D1> rtf::operator*(const detail::RigidMap<K1, A, B, S1, D1>&,
                                                              const detail::RigidMap<K2, C, D, S2, D2>&);
  template <class K, class A, class B, class S1, int D1, template <class, class> class Kind, class F, class S2, int D2>
  friend Kind<A, S1> rtf::operator*(const detail::RigidMap<K, A, B, S1, D1>&,
                                    const detail::Coordinates<Kind, F, S2, D2>&);
  template <class K, class A, class B, class S1, int D1, class F, class S2>
  friend Points<A, S1> rtf::operator*(const detail::RigidMap<K, A, B, S1, D1>&, const Points<F, S2>&);

  template <class Derived>
  static self_type unchecked(const Eigen::MatrixBase<Derived>& h) {
    return self_type(trusted, h.template topLeftCorner<Dim, Dim>(), h.template topRightCorner<Dim, 1>());
  }

  rotation_type rotation_;
  translation_type translation_;
};

}  // namespace rtf::detail

namespace rtf {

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
