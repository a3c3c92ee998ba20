// rtf/point.hpp: Vector (free vector), Point (position) and Points (3xN batch), frame-tagged.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross()

#include <cstddef>
#include <ostream>
#include <type_traits>
#include <utility>

#include "rtf/frame.hpp"

namespace rtf {

/// A free vector (a direction or displacement) with coordinates in frame F. Translation
/// does not act on it: `Transform<A, F> * Vector<F>` only rotates it. Default: zero.
template <class F, class Scalar = double>
class Vector {
 public:
  using scalar_type = Scalar;
  using frame = F;
  using eigen_type = Eigen::Matrix<Scalar, 3, 1>;

  Vector() : v_(eigen_type::Zero()) {}
  Vector(Scalar x, Scalar y, Scalar z) : v_(x, y, z) {}
  /// From Eigen coordinates, which the caller asserts are expressed in F.
  template <class Derived>
  explicit Vector(const Eigen::MatrixBase<Derived>& v) : v_(v) {}

  template <class OtherF, class OtherScalar>
  Vector(const Vector<OtherF, OtherScalar>&) {
    static_assert(detail::frames_must_match<F, OtherF>::value);
    static_assert(detail::scalars_must_match<Scalar, OtherScalar>::value);
  }

  static Vector zero() { return Vector(); }
  static Vector unit_x() { return Vector(eigen_type::UnitX()); }
  static Vector unit_y() { return Vector(eigen_type::UnitY()); }
  static Vector unit_z() { return Vector(eigen_type::UnitZ()); }

  const eigen_type& eigen() const noexcept { return v_; }
  Scalar x() const { return v_.x(); }
  Scalar y() const { return v_.y(); }
  Scalar z() const { return v_.z(); }
  Scalar operator[](Eigen::Index i) const { return v_[i]; }

  Scalar norm() const { return v_.norm(); }
  Scalar squared_norm() const { return v_.squaredNorm(); }
  /// The unit vector along this one; a zero vector gives NaN coordinates (Eigen's rule
  /// would return zero, which is a silent wrong direction).
  Vector normalized() const { return Vector(eigen_type(v_ / v_.norm())); }

  Scalar dot(const Vector& other) const { return v_.dot(other.v_); }
  Vector cross(const Vector& other) const { return Vector(eigen_type(v_.cross(other.v_))); }

  Vector operator-() const { return Vector(eigen_type(-v_)); }
  Vector& operator+=(const Vector& other) { v_ += other.v_; return *this; }
  Vector& operator-=(const Vector& other) { v_ -= other.v_; return *this; }
  Vector& operator*=(Scalar s) { v_ *= s; return *this; }
  Vector& operator/=(Scalar s) { v_ /= s; return *this; }

  template <class NewF>
  Vector<NewF, Scalar> relabel() const { return Vector<NewF, Scalar>(v_); }
  template <class NewScalar>
  Vector<F, NewScalar> cast() const {
    return Vector<F, NewScalar>(Eigen::Matrix<NewScalar, 3, 1>(v_.template cast<NewScalar>()));
  }

  bool is_approx(const Vector& other, Scalar tolerance) const {
    using std::abs;
    return (v_ - other.v_).cwiseAbs().maxCoeff() <= tolerance;
  }

 private:
  eigen_type v_;
};

/// A position with coordinates in frame F: moved by translations, unlike Vector.
/// Point - Point is a Vector, Point + Vector is a Point, Point + Point does not compile.
/// Default: the origin of F.
template <class F, class Scalar = double>
class Point {
 public:
  using scalar_type = Scalar;
  using frame = F;
  using eigen_type = Eigen::Matrix<Scalar, 3, 1>;

  Point() : p_(eigen_type::Zero()) {}
  Point(Scalar x, Scalar y, Scalar z) : p_(x, y, z) {}
  /// From Eigen coordinates, which the caller asserts are expressed in F.
  template <class Derived>
  explicit Point(const Eigen::MatrixBase<Derived>& p) : p_(p) {}

