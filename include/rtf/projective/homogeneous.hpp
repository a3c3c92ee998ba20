// rtf/projective/homogeneous.hpp: Homogeneous<F, S, Dim>, a point of the projective plane or
// space in frame F; w = 0 is a point at infinity.
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <optional>
#include <ostream>

#include "rtf/detail/scale.hpp"
#include "rtf/error.hpp"
#include "rtf/frame.hpp"
#include "rtf/point.hpp"
#include "rtf/tolerance.hpp"

namespace rtf {

/// Homogeneous coordinates (x, y, w) (Dim = 2) or (x, y, z, w) (Dim = 3) of a point in F,
/// defined up to a non-zero scale: (x, y, w) <-> (x/w, y/w) (Hartley & Zisserman, Multiple
/// View Geometry, 2.2.1 and 3.1). w = 0 is a point at infinity,
/// the common point of all lines (or planes) parallel to its direction; it has no
/// Cartesian coordinates, so to_point() throws for it and try_to_point() returns nullopt,
/// never inf. The all-zero vector is no point and is rejected where it would arise.
template <class F, class Scalar = double, int Dim = 3>
class Homogeneous {
  static_assert(Dim == 2 || Dim == 3, "rtf: homogeneous points are of the plane (2) or of space (3)");

 public:
  using scalar_type = Scalar;
  using frame = F;
  static constexpr int dimension = Dim;
  /// Affine and projective maps act on homogeneous points.
  static constexpr unsigned acted_on_by =
      detail::families(detail::product_family::affine, detail::product_family::projective);
  using eigen_type = Eigen::Matrix<Scalar, Dim + 1, 1>;
  using point_type = point_t<F, Scalar, Dim>;
  using vector_type = vector_t<F, Scalar, Dim>;

  /// The origin (0, ..., 0, 1).
  Homogeneous() : h_(eigen_type::Zero()) { h_(Dim) = Scalar(1); }
  /// From homogeneous coordinates. Throws rtf::InvalidArgument if they are all zero or
  /// not finite.
  template <class Derived>
  explicit Homogeneous(const Eigen::MatrixBase<Derived>& h) : h_(h) {
    if (!h_.allFinite()) detail::fail("rtf::Homogeneous: coordinates have a NaN or Inf entry");
    if (!(h_.cwiseAbs().maxCoeff() > Scalar(0))) {
      detail::fail("rtf::Homogeneous: (0, ..., 0) is not a point");
    }
  }
  /// A finite point: (p, 1).
  explicit Homogeneous(const point_type& p) {
    h_.template head<Dim>() = p.eigen();
    h_(Dim) = Scalar(1);
  }
  template <class OtherF, class OtherScalar, int OtherDim>
  Homogeneous(const Homogeneous<OtherF, OtherScalar, OtherDim>&) {
    static_assert(detail::dimensions_must_match<Dim, OtherDim, OtherF>::value);
    detail::reject_conversion<F, OtherF, Scalar, OtherScalar>();
  }

  /// The point at infinity in direction d: (d, 0). Throws for a zero or non-finite d.
  static Homogeneous at_infinity(const vector_type& direction) { return Homogeneous(direction_coordinates(direction)); }
  /// As at_infinity, but std::nullopt for a zero or non-finite d.
  static std::optional<Homogeneous> try_at_infinity(const vector_type& direction) {
    const eigen_type h = direction_coordinates(direction);
    if (!h.allFinite() || !(h.cwiseAbs().maxCoeff() > Scalar(0))) return std::nullopt;
    return Homogeneous(h);
  }

  const eigen_type& eigen() const noexcept { return h_; }
  Scalar w() const { return h_(Dim); }

  /// True if w is zero, or negligible next to the other coordinates (|w| <= tolerance
  /// times their largest magnitude).
  bool is_at_infinity(Scalar tolerance = Scalar(0)) const {
    using std::abs;
    return abs(h_(Dim)) <= tolerance * h_.template head<Dim>().cwiseAbs().maxCoeff();
  }

