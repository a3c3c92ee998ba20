// rtf/detail/invertible.hpp: the singularity check of the general maps' inverses (Affine,
// Projective), independent of the matrix's scale.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>

#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <utility>

#include "rtf/detail/scale.hpp"
#include "rtf/error.hpp"

namespace rtf::detail {

/// m^-1, or why there is none: a NaN or Inf entry; singular, when |det m| <= 16 eps max|m|^n,
/// evaluated on m scaled to unit size (unit_scale, exact), so that s m inverts for every s that
/// m inverts for (det(1e100 I) overflows, det(1e-100 I) underflows; neither is singular); or an
/// inverse beyond the scalar's range (the inverse of 1e-320 I). Computed as (m / s)^-1 / s.
template <class Scalar, int N>
std::pair<Eigen::Matrix<Scalar, N, N>, std::string> inverse_and_defect(const Eigen::Matrix<Scalar, N, N>& m) {
  using std::abs;
  using std::pow;
  if (!m.allFinite()) return {{}, "the matrix has a NaN or Inf entry"};
  const Scalar s = unit_scale(m);
  const Eigen::Matrix<Scalar, N, N> unit = m / s;
  const Scalar det = unit.determinant();
  const Scalar scale = unit.cwiseAbs().maxCoeff();
  if (!(abs(det) > Scalar(16) * std::numeric_limits<Scalar>::epsilon() * pow(scale, Scalar(N)))) {
    std::ostringstream why;
    why << "the matrix is singular (det = " << det << " at unit scale) and has no inverse";
    return {{}, why.str()};
  }
  Eigen::Matrix<Scalar, N, N> inverse = unit.inverse() / s;
  if (!inverse.allFinite()) return {{}, "the inverse overflows: the matrix is too small to invert in this scalar type"};
  return {inverse, {}};
}

/// m^-1, or rtf::InvalidArgument naming `function` and the defect.
template <class Scalar, int N>
Eigen::Matrix<Scalar, N, N> inverse_or_fail(const Eigen::Matrix<Scalar, N, N>& m, const char* function) {
  auto [inverse, defect] = inverse_and_defect(m);
  if (!defect.empty()) fail(std::string(function) + ": " + defect);
  return inverse;
}
/// m^-1, or std::nullopt where inverse_or_fail throws.
template <class Scalar, int N>
std::optional<Eigen::Matrix<Scalar, N, N>> inverse_if_regular(const Eigen::Matrix<Scalar, N, N>& m) {
  auto [inverse, defect] = inverse_and_defect(m);
  if (!defect.empty()) return std::nullopt;
  return inverse;
}

}  // namespace rtf::detail
