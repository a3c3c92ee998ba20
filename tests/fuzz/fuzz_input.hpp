// tests/fuzz/fuzz_input.hpp: what the harnesses share: the fuzzer's bytes read as doubles
// (every bit pattern, so NaN, Inf, subnormals and the ends of the range come up), and the
// report of a property that does not hold, which aborts so that libFuzzer keeps the input.
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace rtf_fuzz {

/// Consumes the fuzzer's input front to back; past its end every read gives zero.
class Input {
 public:
  Input(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  double real() {
    double x = 0;
    take(&x, sizeof x);
    return x;
  }
  /// A double in [-limit, limit]: the fuzzer's bits mapped onto the interval, for inputs that
  /// must be ordinary numbers (angles, coefficients of a lens).
  double bounded(double limit) {
    std::uint64_t bits = 0;
    take(&bits, sizeof bits);
    return limit * (2.0 * (double(bits >> 11) * 0x1.0p-53) - 1.0);
  }
  std::uint8_t byte() {
    std::uint8_t b = 0;
    take(&b, 1);
    return b;
  }
  template <int Rows, int Cols>
  Eigen::Matrix<double, Rows, Cols> matrix() {
    Eigen::Matrix<double, Rows, Cols> m;
    for (int i = 0; i < Rows * Cols; ++i) m.data()[i] = real();
    return m;
  }

 private:
  void take(void* out, std::size_t n) {
    const std::size_t available = offset_ < size_ ? size_ - offset_ : 0;
    const std::size_t copied = n < available ? n : available;
    if (copied > 0) std::memcpy(out, data_ + offset_, copied);
    offset_ += n;
  }
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t offset_ = 0;
};

/// Stops the run with a message when a property fails: libFuzzer saves the input as a crash.
inline void require(bool property, const char* what) {
  if (!property) {
    std::fprintf(stderr, "property violated: %s\n", what);
    std::abort();
  }
}

/// max |R R^T - I| of a 3x3 or 2x2 matrix.
template <class Derived>
double orthonormality(const Eigen::MatrixBase<Derived>& r) {
  using M = Eigen::Matrix<double, Derived::RowsAtCompileTime, Derived::RowsAtCompileTime>;
  return (r * r.transpose() - M::Identity()).cwiseAbs().maxCoeff();
}

}  // namespace rtf_fuzz
