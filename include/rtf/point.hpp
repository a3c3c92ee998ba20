// rtf/point.hpp: free vectors and positions, frame-tagged, in 3-D (Vector, Point) and in the
// plane (Vector2, Point2), and the 3xN batch Points.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross()

#include <algorithm>
#include <cstddef>
#include <ostream>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "rtf/detail/space.hpp"
#include "rtf/frame.hpp"
#include "rtf/tolerance.hpp"

namespace rtf {

/// The Cartesian point type of dimension Dim (2 or 3) in frame F: Point2 or Point.
template <class F, class Scalar, int Dim>
using point_t = typename detail::space<Dim>::template point<F, Scalar>;
/// The free vector type of dimension Dim (2 or 3) in frame F: Vector2 or Vector.
template <class F, class Scalar, int Dim>
using vector_t = typename detail::space<Dim>::template vector<F, Scalar>;

namespace detail {

/// Conversions between different frames or scalars never happen implicitly; the
/// converting constructors that call this exist only to say why.
template <class F, class OtherF, class Scalar, class OtherScalar>
constexpr void reject_conversion() {
  static_assert(frames_must_match<F, OtherF>::value);
  static_assert(scalars_must_match<Scalar, OtherScalar>::value);
}

/// The coordinates themselves, without a frame: one class per scalar type and dimension,
/// shared by the points and vectors of every frame, so that each frame adds only what
/// names it (a program with many frames compiles these accessors once). It is the one base
/// that holds data; the operations of a kind (VectorOps, PointOps) are empty bases beside it,
/// so that constructing or copying a point of a new frame is one function of that frame and
/// not one per layer (g++ -O2 spends a few million instructions on each).
template <class Scalar, int Dim>
class CoordinateStorage {
 public:
  using scalar_type = Scalar;
  using eigen_type = Eigen::Matrix<Scalar, Dim, 1>;
  static constexpr int dimension = Dim;

  const eigen_type& eigen() const noexcept { return c_; }
  Scalar x() const { return c_.x(); }
  Scalar y() const { return c_.y(); }
  template <int D = Dim, std::enable_if_t<D == 3, int> = 0>
  Scalar z() const {
    return c_.z();
  }
  Scalar operator[](Eigen::Index i) const { return c_[i]; }

 protected:
  explicit CoordinateStorage(const eigen_type& c) noexcept : c_(c) {}
  /// The coordinates from Dim scalars; another count stops with the static_assert.
  template <class... Values>
  static eigen_type from_values(Values... values) {
    static_assert(sizeof...(Values) == Dim,
                  "rtf: a point or vector in the plane has two coordinates (x, y), in space three (x, y, z)");
    if constexpr (sizeof...(Values) == Dim) {
      return eigen_type(values...);
    } else {
      return eigen_type::Zero();
    }
  }

  eigen_type c_;

 private:
  template <template <class, class> class, class, class, int>
  friend class OperationsBase;
};

/// The empty base of the operations of a kind (VectorOps, PointOps): their way to the
/// coordinates of the point or vector `Self<F, Scalar>` they are a base of.
template <template <class, class> class Self, class F, class Scalar, int Dim>
class OperationsBase {
 protected:
  using eigen_type = Eigen::Matrix<Scalar, Dim, 1>;

  Self<F, Scalar>& self() { return static_cast<Self<F, Scalar>&>(*this); }
  const eigen_type& coordinates() const { return static_cast<const Self<F, Scalar>&>(*this).c_; }
  eigen_type& coordinates() { return self().c_; }
};

/// What vectors of any dimension have in common: a vector space with a dot product.
/// `Self` is the public class template (Vector or Vector2), so results keep their type.
template <template <class, class> class Self, class F, class Scalar, int Dim>
class VectorOps : public OperationsBase<Self, F, Scalar, Dim> {
  using Base = OperationsBase<Self, F, Scalar, Dim>;
  using Base::coordinates;
  using Base::self;
  using typename Base::eigen_type;

 public:
  /// A direction: rigid and affine maps rotate (and scale) it, but do not translate it.
  static constexpr bool is_position = false;

  static Self<F, Scalar> zero() { return Self<F, Scalar>(); }
  /// The unit vectors along F's axes.
  static Self<F, Scalar> unit_x() { return Self<F, Scalar>(eigen_type::UnitX()); }
  static Self<F, Scalar> unit_y() { return Self<F, Scalar>(eigen_type::UnitY()); }
  template <int D = Dim, std::enable_if_t<D == 3, int> = 0>
  static Self<F, Scalar> unit_z() {
    return Self<F, Scalar>(eigen_type::UnitZ());
  }