  template <class OtherF, class OtherScalar>
  Point(const Point<OtherF, OtherScalar>&) {
    static_assert(detail::frames_must_match<F, OtherF>::value);
    static_assert(detail::scalars_must_match<Scalar, OtherScalar>::value);
  }

  static Point origin() { return Point(); }

  const eigen_type& eigen() const noexcept { return p_; }
  Scalar x() const { return p_.x(); }
  Scalar y() const { return p_.y(); }
  Scalar z() const { return p_.z(); }
  Scalar operator[](Eigen::Index i) const { return p_[i]; }

  /// The displacement from the origin of F to this point.
  Vector<F, Scalar> vector() const { return Vector<F, Scalar>(p_); }

  Point& operator+=(const Vector<F, Scalar>& v) { p_ += v.eigen(); return *this; }
  Point& operator-=(const Vector<F, Scalar>& v) { p_ -= v.eigen(); return *this; }

  template <class NewF>
  Point<NewF, Scalar> relabel() const { return Point<NewF, Scalar>(p_); }
  template <class NewScalar>
  Point<F, NewScalar> cast() const {
    return Point<F, NewScalar>(Eigen::Matrix<NewScalar, 3, 1>(p_.template cast<NewScalar>()));
  }

  bool is_approx(const Point& other, Scalar tolerance) const {
    return (p_ - other.p_).cwiseAbs().maxCoeff() <= tolerance;
  }

 private:
  eigen_type p_;
};

/// A batch of N points in frame F, stored as the columns of a 3xN Eigen matrix (x, y, z
/// interleaved in memory). Transforms apply to the whole batch at once.
template <class F, class Scalar = double>
class Points {
 public:
  using scalar_type = Scalar;
  using frame = F;
  using eigen_type = Eigen::Matrix<Scalar, 3, Eigen::Dynamic>;

  Points() = default;
  /// n points, all at the origin of F.
  explicit Points(std::size_t n) : p_(eigen_type::Zero(3, static_cast<Eigen::Index>(n))) {}
  /// From a 3xN Eigen matrix whose columns are coordinates in F.
  template <class Derived>
  explicit Points(const Eigen::MatrixBase<Derived>& p) : p_(p) {}
  explicit Points(eigen_type&& p) noexcept : p_(std::move(p)) {}

  template <class OtherF, class OtherScalar>
  Points(const Points<OtherF, OtherScalar>&) {
    static_assert(detail::frames_must_match<F, OtherF>::value);
    static_assert(detail::scalars_must_match<Scalar, OtherScalar>::value);
  }

  std::size_t size() const noexcept { return static_cast<std::size_t>(p_.cols()); }
  bool empty() const noexcept { return p_.cols() == 0; }
  const eigen_type& eigen() const noexcept { return p_; }
  /// Mutable access to the coordinates, e.g. to fill a batch in place.
  eigen_type& eigen() noexcept { return p_; }

  Point<F, Scalar> operator[](std::size_t i) const {
    return Point<F, Scalar>(Eigen::Matrix<Scalar, 3, 1>(p_.col(static_cast<Eigen::Index>(i))));
  }
  void set(std::size_t i, const Point<F, Scalar>& p) { p_.col(static_cast<Eigen::Index>(i)) = p.eigen(); }

  template <class NewF>
  Points<NewF, Scalar> relabel() const { return Points<NewF, Scalar>(p_); }

