// rtf/transform.hpp: Transform<To, From>, a rigid motion (element of SE(3)), p_To = R p_From + d.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <type_traits>

#include "rtf/error.hpp"
#include "rtf/frame.hpp"
#include "rtf/point.hpp"
#include "rtf/rotation.hpp"
#include "rtf/tolerance.hpp"

namespace rtf {

/// A rigid motion, element of SE(3) = R^3 x SO(3), mapping coordinates in `From` to
/// coordinates in `To`: p_To = R p_From + d, the lecture's homogeneous transformation
/// H_From^To = [R d; 0 1] ("Homogeneous Transformations"). Equally, the pose of frame
/// From in To: rotation() holds From's axes in To (the lecture's n, s, a) and
/// translation() the position of From's origin in To.
///
/// Stored as a Rotation and a translation Vector, nothing else: sizeof is 12 scalars.
/// Composition follows the frames, `Transform<A, B> * Transform<B, C> -> Transform<A, C>`,
/// so a motion about the current (body) frame, Transform<Body, Body>, can only be
/// post-multiplied onto a pose Transform<World, Body>, and one about the fixed frame,
/// Transform<World, World>, only pre-multiplied.
template <class To, class From, class Scalar = double>
class Transform {
 public:
  using scalar_type = Scalar;
  using to_frame = To;
  using from_frame = From;
  using rotation_type = Rotation<To, From, Scalar>;
  using translation_type = Vector<To, Scalar>;
  using matrix_type = Eigen::Matrix<Scalar, 4, 4>;
  using isometry_type = Eigen::Transform<Scalar, 3, Eigen::Isometry>;

  /// The identity.
  Transform() = default;
  /// Rotation R followed by translation d (in To): p_To = R p_From + d.
  Transform(const rotation_type& rotation, const translation_type& translation)
      : rotation_(rotation), translation_(translation) {}
  /// A pure rotation (d = 0).
  explicit Transform(const rotation_type& rotation) : rotation_(rotation) {}

  /// From a 4x4 homogeneous matrix, checked like `from_matrix` (throws rtf::InvalidArgument).
  template <class Derived>
  explicit Transform(const Eigen::MatrixBase<Derived>& h) : Transform(from_matrix(h)) {}

  /// From an Eigen isometry, checked like `from_matrix`: Eigen's Isometry type does not
  /// guarantee that its linear part is a rotation.
  explicit Transform(const isometry_type& isometry) : Transform(from_matrix(isometry.matrix())) {}

  /// Transforms of other frames or scalars never convert implicitly; this overload exists
  /// to say why (use inverse(), relabel<>() or cast<>()).
  template <class OtherTo, class OtherFrom, class OtherScalar>
  Transform(const Transform<OtherTo, OtherFrom, OtherScalar>&) {
    static_assert(detail::frames_must_be_equal<To, From, OtherTo, OtherFrom>::value);
    static_assert(detail::scalars_must_match<Scalar, OtherScalar>::value);
  }

  static Transform identity() { return Transform(); }
  /// A pure translation by d (in To).
  static Transform from_translation(const translation_type& translation) {
    return Transform(rotation_type(), translation);
  }

  /// Checked construction from a 4x4 homogeneous matrix: finite, the rotation block in
  /// SO(3) (see Rotation::from_matrix) and the last row (0 0 0 1), each within
  /// `tolerance`. Throws rtf::InvalidArgument naming the defect and its size.
  template <class Derived>
  static Transform from_matrix(const Eigen::MatrixBase<Derived>& h, Scalar tolerance = default_tolerance<Scalar>()) {
    const std::string defect = se3_defect(h, tolerance);
    if (!defect.empty()) throw InvalidArgument("rtf::Transform::from_matrix: " + defect);
    return unchecked(h);
  }

  /// As from_matrix, but std::nullopt instead of an exception.
  template <class Derived>
  static std::optional<Transform> try_from_matrix(const Eigen::MatrixBase<Derived>& h,
                                                  Scalar tolerance = default_tolerance<Scalar>()) {
    if (!se3_defect(h, tolerance).empty()) return std::nullopt;
    return unchecked(h);
  }

