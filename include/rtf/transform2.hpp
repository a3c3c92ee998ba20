// rtf/transform2.hpp: Transform2<To, From>, a rigid motion of the plane (element of SE(2)),
// p_To = R p_From + d; the 2-D counterpart of Transform.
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
#include "rtf/rotation2.hpp"
#include "rtf/tolerance.hpp"
#include "rtf/transform.hpp"

namespace rtf {

/// A rigid motion of the plane, element of SE(2): p_To = R p_From + d, the homogeneous
/// 3x3 matrix [R d; 0 0 1] of the lecture's 2-D examples. Equally the pose of frame From
/// in the plane of To. Stored as a Rotation2 and a Vector2 (6 scalars). Composition
/// follows the frames exactly as for Transform.
template <class To, class From, class Scalar = double>
class Transform2 {
 public:
  using scalar_type = Scalar;
  using to_frame = To;
  using from_frame = From;
  using rotation_type = Rotation2<To, From, Scalar>;
  using translation_type = Vector2<To, Scalar>;
  using matrix_type = Eigen::Matrix<Scalar, 3, 3>;

  /// The identity.
  Transform2() = default;
  /// Rotation R followed by translation d (in To).
  Transform2(const rotation_type& rotation, const translation_type& translation)
      : rotation_(rotation), translation_(translation) {}
  /// A pure rotation (d = 0).
  explicit Transform2(const rotation_type& rotation) : rotation_(rotation) {}
  /// From a 3x3 homogeneous matrix, checked like from_matrix.
  template <class Derived>
  explicit Transform2(const Eigen::MatrixBase<Derived>& h) : Transform2(from_matrix(h)) {}
  template <class OtherTo, class OtherFrom, class OtherScalar>
  Transform2(const Transform2<OtherTo, OtherFrom, OtherScalar>&) {
    static_assert(detail::frames_must_be_equal<To, From, OtherTo, OtherFrom>::value);
    static_assert(detail::scalars_must_match<Scalar, OtherScalar>::value);
  }

  static Transform2 identity() { return Transform2(); }
  /// A pure translation by d (in To).
  static Transform2 from_translation(const translation_type& d) { return Transform2(rotation_type(), d); }

  /// Checked construction from a 3x3 homogeneous matrix: finite, the rotation block in
  /// SO(2) and the last row (0 0 1), within `tolerance`. Throws rtf::InvalidArgument.
  template <class Derived>
  static Transform2 from_matrix(const Eigen::MatrixBase<Derived>& h, Scalar tolerance = default_tolerance<Scalar>()) {
    const std::string defect = se2_defect(h, tolerance);
    if (!defect.empty()) throw InvalidArgument("rtf::Transform2::from_matrix: " + defect);
    return unchecked(h);
  }
  template <class Derived>
  static std::optional<Transform2> try_from_matrix(const Eigen::MatrixBase<Derived>& h,
                                                   Scalar tolerance = default_tolerance<Scalar>()) {
    if (!se2_defect(h, tolerance).empty()) return std::nullopt;
    return unchecked(h);
  }
  template <class Derived>
  static Transform2 from_matrix_unchecked(const Eigen::MatrixBase<Derived>& h) {
    RTF_ASSERT(se2_defect(h, default_tolerance<Scalar>()).empty() &&
               "rtf::Transform2::from_matrix_unchecked: matrix is not in SE(2)");
    return unchecked(h);
  }

  const rotation_type& rotation() const noexcept { return rotation_; }
  const translation_type& translation() const noexcept { return translation_; }
  /// The origin of From as a point of To.
  Point2<To, Scalar> origin() const { return Point2<To, Scalar>(translation_.eigen()); }
  /// The 3x3 homogeneous matrix [R d; 0 0 1].
  matrix_type matrix() const {
    matrix_type h = matrix_type::Identity();
    h.template topLeftCorner<2, 2>() = rotation_.matrix();
    h.template topRightCorner<2, 1>() = translation_.eigen();
    return h;
  }

