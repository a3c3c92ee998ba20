// rtf/detail/literal.hpp: a constant in any scalar type rtf computes with, rounded once:
// float, double, and autodiff scalars (ceres::Jet<float, N>, ceres::Jet<double, N>) whose
// value type is float or double.
#pragma once

#include <type_traits>
#include <utility>

namespace rtf::detail {

/// The floating-point type behind a scalar: itself for float, double and long double; the
/// type of the value member `a` for an autodiff scalar that has one (ceres::Jet, forward-mode
/// duals); double otherwise.
template <class Scalar, class = void>
struct value_type_of {
  using type = double;
};
template <class Scalar>
struct value_type_of<Scalar, std::enable_if_t<std::is_floating_point_v<Scalar>>> {
  using type = Scalar;
};
template <class Scalar>
struct value_type_of<Scalar, std::enable_if_t<!std::is_floating_point_v<Scalar>,
                                              std::void_t<decltype(std::declval<const Scalar&>().a)>>> {
  using type = std::decay_t<decltype(std::declval<const Scalar&>().a)>;
};

/// The constant c in Scalar, rounded once to its value type: a Jet<float> threshold is the
/// float nearest to c, as a float's is (converting through double would round twice and
/// warn under -Wfloat-conversion).
template <class Scalar>
Scalar literal(long double c) {
  return Scalar(static_cast<typename value_type_of<Scalar>::type>(c));
}

}  // namespace rtf::detail
