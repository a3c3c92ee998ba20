// rtf/camera/detail/project_kernel.hpp: the batched pinhole projection kernels behind
// Camera::project, for structure-of-arrays and interleaved buffers, in fixed-size tiles,
// with cache-bypassing stores for large outputs and an optional OpenMP split.
//
// Every path (vector tiles, the padded tile used for prologues and tails, streaming or
// not, serial or parallel, either layout) evaluates each point with the same operations in
// the same order as project_point, so one build gives the same bits whichever path a
// point takes.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

#include "rtf/camera/detail/simd.hpp"

#if defined(RTF_ENABLE_OPENMP) && !defined(_OPENMP)
#error "rtf: RTF_ENABLE_OPENMP is defined but the compiler's OpenMP support is off (-fopenmp, or link OpenMP::OpenMP_CXX)"
#endif
#if defined(_OPENMP)
#include <omp.h>
#endif

#if defined(__GNUC__) || defined(__clang__) || defined(_MSC_VER)
#define RTF_RESTRICT __restrict
#else
#define RTF_RESTRICT
#endif

/// Outputs of at least this many bytes (u and v together) are written with streaming
/// (non-temporal) stores, which do not read the destination lines into the cache first:
/// a result larger than the core's L2 cache will not be read again before it is evicted,
/// and skipping the read removes a third of the memory traffic. Below it, normal stores
/// keep the result in cache for the caller. 1 MiB is where streaming began to win on the
/// reference machine (BENCH.md: 2 MiB L2; at 1.5 MiB of doubles, 1.1 against 1.7 ns per
/// point; at 160 KiB, 0.87 against 0.65 interleaved). Override by defining it before
/// including rtf.
#if !defined(RTF_PROJECTION_STREAM_BYTES)
#define RTF_PROJECTION_STREAM_BYTES (std::size_t{1} << 20)
#endif

/// With RTF_ENABLE_OPENMP, batches of at least this many points are split across the
/// OpenMP threads (fewer and the thread start-up costs more than it saves).
#if !defined(RTF_PROJECTION_PARALLEL_POINTS)
#define RTF_PROJECTION_PARALLEL_POINTS (std::size_t{1} << 17)
#endif

