// rtf/tolerance.hpp: the default tolerance of rtf's validity checks, scaled to the scalar.
#pragma once

#include <limits>

namespace rtf {

/// Default tolerance of the SO(3)/SE(3) checks (`from_matrix`, `is_approx`, ...):
/// 1000 machine epsilons, about 2.2e-13 for double and 1.2e-4 for float. A product of
/// a few hundred rotations computed in S stays well inside it; a matrix typed in with
/// six digits does not, and belongs to `Rotation::nearest`. Every check takes an
/// explicit tolerance argument to override it.
template <class Scalar>
Scalar default_tolerance() {
  return Scalar(1000) * std::numeric_limits<Scalar>::epsilon();
}

}  // namespace rtf