  Scalar norm() const { return coordinates().norm(); }
  Scalar squared_norm() const { return coordinates().squaredNorm(); }
  /// The unit vector along this one; a zero vector gives NaN coordinates (Eigen's rule
  /// would return zero, which is a silent wrong direction).
  Self<F, Scalar> normalized() const { return Self<F, Scalar>(eigen_type(coordinates() / coordinates().norm())); }
  Scalar dot(const Self<F, Scalar>& other) const { return coordinates().dot(other.eigen()); }

  Self<F, Scalar> operator-() const { return Self<F, Scalar>(eigen_type(-coordinates())); }
  Self<F, Scalar>& operator+=(const Self<F, Scalar>& other) { return add(other.eigen()); }
  Self<F, Scalar>& operator-=(const Self<F, Scalar>& other) { return add(-other.eigen()); }
  Self<F, Scalar>& operator*=(Scalar s) {
    coordinates() *= s;
    return self();
  }
  Self<F, Scalar>& operator/=(Scalar s) {
    coordinates() /= s;
    return self();
  }

 private:
  template <class Derived>
  Self<F, Scalar>& add(const Eigen::MatrixBase<Derived>& d) {
    coordinates() += d;
    return self();
  }
};

/// What positions of any dimension have in common: moved by vectors, never added.
/// `Self` is the public class template (Point or Point2).
template <template <class, class> class Self, class F, class Scalar, int Dim>
class PointOps : public OperationsBase<Self, F, Scalar, Dim> {
  using Base = OperationsBase<Self, F, Scalar, Dim>;
  using Base::coordinates;
  using Base::self;
  using vector_type = typename space<Dim>::template vector<F, Scalar>;

 public:
  /// A position: rigid and affine maps translate it.
  static constexpr bool is_position = true;
  /// The origin of F.
  static Self<F, Scalar> origin() { return Self<F, Scalar>(); }
  /// The displacement from the origin of F to this point.
  vector_type vector() const { return vector_type(coordinates()); }
  Self<F, Scalar>& operator+=(const vector_type& v) {
    coordinates() += v.eigen();
    return self();
  }
  Self<F, Scalar>& operator-=(const vector_type& v) {
    coordinates() -= v.eigen();
    return self();
  }
};

/// Points (Point, Point2) are positions; the other coordinate classes are free vectors.
template <template <class, class> class Self>
inline constexpr bool is_position_kind = false;
template <>
inline constexpr bool is_position_kind<Point> = true;
template <>
inline constexpr bool is_position_kind<Point2> = true;

/// The operations of the kind of Self: PointOps for positions, VectorOps for free vectors.
template <template <class, class> class Self, class F, class Scalar, int Dim>
using operations_of =
    std::conditional_t<is_position_kind<Self>, PointOps<Self, F, Scalar, Dim>, VectorOps<Self, F, Scalar, Dim>>;

/// A point or vector of frame F: the operations of its kind, the frame, and the
/// constructors, which the four public classes inherit. `Self` is the public class template
/// (Vector, Point, Vector2, Point2), so results keep their type.
template <template <class, class> class Self, class F, class Scalar, int Dim>
class Coordinates : public CoordinateStorage<Scalar, Dim>, public operations_of<Self, F, Scalar, Dim> {
  using Base = CoordinateStorage<Scalar, Dim>;

 public:
  using frame = F;
  using typename Base::eigen_type;
  /// Rigid and affine maps act on points and vectors.
  static constexpr unsigned acted_on_by = families(product_family::rigid, product_family::affine);

  /// Zero: the origin of F, or the zero vector.
  Coordinates() : Base(eigen_type::Zero()) {}
  /// From the coordinates one by one: (x, y) in the plane, (x, y, z) in space. (Both are
  /// declared in both dimensions, which is cheaper to compile than choosing; the wrong one
  /// stops with from_values' static_assert.)
  Coordinates(Scalar x, Scalar y) : Base(Base::from_values(x, y)) {}
  Coordinates(Scalar x, Scalar y, Scalar z) : Base(Base::from_values(x, y, z)) {}
  /// From Eigen coordinates, which the caller asserts are expressed in F.
  explicit Coordinates(const eigen_type& c) noexcept : Base(c) {}
  template <class Derived>
  explicit Coordinates(const Eigen::MatrixBase<Derived>& c) : Base(eigen_type(c)) {
    static_assert(Derived::SizeAtCompileTime == Dim, "rtf: wrong number of coordinates for this dimension");
  }
  /// Coordinates of other frames or scalars never convert implicitly; this overload exists
  /// only to say why (use relabel<>() or cast<>()).
  template <class OtherF, class OtherScalar>
  Coordinates(const Self<OtherF, OtherScalar>&) : Base(eigen_type::Zero()) {
    reject_conversion<F, OtherF, Scalar, OtherScalar>();
  }

