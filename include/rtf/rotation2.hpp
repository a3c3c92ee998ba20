// rtf/rotation2.hpp: Rotation2<To, From>, an element of SO(2) mapping From coordinates in the
// plane to To coordinates; the 2-D counterpart of Rotation.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <optional>
#include <ostream>
#include <string>
#include <type_traits>

#include "rtf/detail/rotation_check.hpp"
#include "rtf/error.hpp"
#include "rtf/frame.hpp"
#include "rtf/point.hpp"
#include "rtf/rotation.hpp"
#include "rtf/tolerance.hpp"

namespace rtf {

/// A rotation of the plane, element of SO(2): p_To = R p_From with
/// R = [[cos a, -sin a], [sin a, cos a]] for the counter-clockwise angle a (the lecture's
/// R_theta of "Why Homogeneous Coordinates?"). Invariant: matrix() is orthonormal with
/// det +1. Composition follows the frames, as for Rotation; angles add.
template <class To, class From, class Scalar = double>
class Rotation2 {
 public:
  using scalar_type = Scalar;
  using to_frame = To;
  using from_frame = From;
  using matrix_type = Eigen::Matrix<Scalar, 2, 2>;

  /// The identity.
  Rotation2() : r_(matrix_type::Identity()) {}
  /// From a 2x2 matrix, checked like from_matrix (throws rtf::InvalidArgument).
  template <class Derived>
  explicit Rotation2(const Eigen::MatrixBase<Derived>& m) : Rotation2(from_matrix(m)) {}
  /// From Eigen's Rotation2D (its angle; checked like from_angle).
  explicit Rotation2(const Eigen::Rotation2D<Scalar>& r) : Rotation2(from_angle(r.angle())) {}
  /// Unvalidated construction for rtf's own operations (see detail::trusted_t).
  template <class Derived>
  Rotation2(detail::trusted_t, const Eigen::MatrixBase<Derived>& m) : r_(m) {}
  template <class OtherTo, class OtherFrom, class OtherScalar>
  Rotation2(const Rotation2<OtherTo, OtherFrom, OtherScalar>&) {
    static_assert(detail::frames_must_be_equal<To, From, OtherTo, OtherFrom>::value);
    static_assert(detail::scalars_must_match<Scalar, OtherScalar>::value);
  }

  static Rotation2 identity() { return Rotation2(); }

  /// The rotation by `angle` (radians, counter-clockwise). Throws rtf::InvalidArgument
  /// for a NaN or Inf angle.
  static Rotation2 from_angle(Scalar angle) {
    using std::isfinite;
    if (!isfinite(angle)) throw InvalidArgument("rtf::Rotation2::from_angle: angle is NaN or Inf");
    return exp(angle);
  }
  /// exp of so(2): the rotation by `angle`, unchecked (NaN propagates), for optimizers.
  static Rotation2 exp(Scalar angle) {
    using std::cos;
    using std::sin;
    const Scalar c = cos(angle), s = sin(angle);
    matrix_type m;
    m << c, -s, s, c;
    return Rotation2(detail::trusted, m);
  }

  /// The angle in (-pi, pi]: atan2(R10 - R01, R00 + R11), exact for every matrix in SO(2).
  Scalar angle() const {
    using std::atan2;
    return detail::wrap_angle(atan2(r_(1, 0) - r_(0, 1), r_(0, 0) + r_(1, 1)));
  }
  /// The angle in (-pi, pi], the inverse of from_angle (as angle()).
  Scalar to_angle() const { return angle(); }
  /// log of SO(2): the angle in (-pi, pi].
  Scalar log() const { return angle(); }

  /// Checked construction: finite, max |M^T M - I| <= tolerance, |det M - 1| <= tolerance.
  template <class Derived>
  static Rotation2 from_matrix(const Eigen::MatrixBase<Derived>& m, Scalar tolerance = default_tolerance<Scalar>()) {
    check_shape<Derived>();
    const std::string defect = detail::rotation_matrix_defect(m, tolerance);
    if (!defect.empty()) throw InvalidArgument("rtf::Rotation2::from_matrix: " + defect);
    return Rotation2(detail::trusted, m);
  }
  /// As from_matrix, but std::nullopt instead of an exception.
  template <class Derived>
  static std::optional<Rotation2> try_from_matrix(const Eigen::MatrixBase<Derived>& m,
                                                  Scalar tolerance = default_tolerance<Scalar>()) {
    check_shape<Derived>();
    if (!detail::rotation_matrix_defect(m, tolerance).empty()) return std::nullopt;
    return Rotation2(detail::trusted, m);
  }
  /// For callers who guarantee M is in SO(2): checked by an assertion in debug builds only.
  template <class Derived>
  static Rotation2 from_matrix_unchecked(const Eigen::MatrixBase<Derived>& m) {
    check_shape<Derived>();
    RTF_ASSERT(detail::rotation_matrix_defect(m, default_tolerance<Scalar>()).empty() &&
               "rtf::Rotation2::from_matrix_unchecked: matrix is not in SO(2)");
    return Rotation2(detail::trusted, m);
  }
  /// The rotation nearest to M in the Frobenius norm: the angle atan2(M10 - M01, M00 + M11)
  /// (the polar factor in closed form). Throws rtf::InvalidArgument if M is not finite
  /// or its rotation part vanishes (M00 + M11 = M10 - M01 = 0), where it is not unique.
  template <class Derived>
  static Rotation2 nearest(const Eigen::MatrixBase<Derived>& m) {
    check_shape<Derived>();
    if (!m.allFinite()) throw InvalidArgument("rtf::Rotation2::nearest: matrix has a NaN or Inf entry");
    const Scalar s = m(1, 0) - m(0, 1), c = m(0, 0) + m(1, 1);
    if (!(s != Scalar(0) || c != Scalar(0))) {
      throw InvalidArgument("rtf::Rotation2::nearest: matrix has no rotation part; its nearest rotation is not unique");
    }
    using std::atan2;
    return exp(atan2(s, c));
  }
  /// Re-orthonormalizes after long chains of products (the nearest rotation).
  Rotation2 normalized() const { return exp(angle()); }