namespace rtf::detail {

/// Points per tile: a multiple of every vector width (2, 4, 8 doubles; 4, 8, 16 floats),
/// so a full tile has a compile-time trip count and needs no epilogue.
inline constexpr std::size_t projection_tile = 16;
/// One bit per point of a tile; the tile functions return the points with a pixel.
inline constexpr std::uint32_t full_tile = (std::uint32_t{1} << projection_tile) - 1;

/// How a batched call may run; Camera::project uses default_projection_policy().
struct ProjectionPolicy {
  std::size_t stream_above_bytes;     ///< streaming stores for outputs at least this large
  std::size_t parallel_above_points;  ///< OpenMP split for batches at least this large
};
inline constexpr std::size_t never = std::numeric_limits<std::size_t>::max();
inline constexpr ProjectionPolicy default_projection_policy() {
#if defined(RTF_ENABLE_OPENMP)
  return {RTF_PROJECTION_STREAM_BYTES, RTF_PROJECTION_PARALLEL_POINTS};
#else
  return {RTF_PROJECTION_STREAM_BYTES, never};
#endif
}

/// The three rows of P = K [R | t], read once per call.
template <class Scalar>
struct ProjectionRows {
  Scalar p[12];
};

/// a * b + c, rounded once exactly where the vector paths fuse it.
template <class Scalar>
inline Scalar madd(Scalar a, Scalar b, Scalar c) noexcept {
#if defined(RTF_SIMD_FMA)
  if constexpr (std::is_floating_point_v<Scalar>) return std::fma(a, b, c);
#endif
  return a * b + c;
}

/// The NaN written for a point without a pixel: all bits set (what a vector compare
/// mask is, so the vector paths write it with one OR).
template <class Scalar>
inline Scalar invalid_pixel_coordinate() noexcept {
  using Bits = std::conditional_t<sizeof(Scalar) == 8, std::uint64_t, std::uint32_t>;
  static_assert(sizeof(Bits) == sizeof(Scalar));
  const Bits ones = ~Bits{0};
  Scalar nan;
  std::memcpy(&nan, &ones, sizeof nan);
  return nan;
}

/// The reference for one point: a = P0 . X, b = P1 . X, w = P2 . X (as
/// ((p0 x + p3) + p1 y) + p2 z), one reciprocal of w, u = a / w and v = b / w by two
/// products. The pixel exists when 0 < w and u, v are finite, tested in one comparison:
/// (u - u) + (v - v) is 0 for finite u, v and NaN otherwise, and "(that) < w" is false for
/// NaN, for w <= 0 (behind the camera or on its plane) and for a NaN w. Where it does not
/// exist both coordinates are NaN (all bits set). Returns whether it exists. Needs IEEE
/// arithmetic: -ffinite-math-only (part of -ffast-math) folds u - u to 0.
template <class Scalar>
inline bool project_point(const ProjectionRows<Scalar>& m, Scalar x, Scalar y, Scalar z, Scalar& u,
                          Scalar& v) noexcept {
  const Scalar a = madd(m.p[2], z, madd(m.p[1], y, madd(m.p[0], x, m.p[3])));
  const Scalar b = madd(m.p[6], z, madd(m.p[5], y, madd(m.p[4], x, m.p[7])));
  const Scalar w = madd(m.p[10], z, madd(m.p[9], y, madd(m.p[8], x, m.p[11])));
  const Scalar inv_w = Scalar(1) / w;
  const Scalar pu = a * inv_w;
  const Scalar pv = b * inv_w;
  const bool ok = (pu - pu) + (pv - pv) < w;
  u = ok ? pu : invalid_pixel_coordinate<Scalar>();
  v = ok ? pv : invalid_pixel_coordinate<Scalar>();
  return ok;
}

template <class Scalar, bool Vectorized = simd::vec<Scalar>::available>
struct Tiles;

/// Without a known vector unit: the reference in a loop of fixed trip count, written as
/// selects, which compilers vectorize where the target allows.
template <class Scalar>
struct Tiles<Scalar, false> {
  explicit Tiles(const ProjectionRows<Scalar>& m) noexcept : rows(m) {}

  template <bool Stream>
  std::uint32_t soa(const Scalar* RTF_RESTRICT x, const Scalar* RTF_RESTRICT y, const Scalar* RTF_RESTRICT z,
                    Scalar* RTF_RESTRICT u, Scalar* RTF_RESTRICT v) const noexcept {
    std::uint32_t bits = 0;
    for (std::size_t i = 0; i < projection_tile; ++i) {
      bits |= static_cast<std::uint32_t>(project_point(rows, x[i], y[i], z[i], u[i], v[i])) << i;
    }
    return bits;
  }
  template <bool Stream>
  std::uint32_t interleaved(const Scalar* RTF_RESTRICT xyz, Scalar* RTF_RESTRICT uv) const noexcept {
    std::uint32_t bits = 0;
    for (std::size_t i = 0; i < projection_tile; ++i) {
      bits |= static_cast<std::uint32_t>(
                  project_point(rows, xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2], uv[2 * i], uv[2 * i + 1]))
              << i;
    }
    return bits;
  }

  ProjectionRows<Scalar> rows;
};

/// With a vector unit: P's coefficients broadcast once, project_point's operations lane-wise.
template <class Scalar>
struct Tiles<Scalar, true> {
  using V = simd::vec<Scalar>;
  using T = typename V::type;

  explicit Tiles(const ProjectionRows<Scalar>& m) noexcept {
    for (int i = 0; i < 12; ++i) p[i] = V::set1(m.p[i]);
  }

  // project_point on every lane; returns the lanes without a pixel.
  typename V::mask project(T x, T y, T z, T& u, T& v) const noexcept {
    const T a = V::madd(p[2], z, V::madd(p[1], y, V::madd(p[0], x, p[3])));
    const T b = V::madd(p[6], z, V::madd(p[5], y, V::madd(p[4], x, p[7])));
    const T w = V::madd(p[10], z, V::madd(p[9], y, V::madd(p[8], x, p[11])));
    const T inv_w = V::div(V::set1(Scalar(1)), w);
    const T pu = V::mul(a, inv_w), pv = V::mul(b, inv_w);
    const typename V::mask invalid = V::invalid(w, pu, pv);
    u = V::nan_where(invalid, pu);
    v = V::nan_where(invalid, pv);
    return invalid;
  }

