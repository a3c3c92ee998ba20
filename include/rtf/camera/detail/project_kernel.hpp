// rtf/camera/detail/project_kernel.hpp: the batched pinhole projection kernels behind
// Camera::project, for structure-of-arrays and interleaved buffers, in fixed-size tiles.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>

#include "rtf/camera/detail/simd.hpp"

#if defined(__GNUC__) || defined(__clang__) || defined(_MSC_VER)
#define RTF_RESTRICT __restrict
#else
#define RTF_RESTRICT
#endif

namespace rtf::detail {

/// Points per tile: a multiple of every SIMD width (2, 4, 8 doubles; 4, 8, 16 floats), so
/// that a full tile has a compile-time trip count the vectorizer needs no epilogue for
/// (g++ -O2's very-cheap cost model vectorizes only such loops).
inline constexpr std::size_t projection_tile = 16;

/// The three rows of P = K [R | t], read once per call.
template <class Scalar>
struct ProjectionRows {
  Scalar p[12];
};

/// Projects `count` points of one tile: a = P0 . X, b = P1 . X, w = P2 . X, one
/// reciprocal of w, and a select (not a branch) that writes NaN where the pixel does not
/// exist (w <= 0: behind the camera or on its plane; NaN or Inf anywhere), so the loop
/// stays vectorized. Returns the number of valid pixels. Inputs and outputs must not alias.
template <class Scalar, std::size_t Count>
inline std::size_t project_tile(const ProjectionRows<Scalar>& m, const Scalar* RTF_RESTRICT x,
                                const Scalar* RTF_RESTRICT y, const Scalar* RTF_RESTRICT z, Scalar* RTF_RESTRICT u,
                                Scalar* RTF_RESTRICT v, std::size_t count = Count) {
  const Scalar nan = std::numeric_limits<Scalar>::quiet_NaN();
  const Scalar largest = std::numeric_limits<Scalar>::max();
  // Coefficients in locals: the compiler cannot prove that m does not alias u or v, and
  // would reload it every iteration instead of vectorizing.
  const Scalar p0 = m.p[0], p1 = m.p[1], p2 = m.p[2], p3 = m.p[3];
  const Scalar p4 = m.p[4], p5 = m.p[5], p6 = m.p[6], p7 = m.p[7];
  const Scalar p8 = m.p[8], p9 = m.p[9], p10 = m.p[10], p11 = m.p[11];
  std::size_t valid = 0;
  const std::size_t n = Count != 0 ? Count : count;
  for (std::size_t i = 0; i < n; ++i) {
    const Scalar a = p0 * x[i] + p1 * y[i] + p2 * z[i] + p3;
    const Scalar b = p4 * x[i] + p5 * y[i] + p6 * z[i] + p7;
    const Scalar w = p8 * x[i] + p9 * y[i] + p10 * z[i] + p11;
    const Scalar inv_w = Scalar(1) / w;
    const Scalar pu = a * inv_w;
    const Scalar pv = b * inv_w;
    const bool ok = w > Scalar(0) && std::fabs(pu) <= largest && std::fabs(pv) <= largest;
    u[i] = ok ? pu : nan;
    v[i] = ok ? pv : nan;
    valid += ok ? 1u : 0u;
  }
  return valid;
}

/// The same tile with explicit vector instructions (SSE2 on every x86-64, AVX when
/// enabled), for compilers that would not vectorize the portable loop's select (g++ at
/// -O2 without -march keeps it scalar under -ftrapping-math). Same operations in the same
/// order: a = ((p0 x + p1 y) + p2 z) + p3, inv = 1 / w, u = a inv, NaN where invalid.
template <class Scalar>
inline std::size_t project_tile_simd(const ProjectionRows<Scalar>& m, const Scalar* RTF_RESTRICT x,
                                     const Scalar* RTF_RESTRICT y, const Scalar* RTF_RESTRICT z,
                                     Scalar* RTF_RESTRICT u, Scalar* RTF_RESTRICT v) {
  using V = simd::vec<Scalar>;
  using T = typename V::type;
  const T p0 = V::set1(m.p[0]), p1 = V::set1(m.p[1]), p2 = V::set1(m.p[2]), p3 = V::set1(m.p[3]);
  const T p4 = V::set1(m.p[4]), p5 = V::set1(m.p[5]), p6 = V::set1(m.p[6]), p7 = V::set1(m.p[7]);
  const T p8 = V::set1(m.p[8]), p9 = V::set1(m.p[9]), p10 = V::set1(m.p[10]), p11 = V::set1(m.p[11]);
  const T zero = V::set1(Scalar(0)), one = V::set1(Scalar(1));
  const T nan = V::set1(std::numeric_limits<Scalar>::quiet_NaN());
  const T largest = V::set1(std::numeric_limits<Scalar>::max());
  const T sign = V::set1(Scalar(-0.0));
  std::size_t valid = 0;
  for (std::size_t i = 0; i < projection_tile; i += V::width) {
    const T xi = V::load(x + i), yi = V::load(y + i), zi = V::load(z + i);
    const T a = V::add(V::add(V::add(V::mul(p0, xi), V::mul(p1, yi)), V::mul(p2, zi)), p3);
    const T b = V::add(V::add(V::add(V::mul(p4, xi), V::mul(p5, yi)), V::mul(p6, zi)), p7);
    const T w = V::add(V::add(V::add(V::mul(p8, xi), V::mul(p9, yi)), V::mul(p10, zi)), p11);
    const T inv_w = V::div(one, w);
    const T pu = V::mul(a, inv_w), pv = V::mul(b, inv_w);
    const T ok = V::bit_and(V::bit_and(V::greater(w, zero), V::less_equal(V::and_not(sign, pu), largest)),
                            V::less_equal(V::and_not(sign, pv), largest));
    V::store(u + i, V::bit_or(V::bit_and(ok, pu), V::and_not(ok, nan)));
    V::store(v + i, V::bit_or(V::bit_and(ok, pv), V::and_not(ok, nan)));
    valid += simd::popcount8(V::mask(ok));
  }
  return valid;
}

/// One full tile: the explicit vector path where there is one, else the portable loop.
template <class Scalar>
inline std::size_t project_full_tile(const ProjectionRows<Scalar>& m, const Scalar* RTF_RESTRICT x,
                                     const Scalar* RTF_RESTRICT y, const Scalar* RTF_RESTRICT z,
                                     Scalar* RTF_RESTRICT u, Scalar* RTF_RESTRICT v) {
  if constexpr (simd::vec<Scalar>::available) {
    return project_tile_simd(m, x, y, z, u, v);
  } else {
    return project_tile<Scalar, projection_tile>(m, x, y, z, u, v);
  }
}

/// Structure of arrays: x, y, z in, u, v out.
template <class Scalar>
std::size_t project_soa(const ProjectionRows<Scalar>& m, const Scalar* RTF_RESTRICT x, const Scalar* RTF_RESTRICT y,
                        const Scalar* RTF_RESTRICT z, std::size_t n, Scalar* RTF_RESTRICT u, Scalar* RTF_RESTRICT v) {
  constexpr std::size_t tile = projection_tile;
  std::size_t valid = 0;
  std::size_t i = 0;
  for (; i + tile <= n; i += tile) valid += project_full_tile(m, x + i, y + i, z + i, u + i, v + i);
  if (i < n) valid += project_tile<Scalar, 0>(m, x + i, y + i, z + i, u + i, v + i, n - i);
  return valid;
}

/// Interleaved: x0 y0 z0 x1 ... in, u0 v0 u1 ... out. Each tile is gathered into local
/// x, y, z arrays, projected as above, and scattered back interleaved.
template <class Scalar>
std::size_t project_interleaved(const ProjectionRows<Scalar>& m, const Scalar* RTF_RESTRICT xyz, std::size_t n,
                                Scalar* RTF_RESTRICT uv) {
  constexpr std::size_t tile = projection_tile;
  alignas(64) Scalar x[tile], y[tile], z[tile], u[tile], v[tile];
  std::size_t valid = 0;
  for (std::size_t i = 0; i < n; i += tile) {
    const std::size_t count = n - i < tile ? n - i : tile;
    const Scalar* in = xyz + 3 * i;
    for (std::size_t j = 0; j < count; ++j) {
      x[j] = in[3 * j];
      y[j] = in[3 * j + 1];
      z[j] = in[3 * j + 2];
    }
    valid += count == tile ? project_full_tile(m, x, y, z, u, v) : project_tile<Scalar, 0>(m, x, y, z, u, v, count);
    Scalar* out = uv + 2 * i;
    for (std::size_t j = 0; j < count; ++j) {
      out[2 * j] = u[j];
      out[2 * j + 1] = v[j];
    }
  }
  return valid;
}

}  // namespace rtf::detail