  /// For callers who guarantee H is in SE(3): checked by an assertion in debug builds only.
  template <class Derived>
  static Transform from_matrix_unchecked(const Eigen::MatrixBase<Derived>& h) {
    RTF_ASSERT(se3_defect(h, default_tolerance<Scalar>()).empty() &&
               "rtf::Transform::from_matrix_unchecked: matrix is not in SE(3)");
    return unchecked(h);
  }

  /// Twists are ordered (rho, omega): translational part first, then rotational.
  using twist_type = Eigen::Matrix<Scalar, 6, 1>;

  /// exp of se(3): for the twist (rho, omega), R = exp(omega) and d = J_l(omega) rho with
  /// J_l the left Jacobian of SO(3) (so3_left_jacobian; Taylor series near 0). The rigid
  /// motion of a screw: rotation by |omega| about the axis omega, with translation.
  /// Unchecked, for optimizers: NaN or Inf components propagate as NaN.
  template <class Derived>
  static Transform exp(const Eigen::MatrixBase<Derived>& twist) {
    static_assert(Derived::SizeAtCompileTime == 6, "rtf: Transform::exp takes a 6-vector twist (rho, omega)");
    const twist_type xi = twist;
    const Eigen::Matrix<Scalar, 3, 1> rho = xi.template head<3>();
    const Eigen::Matrix<Scalar, 3, 1> omega = xi.template tail<3>();
    return Transform(rotation_type::exp(omega),
                     translation_type(Eigen::Matrix<Scalar, 3, 1>(so3_left_jacobian(omega) * rho)));
  }

  /// log of SE(3): the twist (rho, omega) with omega = log(R) (|omega| in [0, pi], exact
  /// near 0 and pi) and rho = J_l(omega)^-1 d.
  twist_type log() const {
    const Eigen::Matrix<Scalar, 3, 1> omega = rotation_.log();
    twist_type xi;
    xi << so3_left_jacobian_inverse(omega) * translation_.eigen(), omega;
    return xi;
  }

  const rotation_type& rotation() const noexcept { return rotation_; }
  /// The translation d: the origin of From, written in To.
  const translation_type& translation() const noexcept { return translation_; }
  /// The origin of From as a point of To (the same coordinates as translation()).
  Point<To, Scalar> origin() const { return Point<To, Scalar>(translation_.eigen()); }

  /// The 4x4 homogeneous matrix [R d; 0 0 0 1].
  matrix_type matrix() const {
    matrix_type h = matrix_type::Identity();
    h.template topLeftCorner<3, 3>() = rotation_.matrix();
    h.template topRightCorner<3, 1>() = translation_.eigen();
    return h;
  }
  /// The top 3x4 block [R d].
  Eigen::Matrix<Scalar, 3, 4> matrix3x4() const {
    Eigen::Matrix<Scalar, 3, 4> m;
    m << rotation_.matrix(), translation_.eigen();
    return m;
  }

  /// From's axes written in To: the lecture's n, s, a columns of H.
  Vector<To, Scalar> x_axis() const { return rotation_.x_axis(); }
  Vector<To, Scalar> y_axis() const { return rotation_.y_axis(); }
  Vector<To, Scalar> z_axis() const { return rotation_.z_axis(); }

  /// H^-1 = [R^T, -R^T d] (lecture, "Homogeneous Transformations"), frames swapped.
  Transform<From, To, Scalar> inverse() const {
    const auto rt = rotation_.inverse();
    return Transform<From, To, Scalar>(rt, Vector<From, Scalar>(Eigen::Matrix<Scalar, 3, 1>(-(rt.matrix() * translation_.eigen()))));
  }

  /// The same rigid motion written in another frame (similarity): for this
  /// A : Transform<F0, F0> and H01 : Transform<F0, F1>, H01^-1 A H01 : Transform<F1, F1>.
  template <class F1>
  Transform<F1, F1, Scalar> expressed_in(const Transform<To, F1, Scalar>& h01) const {
    static_assert(detail::same_frame<To, From>,
                  "rtf: frame mismatch: expressed_in applies to a motion Transform<F, F>, "
                  "not to a transform between two frames");
    return h01.inverse() * (*this) * h01;
  }

