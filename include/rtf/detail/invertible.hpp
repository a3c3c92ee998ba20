// rtf/detail/invertible.hpp: the singularity check of the general maps' inverses (Affine,
// Projective), relative to the matrix's scale.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>

#include <cmath>
#include <limits>
#include <sstream>

#include "rtf/error.hpp"

namespace rtf::detail {

/// Throws if the square matrix m is singular: |det m| <= 16 eps max|m|^n (relative to its
/// scale, so a uniformly tiny but regular matrix still inverts).
template <class Derived>
void check_invertible(const Eigen::MatrixBase<Derived>& m, const char* function) {
  using Scalar = typename Derived::Scalar;
  using std::abs;
  using std::pow;
  constexpr int n = Derived::RowsAtCompileTime;
  const Scalar scale = m.cwiseAbs().maxCoeff();
  const Scalar det = m.determinant();
  if (!(abs(det) > Scalar(16) * std::numeric_limits<Scalar>::epsilon() * pow(scale, Scalar(n)))) {
    std::ostringstream why;
    why << function << ": the matrix is singular (det = " << det << ") and has no inverse";
    throw InvalidArgument(why.str());
  }
}

}  // namespace rtf::detail