  template <bool Stream>
  std::uint32_t soa(const Scalar* RTF_RESTRICT x, const Scalar* RTF_RESTRICT y, const Scalar* RTF_RESTRICT z,
                    Scalar* RTF_RESTRICT u, Scalar* RTF_RESTRICT v) const noexcept {
    std::uint32_t invalid_bits = 0;
    for (std::size_t i = 0; i < projection_tile; i += V::width) {
      T pu, pv;
      const auto invalid = project(V::load(x + i), V::load(y + i), V::load(z + i), pu, pv);
      if constexpr (Stream) {
        V::stream(u + i, pu);
        V::stream(v + i, pv);
      } else {
        V::store(u + i, pu);
        V::store(v + i, pv);
      }
      invalid_bits |= V::bits(invalid) << i;
    }
    return ~invalid_bits & full_tile;
  }
  template <bool Stream>
  std::uint32_t interleaved(const Scalar* RTF_RESTRICT xyz, Scalar* RTF_RESTRICT uv) const noexcept {
    std::uint32_t invalid_bits = 0;
    for (std::size_t i = 0; i < projection_tile; i += V::width) {
      T x, y, z, pu, pv;
      V::load_xyz(xyz + 3 * i, x, y, z);
      const auto invalid = project(x, y, z, pu, pv);
      if constexpr (Stream) {
        V::stream_uv(uv + 2 * i, pu, pv);
      } else {
        V::store_uv(uv + 2 * i, pu, pv);
      }
      invalid_bits |= V::bits(invalid) << i;
    }
    return ~invalid_bits & full_tile;
  }

  T p[12];
};

/// Fewer than a tile of points (a prologue or a tail): copied into a tile padded with NaN
/// (which has no pixel and is not counted), projected by the same code, copied back.
template <class Scalar, class K>
std::size_t project_partial_soa(const K& tiles, const Scalar* x, const Scalar* y, const Scalar* z, std::size_t count,
                                Scalar* u, Scalar* v) noexcept {
  constexpr std::size_t tile = projection_tile;
  const Scalar nan = std::numeric_limits<Scalar>::quiet_NaN();
  alignas(64) Scalar tx[tile], ty[tile], tz[tile], tu[tile], tv[tile];
  for (std::size_t j = 0; j < tile; ++j) {
    tx[j] = j < count ? x[j] : nan;
    ty[j] = j < count ? y[j] : nan;
    tz[j] = j < count ? z[j] : nan;
  }
  const std::uint32_t bits = tiles.template soa<false>(tx, ty, tz, tu, tv);
  for (std::size_t j = 0; j < count; ++j) {
    u[j] = tu[j];
    v[j] = tv[j];
  }
  return simd::popcount(bits);
}
template <class Scalar, class K>
std::size_t project_partial_interleaved(const K& tiles, const Scalar* xyz, std::size_t count, Scalar* uv) noexcept {
  constexpr std::size_t tile = projection_tile;
  const Scalar nan = std::numeric_limits<Scalar>::quiet_NaN();
  alignas(64) Scalar txyz[3 * tile], tuv[2 * tile];
  for (std::size_t j = 0; j < 3 * tile; ++j) txyz[j] = j < 3 * count ? xyz[j] : nan;
  const std::uint32_t bits = tiles.template interleaved<false>(txyz, tuv);
  for (std::size_t j = 0; j < 2 * count; ++j) uv[j] = tuv[j];
  return simd::popcount(bits);
}

/// Streaming stores start on a cache line: a write-combining buffer is written to memory
/// as one burst only when its whole 64-byte line has been filled, and the four regions of
/// for_each_streamed_tile keep several lines open at once. With 16-byte (SSE2) stores
/// aligned to 16 only, lines straddled tiles and were flushed half-filled: at -O2 without
/// -march the 1e7-point structure-of-arrays kernel ran at 3x the memory floor.
inline constexpr std::size_t stream_alignment = 64;

