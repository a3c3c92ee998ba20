// rtf/detail/space.hpp: the declarations of rtf's value types and the map from a dimension (2,
// the plane; 3, space) to its point, vector, rotation and transform templates.
#pragma once

#include <type_traits>

namespace rtf {

template <class F, class Scalar = double>
class Vector;
template <class F, class Scalar = double>
class Point;
template <class F, class Scalar = double>
class Vector2;
template <class F, class Scalar = double>
class Point2;
template <class To, class From, class Scalar = double>
class Rotation;
template <class To, class From, class Scalar = double>
class Rotation2;
template <class To, class From, class Scalar = double>
class Transform;
template <class To, class From, class Scalar = double>
class Transform2;

namespace detail {

/// The value types of one dimension, so that code written once for SO(n) and SE(n) names
/// the right class template (as Eigen's Transform<Scalar, Dim, Mode> is one template).
template <int Dim>
struct space {
  static_assert(Dim == 2 || Dim == 3, "rtf: the value types are of the plane (2) or of space (3)");
  template <class F, class S>
  using point = std::conditional_t<Dim == 2, Point2<F, S>, Point<F, S>>;
  template <class F, class S>
  using vector = std::conditional_t<Dim == 2, Vector2<F, S>, Vector<F, S>>;
  template <class To, class From, class S>
  using rotation = std::conditional_t<Dim == 2, Rotation2<To, From, S>, Rotation<To, From, S>>;
  template <class To, class From, class S>
  using transform = std::conditional_t<Dim == 2, Transform2<To, From, S>, Transform<To, From, S>>;
};

}  // namespace detail
}  // namespace rtf
