// rtf/detail/invertible.hpp: the singularity check of the general maps' inverses (Affine,
// Projective), relative to the matrix's scale.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>

#include <cmath>
#include <limits>
#include <optional>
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

/// m^-1, or rtf::InvalidArgument naming `function` and the determinant.
template <class Scalar, int N>
Eigen::Matrix<Scalar, N, N> inverse_or_fail(const Eigen::Matrix<Scalar, N, N>& m, const char* function) {
  const std::string defect = invertibility_defect(m);
  if (!defect.empty()) fail(std::string(function) + ": " + defect);
  return m.inverse();
}
/// m^-1, or std::nullopt for a singular m.
template <class Scalar, int N>
std::optional<Eigen::Matrix<Scalar, N, N>> inverse_if_regular(const Eigen::Matrix<Scalar, N, N>& m) {
  if (!invertibility_defect(m).empty()) return std::nullopt;
  return Eigen::Matrix<Scalar, N, N>(m.inverse());
}

}  // namespace rtf::detail
