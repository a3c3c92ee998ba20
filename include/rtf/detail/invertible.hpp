// rtf/detail/invertible.hpp: the singularity check of the general maps' inverses (Affine,
// Projective), relative to the matrix's scale.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "rtf/error.hpp"

namespace rtf::detail {

/// Empty if the square matrix m is invertible, else why not: singular when
/// |det m| <= 16 eps max|m|^n (relative to its scale, so a uniformly tiny but regular
/// matrix still inverts).
template <class Derived>
std::string invertibility_defect(const Eigen::MatrixBase<Derived>& m) {
  using Scalar = typename Derived::Scalar;
  using std::abs;
  using std::pow;
  constexpr int n = Derived::RowsAtCompileTime;
  const Scalar scale = m.cwiseAbs().maxCoeff();
  const Scalar det = m.determinant();
  if (abs(det) > Scalar(16) * std::numeric_limits<Scalar>::epsilon() * pow(scale, Scalar(n))) return {};
  std::ostringstream why;
  why << "the matrix is singular (det = " << det << ") and has no inverse";
  return why.str();
}

/// m^-1, or why there is none, naming `function`.
template <class Scalar, int N>
Verdict<Eigen::Matrix<Scalar, N, N>> checked_inverse(const Eigen::Matrix<Scalar, N, N>& m, const char* function) {
  const std::string defect = invertibility_defect(m);
  if (!defect.empty()) return invalid<Eigen::Matrix<Scalar, N, N>>(function, defect);
  return valid(Eigen::Matrix<Scalar, N, N>(m.inverse()));
}

}  // namespace rtf::detail