  /// H^-1 = [R^T, -R^T d], frames swapped.
  Transform2<From, To, Scalar> inverse() const {
    const auto rt = rotation_.inverse();
    return Transform2<From, To, Scalar>(
        rt, Vector2<From, Scalar>(Eigen::Matrix<Scalar, 2, 1>(-(rt.matrix() * translation_.eigen()))));
  }
  Transform2 normalized() const { return Transform2(rotation_.normalized(), translation_); }
  template <class NewTo, class NewFrom>
  Transform2<NewTo, NewFrom, Scalar> relabel() const {
    return Transform2<NewTo, NewFrom, Scalar>(rotation_.template relabel<NewTo, NewFrom>(),
                                              translation_.template relabel<NewTo>());
  }
  template <class NewScalar>
  Transform2<To, From, NewScalar> cast() const {
    return Transform2<To, From, NewScalar>(rotation_.template cast<NewScalar>(), translation_.template cast<NewScalar>());
  }
  /// Rotations entrywise within `tolerance`, translations within tolerance * max(1, |d|).
  bool is_approx(const Transform2& other, Scalar tolerance = default_tolerance<Scalar>()) const {
    using std::max;
    const Scalar scale = max(Scalar(1), max(translation_.eigen().cwiseAbs().maxCoeff(),
                                            other.translation_.eigen().cwiseAbs().maxCoeff()));
    return rotation_.is_approx(other.rotation_, tolerance) &&
           (translation_.eigen() - other.translation_.eigen()).cwiseAbs().maxCoeff() <= tolerance * scale;
  }

 private:
  template <class Derived>
  static Transform2 unchecked(const Eigen::MatrixBase<Derived>& h) {
    return Transform2(rotation_type(detail::trusted, h.template topLeftCorner<2, 2>()),
                      translation_type(Eigen::Matrix<Scalar, 2, 1>(h.template topRightCorner<2, 1>())));
  }
  template <class Derived>
  static std::string se2_defect(const Eigen::MatrixBase<Derived>& h, Scalar tolerance) {
    static_assert(Derived::RowsAtCompileTime == 3 && Derived::ColsAtCompileTime == 3,
                  "rtf: a Transform2 is built from a 3x3 homogeneous matrix");
    static_assert(std::is_same_v<typename Derived::Scalar, Scalar>,
                  "rtf: scalar mismatch: the matrix's scalar type differs from the Transform2's; cast it first");
    std::ostringstream why;
    if (!h.allFinite()) {
      why << "matrix has a NaN or Inf entry:\n" << h;
      return why.str();
    }
    const Eigen::Matrix<Scalar, 1, 3> expected(Scalar(0), Scalar(0), Scalar(1));
    const Scalar last_row_error = (h.template bottomRows<1>() - expected).cwiseAbs().maxCoeff();
    if (!(last_row_error <= tolerance)) {
      why << "last row is (" << h.template bottomRows<1>() << "), a rigid transform has (0 0 1); max deviation "
          << last_row_error << " exceeds the tolerance " << tolerance << " (a general one is a Projective)";
      return why.str();
    }
    const std::string rotation_defect = detail::rotation_matrix_defect(h.template topLeftCorner<2, 2>(), tolerance);
    if (!rotation_defect.empty()) return "rotation block: " + rotation_defect;
    return {};
  }