  /// Re-orthonormalizes the rotation after long chains (see Rotation::normalized).
  Transform normalized() const { return Transform(rotation_.normalized(), translation_); }

  /// The same transform with other frame tags, said explicitly.
  template <class NewTo, class NewFrom>
  Transform<NewTo, NewFrom, Scalar> relabel() const {
    return Transform<NewTo, NewFrom, Scalar>(rotation_.template relabel<NewTo, NewFrom>(),
                                             translation_.template relabel<NewTo>());
  }

  /// The same transform in another scalar type.
  template <class NewScalar>
  Transform<To, From, NewScalar> cast() const {
    return Transform<To, From, NewScalar>(rotation_.template cast<NewScalar>(),
                                          translation_.template cast<NewScalar>());
  }

  /// True if the rotations agree entrywise within `tolerance` and the translations within
  /// `tolerance * max(1, |d|)` (translations carry the units of the scene).
  bool is_approx(const Transform& other, Scalar tolerance = default_tolerance<Scalar>()) const {
    using std::abs;
    using std::max;
    const Scalar scale = max(Scalar(1), max(translation_.eigen().cwiseAbs().maxCoeff(),
                                            other.translation_.eigen().cwiseAbs().maxCoeff()));
    return rotation_.is_approx(other.rotation_, tolerance) &&
           (translation_.eigen() - other.translation_.eigen()).cwiseAbs().maxCoeff() <= tolerance * scale;
  }

  /// Eigen's isometry with the same matrix.
  explicit operator isometry_type() const { return to_isometry(); }
  isometry_type to_isometry() const {
    isometry_type iso = isometry_type::Identity();
    iso.linear() = rotation_.matrix();
    iso.translation() = translation_.eigen();
    return iso;
  }

 private:
  template <class Derived>
  static Transform unchecked(const Eigen::MatrixBase<Derived>& h) {
    return Transform(rotation_type(detail::trusted, h.template topLeftCorner<3, 3>()),
                     translation_type(Eigen::Matrix<Scalar, 3, 1>(h.template topRightCorner<3, 1>())));
  }

  template <class Derived>
  static std::string se3_defect(const Eigen::MatrixBase<Derived>& h, Scalar tolerance) {
    static_assert(Derived::RowsAtCompileTime == 4 && Derived::ColsAtCompileTime == 4,
                  "rtf: a Transform is built from a 4x4 homogeneous matrix");
    static_assert(std::is_same_v<typename Derived::Scalar, Scalar>,
                  "rtf: scalar mismatch: the matrix's scalar type differs from the Transform's; "
                  "cast the matrix first");
    using std::abs;
    std::ostringstream why;
    if (!h.allFinite()) {
      why << "matrix has a NaN or Inf entry:\n" << h;
      return why.str();
    }
    const Eigen::Matrix<Scalar, 1, 4> expected(Scalar(0), Scalar(0), Scalar(0), Scalar(1));
    const Scalar last_row_error = (h.template bottomRows<1>() - expected).cwiseAbs().maxCoeff();
    if (!(last_row_error <= tolerance)) {
      why << "last row is (" << h.template bottomRows<1>() << "), a rigid transform has (0 0 0 1); "
          << "max deviation " << last_row_error << " exceeds the tolerance " << tolerance
          << " (a general homogeneous matrix is a Projective)";
      return why.str();
    }
    const std::string rotation_defect = detail::rotation_matrix_defect(h.template topLeftCorner<3, 3>(), tolerance);
    if (!rotation_defect.empty()) return "rotation block: " + rotation_defect;
    return {};
  }

