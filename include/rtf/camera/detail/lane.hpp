// rtf/camera/detail/lane.hpp: the arithmetic of one lane, a * b + c rounded the way every path
// of the projection kernel rounds it, so that a formula written once against a lane interface
// (set1, mul, madd, add) gives the same bits for one point and for a vector of points.
#pragma once

#include <cmath>
#include <type_traits>

// a * b + c rounded once, in every path of the kernel (the scalar one with std::fma), when
// the baseline has fused multiply-add; otherwise rounded twice, again in every path.
#if defined(__FMA__) || defined(__ARM_FEATURE_FMA)
#define RTF_SIMD_FMA 1
#endif

namespace rtf::detail {
namespace simd {

/// a * b + c for one scalar, rounded once exactly where the vector paths fuse it.
template <class Scalar>
inline Scalar madd(Scalar a, Scalar b, Scalar c) noexcept {
#if defined(RTF_SIMD_FMA)
  if constexpr (std::is_floating_point_v<Scalar>) return std::fma(a, b, c);
#endif
  return a * b + c;
}

}  // namespace simd

/// One point as a lane: the interface of the kernel's vectors (rtf/camera/detail/simd.hpp)
/// for a single scalar (float, double, or an autodiff type), which the single-point calls
/// evaluate shared formulas with.
template <class Scalar>
struct ScalarLane {
  using type = Scalar;
  using mask = bool;
  /// A constant: a small integer (exact in every scalar type), or a Scalar.
  static Scalar set1(int a) { return Scalar(a); }
  static Scalar set1(const Scalar& a) { return a; }
  static Scalar mul(Scalar a, Scalar b) { return a * b; }
  static Scalar madd(Scalar a, Scalar b, Scalar c) { return simd::madd(a, b, c); }
  static Scalar add(Scalar a, Scalar b) { return a + b; }
  static Scalar div(Scalar a, Scalar b) { return a / b; }
  static Scalar sqrt(Scalar a) {
    using std::sqrt;
    return sqrt(a);
  }
  static bool less(const Scalar& a, const Scalar& b) { return a < b; }
  static Scalar select(bool m, Scalar a, Scalar b) { return m ? a : b; }
};

}  // namespace rtf::detail
