// tests/support/matrix_exponential.hpp: the matrix exponential of unsupported/Eigen/MatrixFunctions
// (scaling and squaring with a Pade approximant; Higham 2005), the tests' independent
// reference for every closed-form exp.
#pragma once

#include <Eigen/Core>
#include <unsupported/Eigen/MatrixFunctions>

namespace rtf_test {

/// exp(m) for a square matrix of doubles of any fixed size, computed at dynamic size: Eigen
/// instantiates its exponential once per matrix type, and one instantiation per size cost
/// a test unit about 2 s of compile time each.
template <class Derived>
typename Derived::PlainObject expm(const Eigen::MatrixBase<Derived>& m) {
  const Eigen::MatrixXd dynamic = m;
  return typename Derived::PlainObject(Eigen::MatrixXd(dynamic.exp()));
}

}  // namespace rtf_test