  /// The Cartesian point (x/w, ...). Throws rtf::InvalidArgument for a point at infinity,
  /// and for one so far out that x/w overflows (w tiny next to x: no double holds it).
  point_type to_point() const {
    if (!(h_(Dim) != Scalar(0))) {
      detail::fail("rtf::Homogeneous::to_point: the point is at infinity (w = 0); it has no Cartesian coordinates");
    }
    const Eigen::Matrix<Scalar, Dim, 1> x = h_.template head<Dim>() / h_(Dim);
    if (!x.allFinite()) {
      detail::fail(
          "rtf::Homogeneous::to_point: x / w overflows (w is too small next to x); the point is beyond "
          "the range of the scalar type");
    }
    return point_type(x);
  }
  /// As to_point, but std::nullopt for a point at infinity or one whose x/w overflows:
  /// never Inf.
  std::optional<point_type> try_to_point() const {
    if (!(h_(Dim) != Scalar(0))) return std::nullopt;
    const Eigen::Matrix<Scalar, Dim, 1> x = h_.template head<Dim>() / h_(Dim);
    if (!x.allFinite()) return std::nullopt;
    return point_type(x);
  }
  /// The direction part (x, y[, z]), e.g. the direction of a point at infinity.
  vector_type direction() const { return vector_type(Eigen::Matrix<Scalar, Dim, 1>(h_.template head<Dim>())); }

  /// The same point scaled to unit norm with its first non-zero coordinate from the end
  /// positive (w > 0 for finite points), a canonical representative.
  Homogeneous normalized() const {
    // Scaled to unit size first, so that coordinates of 1e200 or 1e-200 keep their norm.
    const eigen_type scaled = detail::scaled_to_unit(h_);
    eigen_type n = scaled / scaled.norm();
    for (int i = Dim; i >= 0; --i) {
      if (n(i) != Scalar(0)) {
        if (n(i) < Scalar(0)) n = -n;
        break;
      }
    }
    return Homogeneous(n);
  }

  /// True if both represent the same projective point: their normalized coordinates
  /// agree within `tolerance`.
  bool is_approx(const Homogeneous& other, Scalar tolerance = default_tolerance<Scalar>()) const {
    return (normalized().h_ - other.normalized().h_).cwiseAbs().maxCoeff() <= tolerance;
  }

  /// The same coordinates in another scalar type.
  template <class NewScalar>
  Homogeneous<F, NewScalar, Dim> cast() const {
    return Homogeneous<F, NewScalar, Dim>(Eigen::Matrix<NewScalar, Dim + 1, 1>(h_.template cast<NewScalar>()));
  }

  template <class NewF>
  Homogeneous<NewF, Scalar, Dim> relabel() const {
    return Homogeneous<NewF, Scalar, Dim>(h_);
  }

 private:
  static eigen_type direction_coordinates(const vector_type& direction) {
    eigen_type h;
    h.template head<Dim>() = direction.eigen();
    h(Dim) = Scalar(0);
    return h;
  }
  eigen_type h_;
};

template <class F, class Scalar = double>
using Homogeneous2 = Homogeneous<F, Scalar, 2>;
template <class F, class Scalar = double>
using Homogeneous3 = Homogeneous<F, Scalar, 3>;

/// Exact equality of the coordinates; (2, 4, 2) and (1, 2, 1) are the same point but not
/// equal (is_approx compares up to scale).
template <class F, class S, int Dim>
bool operator==(const Homogeneous<F, S, Dim>& a, const Homogeneous<F, S, Dim>& b) {
  return a.eigen() == b.eigen();
}
template <class F, class S, int Dim>
bool operator!=(const Homogeneous<F, S, Dim>& a, const Homogeneous<F, S, Dim>& b) {
  return !(a == b);
}

/// Prints "Homogeneous<F>(x, y, w)".
template <class F, class S, int Dim>
std::ostream& operator<<(std::ostream& os, const Homogeneous<F, S, Dim>& h) {
  os << "Homogeneous<" << frame_name<F>() << ">(";
  for (int i = 0; i <= Dim; ++i) os << (i > 0 ? ", " : "") << h.eigen()(i);
  return os << ")";
}

}  // namespace rtf
