// rtf/projective/projective.hpp: Projective<To, From, S, Dim>, a general homogeneous matrix
// (homography) with a perspective row.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>

#include <cmath>
#include <optional>
#include <ostream>
#include <type_traits>

#include "rtf/detail/invertible.hpp"
#include "rtf/detail/space.hpp"
#include "rtf/error.hpp"
#include "rtf/frame.hpp"
#include "rtf/point.hpp"
#include "rtf/projective/affine.hpp"
#include "rtf/projective/homogeneous.hpp"
#include "rtf/projective/line2.hpp"
#include "rtf/tolerance.hpp"

namespace rtf {

/// A projective map of the plane (Dim = 2, 3x3) or space (Dim = 3, 4x4) acting on
/// homogeneous points, defined up to a non-zero scale (Hartley & Zisserman, Multiple View
/// Geometry, 2.3 and 3.2). Laid out for Dim = 3,
///     [a d g l]
///     [b e i m]    top-left 3x3: local scaling, shear, rotation, reflection (linear)
///     [c f j n]    (l, m, n): translation (translation)
///     [p q r s]    (p, q, r): perspective (perspective_row), s: overall scale (overall_scale)
/// A point (x, y, z, 1) maps to (..., p x + q y + r z + s): the perspective row makes w
/// depend on the point; s alone divides every Cartesian coordinate by s. Points at
/// infinity can become finite and vice versa. Any finite, non-zero matrix is accepted;
/// inverse() requires it to be non-singular.
template <class To, class From, class Scalar = double, int Dim = 3>
class Projective {
  static_assert(Dim == 2 || Dim == 3, "rtf: projective maps are of the plane (2) or of space (3)");

 public:
  using scalar_type = Scalar;
  using to_frame = To;
  using from_frame = From;
  static constexpr int dimension = Dim;
  static constexpr detail::product_family family = detail::product_family::projective;
  using matrix_type = Eigen::Matrix<Scalar, Dim + 1, Dim + 1>;
  using rotation_type = typename detail::space<Dim>::template rotation<To, From, Scalar>;
  using transform_type = typename detail::space<Dim>::template transform<To, From, Scalar>;

  /// The identity.
  Projective() : h_(matrix_type::Identity()) {}
  /// From a (Dim + 1) x (Dim + 1) matrix. Throws rtf::InvalidArgument if it has a NaN or
  /// Inf entry or is all zero.
  template <class Derived>
  explicit Projective(const Eigen::MatrixBase<Derived>& h) : h_(h) {
    if (!h_.allFinite()) detail::fail("rtf::Projective: the matrix has a NaN or Inf entry");
    if (!(h_.cwiseAbs().maxCoeff() > Scalar(0))) detail::fail("rtf::Projective: the zero matrix is no map");
  }
  /// Every affine map, rotation and rigid transform is a projective map (freely).
  explicit Projective(const Affine<To, From, Scalar, Dim>& a) : h_(a.matrix()) {}
  explicit Projective(const rotation_type& r) : h_(Affine<To, From, Scalar, Dim>(r).matrix()) {}
  explicit Projective(const transform_type& t) : h_(Affine<To, From, Scalar, Dim>(t).matrix()) {}
  template <class OtherTo, class OtherFrom, class OtherScalar, int OtherDim>
  Projective(const Projective<OtherTo, OtherFrom, OtherScalar, OtherDim>&) {
    static_assert(detail::dimensions_must_match<Dim, OtherDim, OtherTo>::value);
    static_assert(detail::frames_must_be_equal<To, From, OtherTo, OtherFrom>::value);
    static_assert(detail::scalars_must_match<Scalar, OtherScalar>::value);
  }

  static Projective identity() { return Projective(); }

  const matrix_type& matrix() const noexcept { return h_; }
  /// The blocks of the matrix, named as Affine names them.
  Eigen::Matrix<Scalar, Dim, Dim> linear() const { return h_.template topLeftCorner<Dim, Dim>(); }
  Eigen::Matrix<Scalar, Dim, 1> translation() const { return h_.template topRightCorner<Dim, 1>(); }
  Eigen::Matrix<Scalar, 1, Dim> perspective_row() const { return h_.template bottomLeftCorner<1, Dim>(); }
  Scalar overall_scale() const { return h_(Dim, Dim); }

  /// The inverse map. Throws rtf::InvalidArgument if the matrix is singular.
  Projective<From, To, Scalar, Dim> inverse() const {
    return Projective<From, To, Scalar, Dim>(detail::inverse_or_fail(h_, "rtf::Projective::inverse"));
  }
  /// As inverse, but std::nullopt for a singular matrix.
  std::optional<Projective<From, To, Scalar, Dim>> try_inverse() const {
    const auto inv = detail::inverse_if_regular(h_);
    if (!inv) return std::nullopt;
    return Projective<From, To, Scalar, Dim>(*inv);
  }

  /// The affine map this is, if its last row is (0 ... 0 s) with s != 0 (within
  /// `tolerance` relative to s): the matrix divided by s. Else rtf::InvalidArgument.
  Affine<To, From, Scalar, Dim> to_affine(Scalar tolerance = default_tolerance<Scalar>()) const {
    auto a = try_to_affine(tolerance);
    if (!a) {
      detail::fail(
          "rtf::Projective::to_affine: the perspective row is not zero (or the overall scale is), "
          "so the map is not affine");
    }
    return *a;
  }
  std::optional<Affine<To, From, Scalar, Dim>> try_to_affine(Scalar tolerance = default_tolerance<Scalar>()) const {
    using std::abs;
    const Scalar s = h_(Dim, Dim);
    if (!(abs(s) > Scalar(0)) || !(perspective_row().cwiseAbs().maxCoeff() <= tolerance * abs(s))) return std::nullopt;
    const Eigen::Matrix<Scalar, Dim, Dim + 1> top = h_.template topRows<Dim>() / s;
    return Affine<To, From, Scalar, Dim>(top);
  }
  /// The rigid transform this is, if it passes the affine and then the SO(n)/SE(n) check.
  transform_type to_transform(Scalar tolerance = default_tolerance<Scalar>()) const {
    return to_affine(tolerance).to_transform(tolerance);
  }
  std::optional<transform_type> try_to_transform(Scalar tolerance = default_tolerance<Scalar>()) const {
    const auto a = try_to_affine(tolerance);
    if (!a) return std::nullopt;
    return a->try_to_transform(tolerance);
  }

