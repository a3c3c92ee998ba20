// tests/support/long_double.hpp: the long-double types and the skew matrix that the precision
// tests compute their references with, beyond what double can represent.
#pragma once

#include <Eigen/Core>

namespace rtf_test {

using LD = long double;
using Vec3L = Eigen::Matrix<LD, 3, 1>;
using Mat3L = Eigen::Matrix<LD, 3, 3>;

/// [w]x, the cross-product matrix of w.
inline Mat3L skew_ld(const Vec3L& w) {
  Mat3L m;
  m << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return m;
}

}  // namespace rtf_test
