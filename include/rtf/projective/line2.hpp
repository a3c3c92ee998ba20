// rtf/projective/line2.hpp: Line2<F>, a line of the projective plane of frame F in
// homogeneous coordinates; join of points, meet of lines, the line at infinity.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <optional>
#include <ostream>

#include "rtf/detail/scale.hpp"
#include "rtf/error.hpp"
#include "rtf/frame.hpp"
#include "rtf/point.hpp"
#include "rtf/projective/homogeneous.hpp"
#include "rtf/tolerance.hpp"

namespace rtf {

/// The line l = (a, b, c) of the plane of F: the points (x, y, w) with a x + b y + c w = 0,
/// defined up to a non-zero scale. Point-line duality makes join and meet the same cross
/// product: the line through p and q is p x q, the point on l and m is l x m; parallel
/// lines meet at the point at infinity of their direction, and all points at infinity
/// lie on the line at infinity (0, 0, 1).
template <class F, class Scalar = double>
class Line2 {
 public:
  using scalar_type = Scalar;
  using frame = F;
  using eigen_type = Eigen::Matrix<Scalar, 3, 1>;
  static constexpr int dimension = 2;
  /// Projective maps of the plane act on lines (by the inverse transpose).
  static constexpr unsigned acted_on_by = detail::families(detail::product_family::projective);

  /// From (a, b, c). Throws rtf::InvalidArgument if all are zero or one is not finite.
  template <class Derived>
  explicit Line2(const Eigen::MatrixBase<Derived>& l) : l_(l) {
    if (!l_.allFinite()) detail::fail("rtf::Line2: coefficients have a NaN or Inf entry");
    if (!(l_.cwiseAbs().maxCoeff() > Scalar(0))) detail::fail("rtf::Line2: (0, 0, 0) is not a line");
  }
  Line2(Scalar a, Scalar b, Scalar c) : Line2(eigen_type(a, b, c)) {}
  template <class OtherF, class OtherScalar>
  Line2(const Line2<OtherF, OtherScalar>&) {
    detail::reject_conversion<F, OtherF, Scalar, OtherScalar>();
  }

  /// The line at infinity, (0, 0, 1).
  static Line2 at_infinity() { return Line2(eigen_type(Scalar(0), Scalar(0), Scalar(1))); }

  const eigen_type& eigen() const noexcept { return l_; }

  /// True if p lies on the line: |l . p| <= tolerance * |l| |p| (scale-invariant).
  bool contains(const Homogeneous<F, Scalar, 2>& p, Scalar tolerance = default_tolerance<Scalar>()) const {
    using std::abs;
    return abs(l_.dot(p.eigen())) <= tolerance * l_.norm() * p.eigen().norm();
  }
  bool contains(const Point2<F, Scalar>& p, Scalar tolerance = default_tolerance<Scalar>()) const {
    return contains(Homogeneous<F, Scalar, 2>(p), tolerance);
  }

  /// True for the line at infinity (a = b = 0).
  bool is_at_infinity(Scalar tolerance = Scalar(0)) const {
    using std::abs;
    return abs(l_.x()) <= tolerance * abs(l_.z()) && abs(l_.y()) <= tolerance * abs(l_.z());
  }

  /// The same line scaled so that (a, b) is a unit normal: then l . (x, y, 1) is the
  /// signed distance of (x, y) from the line. Throws for the line at infinity.
  Line2 normalized() const {
    const Scalar n = l_.template head<2>().norm();
    if (!(n > Scalar(0))) detail::fail("rtf::Line2::normalized: the line at infinity has no normal");
    return Line2(eigen_type(l_ / n));
  }
  /// A unit normal (a, b) / |(a, b)|.
  Vector2<F, Scalar> normal() const {
    return Vector2<F, Scalar>(Eigen::Matrix<Scalar, 2, 1>(normalized().l_.template head<2>()));
  }
  /// A unit direction along the line, (b, -a) / |(a, b)|.
  Vector2<F, Scalar> direction() const {
    const eigen_type n = normalized().l_;
    return Vector2<F, Scalar>(n.y(), -n.x());
  }
  /// Signed distance of p from the line (positive on the side its normal points to).
  Scalar signed_distance(const Point2<F, Scalar>& p) const {
    const eigen_type n = normalized().l_;
    return n.x() * p.x() + n.y() * p.y() + n.z();
  }

  /// True if both are the same line (up to scale) within `tolerance`.
  bool is_approx(const Line2& other, Scalar tolerance = default_tolerance<Scalar>()) const {
    return Homogeneous<F, Scalar, 2>(l_).is_approx(Homogeneous<F, Scalar, 2>(other.l_), tolerance);
  }

  /// The same coefficients in another scalar type.
  template <class NewScalar>
  Line2<F, NewScalar> cast() const {
    return Line2<F, NewScalar>(Eigen::Matrix<NewScalar, 3, 1>(l_.template cast<NewScalar>()));
  }

  template <class NewF>
  Line2<NewF, Scalar> relabel() const {
    return Line2<NewF, Scalar>(l_);
  }