/// Points to process before `out` (advancing `step` scalars per point) is aligned to
/// `alignment` bytes, or `never` if it cannot become aligned.
template <class Scalar>
std::size_t points_until_aligned(const Scalar* out, std::size_t step, std::size_t alignment) noexcept {
  const auto address = reinterpret_cast<std::uintptr_t>(out);
  for (std::size_t k = 0; k < alignment / sizeof(Scalar); ++k) {
    if ((address + k * step * sizeof(Scalar)) % alignment == 0) return k;
  }
  return never;
}

/// How far ahead of its use each streamed tile's input is prefetched, in points.
inline constexpr std::size_t prefetch_ahead = 8 * projection_tile;

/// Calls f(at) for the start of every whole tile in [begin, n) and returns the first point
/// after them. For streamed (large) batches: the tiles are taken from four equal regions
/// in turn, because one sequential read stream is held back by the per-stream hardware
/// prefetch: on the reference machine (BENCH.md) a streaming copy of one interleaved
/// array ran at 2/3 of the speed of the same copy walking four regions. With the regions
/// and a software prefetch of each tile `prefetch_ahead` points early, both layouts come
/// within a few tenths of the memory floor there (figures in BENCH.md).
template <class F>
std::size_t for_each_streamed_tile(std::size_t begin, std::size_t n, F f) {
  constexpr std::size_t tile = projection_tile, regions = 4;
  const std::size_t per_region = (n - begin) / tile / regions * tile;
  for (std::size_t t = 0; t < per_region; t += tile) {
    for (std::size_t r = 0; r < regions; ++r) f(begin + r * per_region + t);
  }
  std::size_t i = begin + regions * per_region;
  for (; i + tile <= n; i += tile) f(i);
  return i;
}

/// Structure of arrays, one thread: x, y, z in, u, v out. With `stream`, the outputs are
/// written with streaming stores after a prologue that aligns u (and v, when their
/// addresses allow; otherwise normal stores are used).
template <class Scalar>
std::size_t project_soa_serial(const ProjectionRows<Scalar>& m, const Scalar* RTF_RESTRICT x,
                               const Scalar* RTF_RESTRICT y, const Scalar* RTF_RESTRICT z, std::size_t n,
                               Scalar* RTF_RESTRICT u, Scalar* RTF_RESTRICT v, bool stream) noexcept {
  using K = Tiles<Scalar>;
  constexpr std::size_t tile = projection_tile;
  const K tiles(m);
  std::size_t valid = 0;
  std::size_t i = 0;
  std::size_t prologue = stream ? points_until_aligned(u, 1, stream_alignment) : never;
  if (prologue != never && points_until_aligned(v, 1, stream_alignment) != prologue) prologue = never;
  if (prologue != never && prologue < n) {
    if (prologue > 0) valid += project_partial_soa(tiles, x, y, z, prologue, u, v);
    i = for_each_streamed_tile(prologue, n, [&](std::size_t at) {
      if (at + prefetch_ahead + tile <= n) {
        simd::prefetch(x + at + prefetch_ahead, tile * sizeof(Scalar));
        simd::prefetch(y + at + prefetch_ahead, tile * sizeof(Scalar));
        simd::prefetch(z + at + prefetch_ahead, tile * sizeof(Scalar));
      }
      valid += simd::popcount(tiles.template soa<true>(x + at, y + at, z + at, u + at, v + at));
    });
    simd::stream_fence();
  } else {
    for (; i + tile <= n; i += tile) {
      valid += simd::popcount(tiles.template soa<false>(x + i, y + i, z + i, u + i, v + i));
    }
  }
  if (i < n) valid += project_partial_soa(tiles, x + i, y + i, z + i, n - i, u + i, v + i);
  return valid;
}