  /// The same coordinates tagged with another frame: the explicit, greppable way to say so.
  template <class NewF>
  Self<NewF, Scalar> relabel() const {
    return Self<NewF, Scalar>(this->c_);
  }
  /// The same coordinates in another scalar type.
  template <class NewScalar>
  Self<F, NewScalar> cast() const {
    return Self<F, NewScalar>(Eigen::Matrix<NewScalar, Dim, 1>(this->c_.template cast<NewScalar>()));
  }
  /// True if every coordinate differs by at most `tolerance * max(1, |coordinates|)`
  /// (coordinates carry the units of the scene, as Transform::is_approx's translations).
  bool is_approx(const Self<F, Scalar>& other, Scalar tolerance = default_tolerance<Scalar>()) const {
    using std::max;
    const Scalar scale = max(Scalar(1), max(this->c_.cwiseAbs().maxCoeff(), other.eigen().cwiseAbs().maxCoeff()));
    return (this->c_ - other.eigen()).cwiseAbs().maxCoeff() <= tolerance * scale;
  }
};

template <class T>
inline constexpr bool always_false = false;

}  // namespace detail

/// A free vector (a direction or displacement) with coordinates in frame F. Translation
/// does not act on it: `Transform<A, F> * Vector<F>` only rotates it. Default: zero.
template <class F, class Scalar>
class Vector : public detail::Coordinates<Vector, F, Scalar, 3> {
  using Base = detail::Coordinates<Vector, F, Scalar, 3>;

 public:
  using typename Base::eigen_type;
  static constexpr std::string_view kind_name = "Vector";

  using Base::Base;

  Vector cross(const Vector& other) const { return Vector(eigen_type(this->c_.cross(other.eigen()))); }
};

/// A position with coordinates in frame F: moved by translations, unlike Vector.
/// Point - Point is a Vector, Point + Vector is a Point, Point + Point does not compile.
/// Default: the origin of F.
template <class F, class Scalar>
class Point : public detail::Coordinates<Point, F, Scalar, 3> {
  using Base = detail::Coordinates<Point, F, Scalar, 3>;

 public:
  static constexpr std::string_view kind_name = "Point";

  using Base::Base;
};

/// A free vector in the plane of frame F (the 2-D counterpart of Vector).
template <class F, class Scalar>
class Vector2 : public detail::Coordinates<Vector2, F, Scalar, 2> {
  using Base = detail::Coordinates<Vector2, F, Scalar, 2>;

 public:
  using typename Base::eigen_type;
  static constexpr std::string_view kind_name = "Vector2";

  using Base::Base;

  /// The z component of the 3-D cross product, x1 y2 - y1 x2: positive when `other` is
  /// counter-clockwise from this vector.
  Scalar cross(const Vector2& other) const { return this->c_.x() * other.y() - this->c_.y() * other.x(); }
  /// This vector turned by +90 degrees, (-y, x).
  Vector2 perpendicular() const { return Vector2(-this->c_.y(), this->c_.x()); }
};

/// A position in the plane of frame F (the 2-D counterpart of Point).
template <class F, class Scalar>
class Point2 : public detail::Coordinates<Point2, F, Scalar, 2> {
  using Base = detail::Coordinates<Point2, F, Scalar, 2>;

 public:
  static constexpr std::string_view kind_name = "Point2";

  using Base::Base;
};

/// A batch of N points in frame F, stored as the columns of a 3xN Eigen matrix (x, y, z
/// interleaved in memory). Transforms apply to the whole batch at once.
template <class F, class Scalar = double>
class Points {
 public:
  using scalar_type = Scalar;
  using frame = F;
  using eigen_type = Eigen::Matrix<Scalar, 3, Eigen::Dynamic>;
  static constexpr int dimension = 3;
  /// Rotations and rigid transforms act on a batch at once.
  static constexpr unsigned acted_on_by = detail::families(detail::product_family::rigid);

