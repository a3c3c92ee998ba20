// rtf/detail/rotation_check.hpp: what is wrong with a candidate rotation matrix (SO(2) or
// SO(3)), if anything.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>

#include <cmath>
#include <sstream>
#include <string>

namespace rtf::detail {

/// Empty if M is in SO(n) within `tolerance`, otherwise a sentence naming the first
/// defect found and its size: a non-finite entry, max |M^T M - I| (orthonormality) or
/// |det M - 1| (a determinant near -1 is reported as a reflection).
template <class Derived>
std::string rotation_matrix_defect(const Eigen::MatrixBase<Derived>& m, typename Derived::Scalar tolerance) {
  using Scalar = typename Derived::Scalar;
  using std::abs;
  std::ostringstream why;
  if (!m.allFinite()) {
    why << "matrix has a NaN or Inf entry:\n" << m;
    return why.str();
  }
  constexpr int n = Derived::RowsAtCompileTime;
  static_assert(n == Derived::ColsAtCompileTime, "rtf: a rotation matrix is square");
  const Eigen::Matrix<Scalar, n, n> gram = m.transpose() * m;
  const Scalar orthonormality = (gram - Eigen::Matrix<Scalar, n, n>::Identity()).cwiseAbs().maxCoeff();
  const Scalar det = m.determinant();
  if (det < Scalar(0)) {
    why << "matrix is a reflection: det = " << det << ", a rotation has det = +1";
    return why.str();
  }
  if (!(orthonormality <= tolerance)) {
    why << "matrix is not orthonormal: max |M^T M - I| = " << orthonormality << " exceeds the tolerance " << tolerance
        << " (Rotation::nearest projects onto SO(3))";
    return why.str();
  }
  if (!(abs(det - Scalar(1)) <= tolerance)) {
    why << "matrix determinant is " << det << ", |det - 1| = " << abs(det - Scalar(1)) << " exceeds the tolerance "
        << tolerance;
    return why.str();
  }
  return {};
}

}  // namespace rtf::detail