 private:
  eigen_type l_;
};

namespace detail {
// The cross product of two homogeneous triples, or why there is none: it vanishes (relative
// to the operands, each scaled to unit size first so that the test neither overflows nor
// underflows) exactly when they are the same point or the same line.
template <class Scalar>
Verdict<Eigen::Matrix<Scalar, 3, 1>> checked_cross(const Eigen::Matrix<Scalar, 3, 1>& a,
                                                   const Eigen::Matrix<Scalar, 3, 1>& b, const char* function,
                                                   const char* why) {
  const Eigen::Matrix<Scalar, 3, 1> ua = scaled_to_unit(a), ub = scaled_to_unit(b);
  if (!(ua.cross(ub).norm() > Scalar(16) * std::numeric_limits<Scalar>::epsilon() * ua.norm() * ub.norm())) {
    return invalid<Eigen::Matrix<Scalar, 3, 1>>(function, why);
  }
  return valid(Eigen::Matrix<Scalar, 3, 1>(a.cross(b)));
}
// p x q. For two finite points its last coefficient is taken from their difference instead,
// -n . (p + q) / 2 with n = (p_y - q_y, q_x - p_x) (the same value in exact arithmetic), so
// that the line passes through both to rounding even when they are close: the cross
// product's p_x q_y - p_y q_x cancels, and for points 1e-10 apart at 1e3 misses them by 1e-3.
template <class Scalar>
Verdict<Eigen::Matrix<Scalar, 3, 1>> join_coordinates(const Eigen::Matrix<Scalar, 3, 1>& p,
                                                      const Eigen::Matrix<Scalar, 3, 1>& q) {
  auto l = checked_cross(p, q, "rtf::join", "the two points are the same; no unique line");
  if (!l.value || !(p(2) != Scalar(0)) || !(q(2) != Scalar(0))) return l;
  const Eigen::Matrix<Scalar, 2, 1> a = p.template head<2>() / p(2), b = q.template head<2>() / q(2);
  if (!a.allFinite() || !b.allFinite()) return l;
  const Scalar w = p(2) * q(2);
  const Eigen::Matrix<Scalar, 2, 1> n(a.y() - b.y(), b.x() - a.x());
  const Eigen::Matrix<Scalar, 3, 1> finite(w * n.x(), w * n.y(), -w * (n.dot(a + b) / Scalar(2)));
  if (finite.allFinite()) *l.value = finite;
  return l;
}
template <class Scalar>
Verdict<Eigen::Matrix<Scalar, 3, 1>> meet_coordinates(const Eigen::Matrix<Scalar, 3, 1>& l,
                                                      const Eigen::Matrix<Scalar, 3, 1>& m) {
  return checked_cross(l, m, "rtf::meet", "the two lines are the same; no unique point");
}
}  // namespace detail

/// The line through p and q, p x q (Hartley & Zisserman, Multiple View Geometry, 2.2.1).
/// Throws rtf::InvalidArgument if p and q are the same point (to within 16 epsilon
/// relative), where the line is undetermined.
template <class F1, class F2, class S>
Line2<F1, S> join(const Homogeneous<F1, S, 2>& p, const Homogeneous<F2, S, 2>& q) {
  static_assert(detail::frames_must_match<F1, F2>::value);
  return Line2<F1, S>(detail::value_or_fail(detail::join_coordinates(p.eigen(), q.eigen())));
}
template <class F1, class F2, class S>
Line2<F1, S> join(const Point2<F1, S>& p, const Point2<F2, S>& q) {
  return join(Homogeneous<F1, S, 2>(p), Homogeneous<F2, S, 2>(q));
}
/// As join, but std::nullopt for the same point twice.
template <class F1, class F2, class S>
std::optional<Line2<F1, S>> try_join(const Homogeneous<F1, S, 2>& p, const Homogeneous<F2, S, 2>& q) {
  static_assert(detail::frames_must_match<F1, F2>::value);
  const auto l = detail::join_coordinates(p.eigen(), q.eigen());
  if (!l.value) return std::nullopt;
  return Line2<F1, S>(*l.value);
}
template <class F1, class F2, class S>
std::optional<Line2<F1, S>> try_join(const Point2<F1, S>& p, const Point2<F2, S>& q) {
  return try_join(Homogeneous<F1, S, 2>(p), Homogeneous<F2, S, 2>(q));
}

/// The point where l and m meet, l x m: a point at infinity (w = 0) when they are
/// parallel, in their common direction (Hartley & Zisserman, 2.2.2). Throws
/// rtf::InvalidArgument if l and m are the same line.
template <class F1, class F2, class S>
Homogeneous<F1, S, 2> meet(const Line2<F1, S>& l, const Line2<F2, S>& m) {
  static_assert(detail::frames_must_match<F1, F2>::value);
  return Homogeneous<F1, S, 2>(detail::value_or_fail(detail::meet_coordinates(l.eigen(), m.eigen())));
}
/// As meet, but std::nullopt for the same line twice.
template <class F1, class F2, class S>
std::optional<Homogeneous<F1, S, 2>> try_meet(const Line2<F1, S>& l, const Line2<F2, S>& m) {
  static_assert(detail::frames_must_match<F1, F2>::value);
  const auto p = detail::meet_coordinates(l.eigen(), m.eigen());
  if (!p.value) return std::nullopt;
  return Homogeneous<F1, S, 2>(*p.value);
}

/// Exact equality of the coefficients; (2, 4, 2) and (1, 2, 1) are the same line but not
/// equal (is_approx compares up to scale).
template <class F, class S>
bool operator==(const Line2<F, S>& a, const Line2<F, S>& b) {
  return a.eigen() == b.eigen();
}
template <class F, class S>
bool operator!=(const Line2<F, S>& a, const Line2<F, S>& b) {
  return !(a == b);
}

/// Prints "Line2<F>(a, b, c)".
template <class F, class S>
std::ostream& operator<<(std::ostream& os, const Line2<F, S>& l) {
  return os << "Line2<" << frame_name<F>() << ">(" << l.eigen().x() << ", " << l.eigen().y() << ", " << l.eigen().z()
            << ")";
}

}  // namespace rtf