  rotation_type rotation_;
  translation_type translation_;
};

/// Transform2<A, B> * Transform2<B, C> -> Transform2<A, C>.
template <class A, class B, class C, class D, class S1, class S2>
Transform2<A, D, S1> operator*(const Transform2<A, B, S1>& left, const Transform2<C, D, S2>& right) {
  constexpr bool ok = detail::frames_must_chain<A, B, C, D>::value && detail::scalars_must_match<S1, S2>::value;
  if constexpr (ok) {
    return Transform2<A, D, S1>(left.rotation() * right.rotation(),
                                Vector2<A, S1>(Eigen::Matrix<S1, 2, 1>(left.rotation().matrix() * right.translation().eigen() +
                                                                       left.translation().eigen())));
  } else {
    return {};
  }
}
/// Transform2<A, B> * Rotation2<B, C> -> Transform2<A, C>.
template <class A, class B, class C, class D, class S1, class S2>
Transform2<A, D, S1> operator*(const Transform2<A, B, S1>& left, const Rotation2<C, D, S2>& right) {
  constexpr bool ok = detail::frames_must_chain<A, B, C, D>::value && detail::scalars_must_match<S1, S2>::value;
  if constexpr (ok) {
    return Transform2<A, D, S1>(left.rotation() * right, left.translation());
  } else {
    return {};
  }
}
/// Rotation2<A, B> * Transform2<B, C> -> Transform2<A, C>.
template <class A, class B, class C, class D, class S1, class S2>
Transform2<A, D, S1> operator*(const Rotation2<A, B, S1>& left, const Transform2<C, D, S2>& right) {
  constexpr bool ok = detail::frames_must_chain<A, B, C, D>::value && detail::scalars_must_match<S1, S2>::value;
  if constexpr (ok) {
    return Transform2<A, D, S1>(left * right.rotation(), left * right.translation());
  } else {
    return {};
  }
}
/// Transform2<A, B> applied to a point of B: R p + d.
template <class A, class B, class F, class S1, class S2>
Point2<A, S1> operator*(const Transform2<A, B, S1>& t, const Point2<F, S2>& p) {
  constexpr bool ok = detail::map_must_accept<B, F>::value && detail::scalars_must_match<S1, S2>::value;
  if constexpr (ok) {
    return Point2<A, S1>(Eigen::Matrix<S1, 2, 1>(t.rotation().matrix() * p.eigen() + t.translation().eigen()));
  } else {
    return {};
  }
}
/// Transform2<A, B> applied to a free vector of B: rotated only.
template <class A, class B, class F, class S1, class S2>
Vector2<A, S1> operator*(const Transform2<A, B, S1>& t, const Vector2<F, S2>& v) {
  constexpr bool ok = detail::map_must_accept<B, F>::value && detail::scalars_must_match<S1, S2>::value;
  if constexpr (ok) {
    return t.rotation() * v;
  } else {
    return {};
  }
}

/// Plane and space maps never mix; these overloads exist to say so.
template <class A, class B, class S1, template <class, class> class Self, class F, class S2>
Self<A, S1> operator*(const Transform2<A, B, S1>&, const detail::Coordinates<Self, F, S2, 3>&) {
  static_assert(detail::dimensions_must_match<2, 3, F>::value);
  return {};
}
template <class A, class B, class S1, template <class, class> class Self, class F, class S2>
Self<A, S1> operator*(const Transform<A, B, S1>&, const detail::Coordinates<Self, F, S2, 2>&) {
  static_assert(detail::dimensions_must_match<3, 2, F>::value);
  return {};
}
template <class A, class B, class C, class D, class S1, class S2>
Transform2<A, D, S1> operator*(const Transform2<A, B, S1>&, const Transform<C, D, S2>&) {
  static_assert(detail::dimensions_must_match<2, 3, C>::value);
  return {};
}
template <class A, class B, class C, class D, class S1, class S2>
Transform<A, D, S1> operator*(const Transform<A, B, S1>&, const Transform2<C, D, S2>&) {
  static_assert(detail::dimensions_must_match<3, 2, C>::value);
  return {};
}

template <class To, class From, class S>
bool operator==(const Transform2<To, From, S>& a, const Transform2<To, From, S>& b) {
  return a.rotation() == b.rotation() && a.translation() == b.translation();
}
template <class To, class From, class S>
bool operator!=(const Transform2<To, From, S>& a, const Transform2<To, From, S>& b) {
  return !(a == b);
}
/// Prints "Transform2<To, From>" and the 3x3 matrix.
template <class To, class From, class S>
std::ostream& operator<<(std::ostream& os, const Transform2<To, From, S>& t) {
  const Eigen::IOFormat format(Eigen::StreamPrecision, 0, ", ", "\n", "  [", "]");
  return os << "Transform2<" << frame_name<To>() << ", " << frame_name<From>() << ">\n" << t.matrix().format(format);
}

using Transform2d = Transform2<DefaultFrame, DefaultFrame, double>;
using Transform2f = Transform2<DefaultFrame, DefaultFrame, float>;

}  // namespace rtf