  const matrix_type& matrix() const noexcept { return r_; }
  /// R^-1 = R^T, with the frames swapped.
  Rotation2<From, To, Scalar> inverse() const { return Rotation2<From, To, Scalar>(detail::trusted, r_.transpose()); }

  template <class NewTo, class NewFrom>
  Rotation2<NewTo, NewFrom, Scalar> relabel() const {
    return Rotation2<NewTo, NewFrom, Scalar>(detail::trusted, r_);
  }
  template <class NewScalar>
  Rotation2<To, From, NewScalar> cast() const {
    return Rotation2<To, From, NewScalar>(detail::trusted, r_.template cast<NewScalar>());
  }
  bool is_approx(const Rotation2& other, Scalar tolerance = default_tolerance<Scalar>()) const {
    return (r_ - other.r_).cwiseAbs().maxCoeff() <= tolerance;
  }
  /// Eigen's Rotation2D with the same angle.
  explicit operator Eigen::Rotation2D<Scalar>() const { return Eigen::Rotation2D<Scalar>(angle()); }

 private:
  template <class Derived>
  static constexpr void check_shape() {
    static_assert(Derived::RowsAtCompileTime == 2 && Derived::ColsAtCompileTime == 2,
                  "rtf: a Rotation2 is built from a 2x2 matrix");
    static_assert(std::is_same_v<typename Derived::Scalar, Scalar>,
                  "rtf: scalar mismatch: the matrix's scalar type differs from the Rotation2's; cast it first");
  }
  matrix_type r_;
};

/// Rotation2<A, B> * Rotation2<B, C> -> Rotation2<A, C>.
template <class A, class B, class C, class D, class S1, class S2>
Rotation2<A, D, S1> operator*(const Rotation2<A, B, S1>& left, const Rotation2<C, D, S2>& right) {
  constexpr bool ok = detail::frames_must_chain<A, B, C, D>::value && detail::scalars_must_match<S1, S2>::value;
  if constexpr (ok) {
    return Rotation2<A, D, S1>(detail::trusted, left.matrix() * right.matrix());
  } else {
    return {};
  }
}

/// Rotation2<A, B> applied to a vector or point of the plane B.
template <class A, class B, class F, class S1, class S2>
Vector2<A, S1> operator*(const Rotation2<A, B, S1>& r, const Vector2<F, S2>& v) {
  constexpr bool ok = detail::map_must_accept<B, F>::value && detail::scalars_must_match<S1, S2>::value;
  if constexpr (ok) {
    return Vector2<A, S1>(Eigen::Matrix<S1, 2, 1>(r.matrix() * v.eigen()));
  } else {
    return {};
  }
}
template <class A, class B, class F, class S1, class S2>
Point2<A, S1> operator*(const Rotation2<A, B, S1>& r, const Point2<F, S2>& p) {
  constexpr bool ok = detail::map_must_accept<B, F>::value && detail::scalars_must_match<S1, S2>::value;
  if constexpr (ok) {
    return Point2<A, S1>(Eigen::Matrix<S1, 2, 1>(r.matrix() * p.eigen()));
  } else {
    return {};
  }
}

/// A plane rotation never acts on 3-D points or vectors, nor composes with a 3-D
/// rotation; these overloads exist to say so.
template <class A, class B, class S1, template <class, class> class Self, class F, class S2>
Self<A, S1> operator*(const Rotation2<A, B, S1>&, const detail::Coordinates<Self, F, S2, 3>&) {
  static_assert(detail::dimensions_must_match<2, 3, F>::value);
  return {};
}
template <class A, class B, class S1, template <class, class> class Self, class F, class S2>
Self<A, S1> operator*(const Rotation<A, B, S1>&, const detail::Coordinates<Self, F, S2, 2>&) {
  static_assert(detail::dimensions_must_match<3, 2, F>::value);
  return {};
}
template <class A, class B, class C, class D, class S1, class S2>
Rotation2<A, D, S1> operator*(const Rotation2<A, B, S1>&, const Rotation<C, D, S2>&) {
  static_assert(detail::dimensions_must_match<2, 3, C>::value);
  return {};
}
template <class A, class B, class C, class D, class S1, class S2>
Rotation<A, D, S1> operator*(const Rotation<A, B, S1>&, const Rotation2<C, D, S2>&) {
  static_assert(detail::dimensions_must_match<3, 2, C>::value);
  return {};
}

template <class To, class From, class S>
bool operator==(const Rotation2<To, From, S>& a, const Rotation2<To, From, S>& b) {
  return a.matrix() == b.matrix();
}
template <class To, class From, class S>
bool operator!=(const Rotation2<To, From, S>& a, const Rotation2<To, From, S>& b) {
  return !(a == b);
}

/// Prints "Rotation2<To, From>(angle)" in radians.
template <class To, class From, class S>
std::ostream& operator<<(std::ostream& os, const Rotation2<To, From, S>& r) {
  return os << "Rotation2<" << frame_name<To>() << ", " << frame_name<From>() << ">(" << r.angle() << " rad)";
}

/// Frame-free aliases, on rtf::DefaultFrame.
using Rotation2d = Rotation2<DefaultFrame, DefaultFrame, double>;
using Rotation2f = Rotation2<DefaultFrame, DefaultFrame, float>;

}  // namespace rtf