  Points() = default;
  /// n points, all at the origin of F.
  explicit Points(std::size_t n) : p_(eigen_type::Zero(3, static_cast<Eigen::Index>(n))) {}
  /// From a 3xN Eigen matrix whose columns are coordinates in F.
  template <class Derived>
  explicit Points(const Eigen::MatrixBase<Derived>& p) : p_(p) {}
  /// The points of a vector, in its order.
  explicit Points(const std::vector<Point<F, Scalar>>& points) : p_(3, static_cast<Eigen::Index>(points.size())) {
    for (std::size_t i = 0; i < points.size(); ++i) p_.col(static_cast<Eigen::Index>(i)) = points[i].eigen();
  }
  explicit Points(eigen_type&& p) noexcept : p_(std::move(p)) {}
  template <class OtherF, class OtherScalar>
  Points(const Points<OtherF, OtherScalar>&) {
    detail::reject_conversion<F, OtherF, Scalar, OtherScalar>();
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
  Points<NewF, Scalar> relabel() const {
    return Points<NewF, Scalar>(p_);
  }
  /// The same points in another scalar type.
  template <class NewScalar>
  Points<F, NewScalar> cast() const {
    return Points<F, NewScalar>(typename Points<F, NewScalar>::eigen_type(p_.template cast<NewScalar>()));
  }
  /// True if both have the same size and every coordinate differs by at most
  /// `tolerance * max(1, |coordinates|)`, as Point::is_approx.
  bool is_approx(const Points& other, Scalar tolerance = default_tolerance<Scalar>()) const {
    using std::max;
    if (other.size() != size()) return false;
    if (empty()) return true;
    const Scalar scale = max(Scalar(1), max(p_.cwiseAbs().maxCoeff(), other.p_.cwiseAbs().maxCoeff()));
    return (p_ - other.p_).cwiseAbs().maxCoeff() <= tolerance * scale;
  }

 private:
  eigen_type p_;
};

// Affine arithmetic of points and vectors, in any dimension: frames, scalars and
// dimensions must match, else a static_assert says which.

namespace detail {
template <class F1, class F2, class S1, class S2, int D1, int D2>
constexpr bool operands_match() {
  return dimensions_must_match<D1, D2>::value && frames_must_match<F1, F2>::value && scalars_must_match<S1, S2>::value;
}

/// The coordinates of a point or vector reached through its kind's operations (an empty base
/// beside the storage).
template <template <class, class> class Self, class F, class S, int D>
const Eigen::Matrix<S, D, 1>& coordinates_of(const OperationsBase<Self, F, S, D>& x) noexcept {
  return static_cast<const Self<F, S>&>(x).eigen();
}

/// T in a context that does not deduce it.
template <class T>
struct nondeduced {
  using type = T;
};
}  // namespace detail

template <template <class, class> class V1, template <class, class> class V2, class F1, class F2, class S1, class S2,
          int D1, int D2>
V1<F1, S1> operator+(const detail::VectorOps<V1, F1, S1, D1>& a, const detail::VectorOps<V2, F2, S2, D2>& b) {
  if constexpr (detail::operands_match<F1, F2, S1, S2, D1, D2>()) {
    return V1<F1, S1>(typename V1<F1, S1>::eigen_type(detail::coordinates_of(a) + detail::coordinates_of(b)));
  } else {
    return {};
  }
}
template <template <class, class> class V1, template <class, class> class V2, class F1, class F2, class S1, class S2,
          int D1, int D2>
V1<F1, S1> operator-(const detail::VectorOps<V1, F1, S1, D1>& a, const detail::VectorOps<V2, F2, S2, D2>& b) {
  if constexpr (detail::operands_match<F1, F2, S1, S2, D1, D2>()) {
    return V1<F1, S1>(typename V1<F1, S1>::eigen_type(detail::coordinates_of(a) - detail::coordinates_of(b)));
  } else {
    return {};
  }
}
// The scalar argument is not deduced, so `2 * v` works for a Vector<F, double>.
template <template <class, class> class V, class F, class S, int D>
V<F, S> operator*(const detail::VectorOps<V, F, S, D>& v, typename detail::nondeduced<S>::type s) {
  return V<F, S>(typename V<F, S>::eigen_type(detail::coordinates_of(v) * s));
}
template <template <class, class> class V, class F, class S, int D>
V<F, S> operator*(typename detail::nondeduced<S>::type s, const detail::VectorOps<V, F, S, D>& v) {
  return V<F, S>(typename V<F, S>::eigen_type(s * detail::coordinates_of(v)));
}
template <template <class, class> class V, class F, class S, int D>
V<F, S> operator/(const detail::VectorOps<V, F, S, D>& v, typename detail::nondeduced<S>::type s) {
  return V<F, S>(typename V<F, S>::eigen_type(detail::coordinates_of(v) / s));
}

/// Point - Point -> Vector (same dimension, frame and scalar).
template <template <class, class> class P1, template <class, class> class P2, class F1, class F2, class S1, class S2,
          int D1, int D2>
vector_t<F1, S1, D1> operator-(const detail::PointOps<P1, F1, S1, D1>& a, const detail::PointOps<P2, F2, S2, D2>& b) {
  if constexpr (detail::operands_match<F1, F2, S1, S2, D1, D2>()) {
    return vector_t<F1, S1, D1>(Eigen::Matrix<S1, D1, 1>(detail::coordinates_of(a) - detail::coordinates_of(b)));
  } else {
    return {};
  }
}
/// Point + Vector -> Point.
template <template <class, class> class P, template <class, class> class V, class F1, class F2, class S1, class S2,
          int D1, int D2>
P<F1, S1> operator+(const detail::PointOps<P, F1, S1, D1>& p, const detail::VectorOps<V, F2, S2, D2>& v) {
  if constexpr (detail::operands_match<F1, F2, S1, S2, D1, D2>()) {
    return P<F1, S1>(typename P<F1, S1>::eigen_type(detail::coordinates_of(p) + detail::coordinates_of(v)));
  } else {
    return {};
  }
}
/// Vector + Point -> Point.
template <template <class, class> class P, template <class, class> class V, class F1, class F2, class S1, class S2,
          int D1, int D2>
P<F1, S1> operator+(const detail::VectorOps<V, F2, S2, D2>& v, const detail::PointOps<P, F1, S1, D1>& p) {
  return p + v;
}
/// Point - Vector -> Point.
template <template <class, class> class P, template <class, class> class V, class F1, class F2, class S1, class S2,
          int D1, int D2>
P<F1, S1> operator-(const detail::PointOps<P, F1, S1, D1>& p, const detail::VectorOps<V, F2, S2, D2>& v) {
  if constexpr (detail::operands_match<F1, F2, S1, S2, D1, D2>()) {
    return P<F1, S1>(typename P<F1, S1>::eigen_type(detail::coordinates_of(p) - detail::coordinates_of(v)));
  } else {
    return {};
  }
}

/// Adding two positions has no meaning (it depends on the origin); this overload exists
/// only to say so.
template <template <class, class> class P1, template <class, class> class P2, class F1, class F2, class S1, class S2,
          int D1, int D2>
P1<F1, S1> operator+(const detail::PointOps<P1, F1, S1, D1>&, const detail::PointOps<P2, F2, S2, D2>&) {
  static_assert(detail::always_false<F1>,
                "rtf: point + point is undefined: positions do not add. Use point + vector "
                "-> point, point - point -> vector, or add p.vector() explicitly");
  return {};
}

/// Exact equality of the coordinates (use is_approx for computed values).
template <template <class, class> class Self, class F, class S, int D>
bool operator==(const detail::Coordinates<Self, F, S, D>& a, const detail::Coordinates<Self, F, S, D>& b) {
  return a.eigen() == b.eigen();
}
template <template <class, class> class Self, class F, class S, int D>
bool operator!=(const detail::Coordinates<Self, F, S, D>& a, const detail::Coordinates<Self, F, S, D>& b) {
  return !(a == b);
}

/// Prints e.g. "Point<Camera>(1, 2, 3)".
template <template <class, class> class Self, class F, class S, int D>
std::ostream& operator<<(std::ostream& os, const detail::Coordinates<Self, F, S, D>& c) {
  os << Self<F, S>::kind_name << "<" << frame_name<F>() << ">(";
  for (int i = 0; i < D; ++i) os << (i > 0 ? ", " : "") << c.eigen()[i];
  return os << ")";
}
/// Exact equality of size and coordinates.
template <class F, class S>
bool operator==(const Points<F, S>& a, const Points<F, S>& b) {
  return a.size() == b.size() && a.eigen() == b.eigen();
}
template <class F, class S>
bool operator!=(const Points<F, S>& a, const Points<F, S>& b) {
  return !(a == b);
}
/// Prints e.g. "Points<Body>[2]((1, 2, 3), (4, 5, 6))": the count, then every point.
template <class F, class S>
std::ostream& operator<<(std::ostream& os, const Points<F, S>& p) {
  os << "Points<" << frame_name<F>() << ">[" << p.size() << "](";
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto c = p.eigen().col(static_cast<Eigen::Index>(i));
    os << (i > 0 ? ", (" : "(") << c(0) << ", " << c(1) << ", " << c(2) << ")";
  }
  return os << ")";
}

}  // namespace rtf
