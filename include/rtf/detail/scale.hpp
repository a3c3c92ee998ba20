// rtf/detail/scale.hpp: scaling an input to unit size before norms, decompositions and
// determinants, so that the answer for s * M is the answer for M wherever s * M is
// representable (squares of 1e200 overflow, of 1e-200 underflow; their ratios do not).
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <type_traits>

namespace rtf::detail {

/// A positive s with max |x_ij| / s in [1, 2): a power of two for float and double, so
/// that dividing by it is exact (LAPACK's dlascl makes the same choice); max |x_ij| itself
/// for other scalars (automatic-differentiation types). 1 for a zero x; NaN or Inf entries
/// give a non-finite s, which callers reject before scaling.
template <class Derived>
typename Derived::Scalar unit_scale(const Eigen::MatrixBase<Derived>& x) {
  using Scalar = typename Derived::Scalar;
  using std::isfinite;
  const Scalar largest = x.cwiseAbs().maxCoeff();
  if (!(largest > Scalar(0))) return Scalar(1);
  if constexpr (std::is_floating_point_v<Scalar>) {
    if (!isfinite(largest)) return largest;
    int exponent = 0;
    std::frexp(largest, &exponent);  // largest = f 2^exponent, f in [0.5, 1)
    // 2^(exponent - 1), which is representable even for DBL_MAX and the smallest subnormal.
    return std::ldexp(Scalar(1), exponent - 1);
  } else {
    return largest;
  }
}

/// x / unit_scale(x): the same direction, largest entry in magnitude in [1, 2).
template <class Derived>
typename Derived::PlainObject scaled_to_unit(const Eigen::MatrixBase<Derived>& x) {
  return typename Derived::PlainObject(x / unit_scale(x));
}

}  // namespace rtf::detail