  /// The same map in another scalar type.
  template <class NewScalar>
  Projective<To, From, NewScalar, Dim> cast() const {
    return Projective<To, From, NewScalar, Dim>(
        Eigen::Matrix<NewScalar, Dim + 1, Dim + 1>(h_.template cast<NewScalar>()));
  }
  /// x = x * map, for a map of the From frame.
  template <class RightTo, class RightFrom, class RightScalar>
  Projective& operator*=(const Projective<RightTo, RightFrom, RightScalar, Dim>& map) {
    if constexpr (detail::compound_must_keep_frames<To, From, RightTo, RightFrom>::value &&
                  detail::scalars_must_match<Scalar, RightScalar>::value) {
      *this = *this * map;
    }
    return *this;
  }

  template <class NewTo, class NewFrom>
  Projective<NewTo, NewFrom, Scalar, Dim> relabel() const {
    return Projective<NewTo, NewFrom, Scalar, Dim>(h_);
  }
  /// True if both are the same map up to scale: the matrices, each scaled to unit
  /// Frobenius norm with the sign of its largest entry positive, agree within tolerance.
  bool is_approx(const Projective& other, Scalar tolerance = default_tolerance<Scalar>()) const {
    return (canonical(h_) - canonical(other.h_)).cwiseAbs().maxCoeff() <= tolerance;
  }

 private:
  static matrix_type canonical(const matrix_type& m) {
    Eigen::Index r, c;
    m.cwiseAbs().maxCoeff(&r, &c);
    const Scalar sign = m(r, c) < Scalar(0) ? Scalar(-1) : Scalar(1);
    return sign * m / m.norm();
  }
  matrix_type h_;
};

template <class To, class From, class Scalar = double>
using Projective2 = Projective<To, From, Scalar, 2>;
template <class To, class From, class Scalar = double>
using Projective3 = Projective<To, From, Scalar, 3>;

/// Projective<A, B> * Projective<B, C> -> Projective<A, C>.
template <class A, class B, class C, class D, class S1, class S2, int D1, int D2>
Projective<A, D, S1, D1> operator*(const Projective<A, B, S1, D1>& left, const Projective<C, D, S2, D2>& right) {
  constexpr bool ok = detail::maps_must_compose<A, B, C, D, S1, S2, D1, D2>::value;
  if constexpr (ok) {
    return Projective<A, D, S1, D1>(typename Projective<A, D, S1, D1>::matrix_type(left.matrix() * right.matrix()));
  } else {
    return {};
  }
}

/// Projective<A, B> applied to a homogeneous point of B: H x. Throws rtf::InvalidArgument
/// if the point is in the map's kernel (H x = 0, possible only for a singular H).
template <class A, class B, class S1, int D1, class F, class S2, int D2>
Homogeneous<A, S1, D1> operator*(const Projective<A, B, S1, D1>& map, const Homogeneous<F, S2, D2>& x) {
  constexpr bool ok = detail::map_must_act<B, F, S1, S2, D1, D2>::value;
  if constexpr (ok) {
    return Homogeneous<A, S1, D1>(typename Homogeneous<A, S1, D1>::eigen_type(map.matrix() * x.eigen()));
  } else {
    return {};
  }
}

/// Projective<A, B> (Dim 2) applied to a line of B: lines map by H^-T, so that
/// l . x = 0 implies (H^-T l) . (H x) = 0. Throws rtf::InvalidArgument if H is singular.
template <class A, class B, class S1, class F, class S2>
Line2<A, S1> operator*(const Projective<A, B, S1, 2>& map, const Line2<F, S2>& l) {
  constexpr bool ok = detail::map_must_accept<B, F>::value && detail::scalars_must_match<S1, S2>::value;
  if constexpr (ok) {
    const Eigen::Matrix<S1, 3, 3> inverse =
        detail::inverse_or_fail(map.matrix(), "rtf: mapping a line by a Projective");
    return Line2<A, S1>(Eigen::Matrix<S1, 3, 1>(inverse.transpose() * l.eigen()));
  } else {
    return Line2<A, S1>::at_infinity();
  }
}

/// Exact equality of the matrices; two matrices that differ by a scale are the same map
/// but not equal (is_approx compares up to scale).
template <class To, class From, class S, int Dim>
bool operator==(const Projective<To, From, S, Dim>& a, const Projective<To, From, S, Dim>& b) {
  return a.matrix() == b.matrix();
}
template <class To, class From, class S, int Dim>
bool operator!=(const Projective<To, From, S, Dim>& a, const Projective<To, From, S, Dim>& b) {
  return !(a == b);
}

/// Prints "Projective<To, From>" and the matrix.
template <class To, class From, class S, int Dim>
std::ostream& operator<<(std::ostream& os, const Projective<To, From, S, Dim>& p) {
  const Eigen::IOFormat format(Eigen::StreamPrecision, 0, ", ", "\n", "  [", "]");
  return os << "Projective<" << frame_name<To>() << ", " << frame_name<From>() << ">\n" << p.matrix().format(format);
}

}  // namespace rtf