  rotation_type rotation_;
  translation_type translation_;
};

/// Transform<A, B> * Transform<B, C> -> Transform<A, C>: [R1 d1][R2 d2] = [R1 R2, R1 d2 + d1]
/// (lecture, "Two Rigid Motions").
template <class A, class B, class C, class D, class S1, class S2>
Transform<A, D, S1> operator*(const Transform<A, B, S1>& left, const Transform<C, D, S2>& right) {
  constexpr bool ok = detail::frames_must_chain<A, B, C, D>::value && detail::scalars_must_match<S1, S2>::value;
  if constexpr (ok) {
    return Transform<A, D, S1>(left.rotation() * right.rotation(),
                               Vector<A, S1>(Eigen::Matrix<S1, 3, 1>(left.rotation().matrix() * right.translation().eigen() +
                                                                     left.translation().eigen())));
  } else {
    return {};
  }
}

/// Transform<A, B> * Rotation<B, C> -> Transform<A, C> (a rotation is a rigid motion with d = 0).
template <class A, class B, class C, class D, class S1, class S2>
Transform<A, D, S1> operator*(const Transform<A, B, S1>& left, const Rotation<C, D, S2>& right) {
  constexpr bool ok = detail::frames_must_chain<A, B, C, D>::value && detail::scalars_must_match<S1, S2>::value;
  if constexpr (ok) {
    return Transform<A, D, S1>(left.rotation() * right, left.translation());
  } else {
    return {};
  }
}

/// Rotation<A, B> * Transform<B, C> -> Transform<A, C>.
template <class A, class B, class C, class D, class S1, class S2>
Transform<A, D, S1> operator*(const Rotation<A, B, S1>& left, const Transform<C, D, S2>& right) {
  constexpr bool ok = detail::frames_must_chain<A, B, C, D>::value && detail::scalars_must_match<S1, S2>::value;
  if constexpr (ok) {
    return Transform<A, D, S1>(left * right.rotation(), left * right.translation());
  } else {
    return {};
  }
}

/// Transform<A, B> applied to a point in B: p_A = R p_B + d.
template <class A, class B, class F, class S1, class S2>
Point<A, S1> operator*(const Transform<A, B, S1>& t, const Point<F, S2>& p) {
  constexpr bool ok = detail::map_must_accept<B, F>::value && detail::scalars_must_match<S1, S2>::value;
  if constexpr (ok) {
    return Point<A, S1>(Eigen::Matrix<S1, 3, 1>(t.rotation().matrix() * p.eigen() + t.translation().eigen()));
  } else {
    return {};
  }
}

/// Transform<A, B> applied to a free vector in B: rotated only, v_A = R v_B.
template <class A, class B, class F, class S1, class S2>
Vector<A, S1> operator*(const Transform<A, B, S1>& t, const Vector<F, S2>& v) {
  constexpr bool ok = detail::map_must_accept<B, F>::value && detail::scalars_must_match<S1, S2>::value;
  if constexpr (ok) {
    return t.rotation() * v;
  } else {
    return {};
  }
}

/// Transform<A, B> applied to a batch of points in B: one matrix product and one
/// broadcast add over all columns, vectorized by Eigen.
template <class A, class B, class F, class S1, class S2>
Points<A, S1> operator*(const Transform<A, B, S1>& t, const Points<F, S2>& p) {
  constexpr bool ok = detail::map_must_accept<B, F>::value && detail::scalars_must_match<S1, S2>::value;
  if constexpr (ok) {
    typename Points<A, S1>::eigen_type out(3, p.eigen().cols());
    out.noalias() = t.rotation().matrix() * p.eigen();
    out.colwise() += t.translation().eigen();
    return Points<A, S1>(std::move(out));
  } else {
    return {};
  }
}

/// Exact equality of rotation and translation (use is_approx for computed transforms).
template <class To, class From, class S>
bool operator==(const Transform<To, From, S>& a, const Transform<To, From, S>& b) {
  return a.rotation() == b.rotation() && a.translation() == b.translation();
}
template <class To, class From, class S>
bool operator!=(const Transform<To, From, S>& a, const Transform<To, From, S>& b) {
  return !(a == b);
}

/// Prints "Transform<To, From>" and the 4x4 matrix.
template <class To, class From, class S>
std::ostream& operator<<(std::ostream& os, const Transform<To, From, S>& t) {
  const Eigen::IOFormat format(Eigen::StreamPrecision, 0, ", ", "\n", "  [", "]");
  return os << "Transform<" << frame_name<To>() << ", " << frame_name<From>() << ">\n"
            << t.matrix().format(format);
}

/// Frame-free aliases, all on rtf::DefaultFrame.
using Transform3d = Transform<DefaultFrame, DefaultFrame, double>;
using Transform3f = Transform<DefaultFrame, DefaultFrame, float>;

}  // namespace rtf
