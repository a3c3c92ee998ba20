// rtf/camera/detail/project_point.hpp: the reference projection of one point by the rows of
// P = K [R | t], which every path of the batched kernel reproduces bit for bit, and the scalar
// operations it is written with.
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <cstring>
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

/// The NaN the kernel writes for a point without a pixel: all bits set (what a vector
/// compare mask is, so the vector paths write it with one OR).
template <class Scalar>
inline Scalar all_bits_set() noexcept {
  using Bits = std::conditional_t<sizeof(Scalar) == 8, std::uint64_t, std::uint32_t>;
  static_assert(sizeof(Bits) == sizeof(Scalar));
  const Bits ones = ~Bits{0};
  Scalar nan;
  std::memcpy(&nan, &ones, sizeof nan);
  return nan;
}

}  // namespace simd

/// The three rows of P = K [R | t], read once per call.
template <class Scalar>
struct ProjectionRows {
  Scalar p[12];
};

/// The rows of a 3x4 projection matrix, row-major.
template <class Derived>
ProjectionRows<typename Derived::Scalar> projection_rows(const Eigen::MatrixBase<Derived>& p) {
  static_assert(Derived::RowsAtCompileTime == 3 && Derived::ColsAtCompileTime == 4, "rtf: P must be 3x4");
  ProjectionRows<typename Derived::Scalar> rows{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) rows.p[4 * r + c] = p(r, c);
  return rows;
}

/// The reference for one point: a = P0 . X, b = P1 . X, w = P2 . X (as
/// ((p0 x + p3) + p1 y) + p2 z), one reciprocal of w, u = a / w and v = b / w by two
/// products. The pixel exists when 0 < w and u, v are finite, tested in one comparison:
/// v * 0 + u * 0 (one product and one multiply-add, both exact) is +-0 for finite u, v and
/// NaN otherwise, and "(that) < w" is false for NaN, for w <= 0 (behind the camera or on
/// its plane) and for a NaN w. Where it does not exist both coordinates are NaN (all bits
/// set). Returns whether it exists. Needs IEEE arithmetic: -ffast-math folds u * 0 to 0.
template <class Scalar>
inline bool project_point(const ProjectionRows<Scalar>& m, Scalar x, Scalar y, Scalar z, Scalar& u,
                          Scalar& v) noexcept {
  const Scalar a = simd::madd(m.p[2], z, simd::madd(m.p[1], y, simd::madd(m.p[0], x, m.p[3])));
  const Scalar b = simd::madd(m.p[6], z, simd::madd(m.p[5], y, simd::madd(m.p[4], x, m.p[7])));
  const Scalar w = simd::madd(m.p[10], z, simd::madd(m.p[9], y, simd::madd(m.p[8], x, m.p[11])));
  const Scalar inv_w = Scalar(1) / w;
  const Scalar pu = a * inv_w;
  const Scalar pv = b * inv_w;
  const bool ok = simd::madd(pv, Scalar(0), pu * Scalar(0)) < w;
  u = ok ? pu : simd::all_bits_set<Scalar>();
  v = ok ? pv : simd::all_bits_set<Scalar>();
  return ok;
}

}  // namespace rtf::detail