/// Interleaved, one thread: x0 y0 z0 x1 ... in, u0 v0 u1 ... out; each vector of points is
/// split into x, y, z by shuffles in registers, and u, v are joined the same way.
template <class Scalar>
std::size_t project_interleaved_serial(const ProjectionRows<Scalar>& m, const Scalar* RTF_RESTRICT xyz,
                                       std::size_t n, Scalar* RTF_RESTRICT uv, bool stream) noexcept {
  using K = Tiles<Scalar>;
  constexpr std::size_t tile = projection_tile;
  const K tiles(m);
  std::size_t valid = 0;
  std::size_t i = 0;
  const std::size_t prologue = stream ? points_until_aligned(uv, 2, stream_alignment) : never;
  if (prologue != never && prologue < n) {
    if (prologue > 0) valid += project_partial_interleaved(tiles, xyz, prologue, uv);
    i = for_each_streamed_tile(prologue, n, [&](std::size_t at) {
      if (at + prefetch_ahead + tile <= n) simd::prefetch(xyz + 3 * (at + prefetch_ahead), 3 * tile * sizeof(Scalar));
      valid += simd::popcount(tiles.template interleaved<true>(xyz + 3 * at, uv + 2 * at));
    });
    simd::stream_fence();
  } else {
    for (; i + tile <= n; i += tile) {
      valid += simd::popcount(tiles.template interleaved<false>(xyz + 3 * i, uv + 2 * i));
    }
  }
  if (i < n) valid += project_partial_interleaved(tiles, xyz + 3 * i, n - i, uv + 2 * i);
  return valid;
}

/// Calls f(begin, end) for contiguous chunks of [0, n), one per OpenMP thread, each a
/// whole number of tiles but the last, and sums the results. Every point is computed the
/// same way whichever chunk holds it, so the output does not depend on the thread count.
template <class F>
std::size_t split_across_threads(std::size_t n, F f) noexcept {
#if defined(_OPENMP)
  std::size_t valid = 0;
#pragma omp parallel reduction(+ : valid)
  {
    const auto threads = static_cast<std::size_t>(omp_get_num_threads());
    const auto thread = static_cast<std::size_t>(omp_get_thread_num());
    const std::size_t tiles = (n + projection_tile - 1) / projection_tile;
    const std::size_t per_thread = (tiles + threads - 1) / threads * projection_tile;
    const std::size_t begin = thread * per_thread < n ? thread * per_thread : n;
    const std::size_t end = begin + per_thread < n ? begin + per_thread : n;
    if (begin < end) valid += f(begin, end);
  }
  return valid;
#else
  return f(std::size_t{0}, n);
#endif
}

/// Structure of arrays: x, y, z in, u, v out, following `policy`. Returns the number of
/// valid pixels. Inputs and outputs must not overlap.
template <class Scalar>
std::size_t project_soa(const ProjectionRows<Scalar>& m, const Scalar* x, const Scalar* y, const Scalar* z,
                        std::size_t n, Scalar* u, Scalar* v,
                        const ProjectionPolicy& policy = default_projection_policy()) noexcept {
  const bool stream = n >= policy.stream_above_bytes / (2 * sizeof(Scalar));
  if (n >= policy.parallel_above_points) {
    return split_across_threads(n, [&](std::size_t begin, std::size_t end) {
      return project_soa_serial(m, x + begin, y + begin, z + begin, end - begin, u + begin, v + begin, stream);
    });
  }
  return project_soa_serial(m, x, y, z, n, u, v, stream);
}

/// Interleaved: x0 y0 z0 x1 ... in, u0 v0 u1 ... out, following `policy`. Returns the
/// number of valid pixels. Input and output must not overlap.
template <class Scalar>
std::size_t project_interleaved(const ProjectionRows<Scalar>& m, const Scalar* xyz, std::size_t n, Scalar* uv,
                                const ProjectionPolicy& policy = default_projection_policy()) noexcept {
  const bool stream = n >= policy.stream_above_bytes / (2 * sizeof(Scalar));
  if (n >= policy.parallel_above_points) {
    return split_across_threads(n, [&](std::size_t begin, std::size_t end) {
      return project_interleaved_serial(m, xyz + 3 * begin, end - begin, uv + 2 * begin, stream);
    });
  }
  return project_interleaved_serial(m, xyz, n, uv, stream);
}

}  // namespace rtf::detail