 private:
  eigen_type p_;
};

// Affine arithmetic of points and vectors (frames must match, scalars must match).

template <class F1, class F2, class S1, class S2>
Vector<F1, S1> operator+(const Vector<F1, S1>& a, const Vector<F2, S2>& b) {
  static_assert(detail::frames_must_match<F1, F2>::value);
  static_assert(detail::scalars_must_match<S1, S2>::value);
  return Vector<F1, S1>(Eigen::Matrix<S1, 3, 1>(a.eigen() + b.eigen()));
}
template <class F1, class F2, class S1, class S2>
Vector<F1, S1> operator-(const Vector<F1, S1>& a, const Vector<F2, S2>& b) {
  static_assert(detail::frames_must_match<F1, F2>::value);
  static_assert(detail::scalars_must_match<S1, S2>::value);
  return Vector<F1, S1>(Eigen::Matrix<S1, 3, 1>(a.eigen() - b.eigen()));
}
// The scalar argument is not deduced, so `2 * v` works for a Vector<F, double>.
template <class F, class S>
Vector<F, S> operator*(const Vector<F, S>& v, typename Vector<F, S>::scalar_type s) {
  return Vector<F, S>(Eigen::Matrix<S, 3, 1>(v.eigen() * s));
}
template <class F, class S>
Vector<F, S> operator*(typename Vector<F, S>::scalar_type s, const Vector<F, S>& v) {
  return Vector<F, S>(Eigen::Matrix<S, 3, 1>(s * v.eigen()));
}
template <class F, class S>
Vector<F, S> operator/(const Vector<F, S>& v, typename Vector<F, S>::scalar_type s) {
  return Vector<F, S>(Eigen::Matrix<S, 3, 1>(v.eigen() / s));
}

template <class F1, class F2, class S1, class S2>
Vector<F1, S1> operator-(const Point<F1, S1>& a, const Point<F2, S2>& b) {
  static_assert(detail::frames_must_match<F1, F2>::value);
  static_assert(detail::scalars_must_match<S1, S2>::value);
  return Vector<F1, S1>(Eigen::Matrix<S1, 3, 1>(a.eigen() - b.eigen()));
}
template <class F1, class F2, class S1, class S2>
Point<F1, S1> operator+(const Point<F1, S1>& p, const Vector<F2, S2>& v) {
  static_assert(detail::frames_must_match<F1, F2>::value);
  static_assert(detail::scalars_must_match<S1, S2>::value);
  return Point<F1, S1>(Eigen::Matrix<S1, 3, 1>(p.eigen() + v.eigen()));
}
template <class F1, class F2, class S1, class S2>
Point<F1, S1> operator+(const Vector<F2, S2>& v, const Point<F1, S1>& p) {
  return p + v;
}
template <class F1, class F2, class S1, class S2>
Point<F1, S1> operator-(const Point<F1, S1>& p, const Vector<F2, S2>& v) {
  static_assert(detail::frames_must_match<F1, F2>::value);
  static_assert(detail::scalars_must_match<S1, S2>::value);
  return Point<F1, S1>(Eigen::Matrix<S1, 3, 1>(p.eigen() - v.eigen()));
}

namespace detail {
template <class T>
inline constexpr bool always_false = false;
}  // namespace detail

/// Adding two positions has no meaning (it depends on the origin); this overload exists
/// only to say so.
template <class F1, class F2, class S1, class S2>
Point<F1, S1> operator+(const Point<F1, S1>&, const Point<F2, S2>&) {
  static_assert(detail::always_false<F1>,
                "rtf: point + point is undefined: positions do not add. Use point + vector "
                "-> point, point - point -> vector, or add p.vector() explicitly");
  return {};
}

template <class F, class S>
bool operator==(const Vector<F, S>& a, const Vector<F, S>& b) { return a.eigen() == b.eigen(); }
template <class F, class S>
bool operator!=(const Vector<F, S>& a, const Vector<F, S>& b) { return !(a == b); }
template <class F, class S>
bool operator==(const Point<F, S>& a, const Point<F, S>& b) { return a.eigen() == b.eigen(); }
template <class F, class S>
bool operator!=(const Point<F, S>& a, const Point<F, S>& b) { return !(a == b); }

template <class F, class S>
std::ostream& operator<<(std::ostream& os, const Vector<F, S>& v) {
  return os << "Vector<" << frame_name<F>() << ">(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
}
template <class F, class S>
std::ostream& operator<<(std::ostream& os, const Point<F, S>& p) {
  return os << "Point<" << frame_name<F>() << ">(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
}
template <class F, class S>
std::ostream& operator<<(std::ostream& os, const Points<F, S>& p) {
  return os << "Points<" << frame_name<F>() << ">[" << p.size() << "]";
}

}  // namespace rtf
