// rtf/camera/detail/project_kernel.hpp: the batched projection kernels behind Camera::project
// and project_with_jacobians (pinhole, radial-tangential and fisheye cameras), for
// structure-of-arrays and interleaved buffers, in fixed-size tiles, with cache-bypassing
// stores for large outputs and an optional OpenMP split; one kernel per instruction set
// (project_kernel_tiles.hpp), the widest the CPU has chosen at run time.
//
// Every path (any instruction set, the vectors and the padded last vector of prologues and
// tails, streaming or not, serial or parallel, either layout) evaluates each point with the
// same operations in the same order as the single-point call, so one build gives the same
// bits whichever path a point takes, on whichever CPU it runs.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <utility>

#include "rtf/camera/detail/project_point.hpp"
#include "rtf/camera/detail/simd.hpp"
#include "rtf/camera/distortion.hpp"

#if defined(RTF_ENABLE_OPENMP) && !defined(_OPENMP)
#error \
    "rtf: RTF_ENABLE_OPENMP is defined but the compiler's OpenMP support is off (-fopenmp, or link OpenMP::OpenMP_CXX)"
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
/// keep the result in cache for the caller. 1 MiB is half the L2 of the machine BENCH.md
/// describes, where streaming starts to win (BENCH.md, "Kernel design"). Override by
/// defining it before including rtf.
#if !defined(RTF_PROJECTION_STREAM_BYTES)
#define RTF_PROJECTION_STREAM_BYTES (std::size_t{1} << 20)
#endif

/// With RTF_ENABLE_OPENMP, batches of at least this many points are split across the
/// OpenMP threads (fewer and the thread start-up costs more than it saves).
#if !defined(RTF_PROJECTION_PARALLEL_POINTS)
#define RTF_PROJECTION_PARALLEL_POINTS (std::size_t{1} << 17)
#endif

namespace rtf::detail {

/// Points per tile of a camera without a lens: a multiple of every vector width (2, 4, 8
/// doubles; 4, 8, 16 floats), so a full tile has a compile-time trip count and needs no
/// epilogue.
inline constexpr std::size_t projection_tile = 16;
/// Points per tile of a camera with a lens: room for the group of vectors its formulas are
/// evaluated on (project_kernel_tiles.hpp's lens_vectors; four vectors of AVX-512 doubles for
/// the fisheye). The pinhole's tiles stay at 16: 32 measured 3-12% slower for it in double.
inline constexpr std::size_t lens_projection_tile = 32;
/// One bit per point of a tile of Tile <= 32 points; the tile functions return the points
/// with a pixel.
template <std::size_t Tile>
inline constexpr std::uint32_t full_tile = Tile == 32 ? ~std::uint32_t{0} : (std::uint32_t{1} << Tile) - 1;

/// The most regions a streamed batch is walked in at once (sum_over_streamed_tiles).
inline constexpr std::size_t max_streamed_regions = 4;

/// The regions a streamed batch is walked in by default, as measured on each maker's cores.
/// On Intel's (the AVX-512 Xeon of BENCH.md's runs A-E) one sequential read stream per array
/// is held back by the hardware prefetch: four regions took the pinhole's interleaved call at
/// 10^7 points from 1.4-1.6x their time to within a few tenths of the memory floor. On AMD's
/// Zen 5 a camera with a lens, whose tiles compute longer per byte, ran faster in one region
/// (the radial-tangential and fisheye models in double: 0.82-0.99 of four's time, both
/// layouts, 10^5-10^7 points; the full model and double sphere 0.83-1.07; float 0.87-1.10),
/// while the pinhole kept four (one or two regions took up to 1.4x at 10^6; BENCH.md,
/// "Streamed regions per maker"). Other CPUs take Intel's four.
inline std::size_t default_streamed_regions(bool lens) noexcept {
  return lens && simd::amd_cpu() ? 1 : max_streamed_regions;
}

/// How a batched call may run; Camera::project uses default_projection_policy().
struct ProjectionPolicy {
  std::size_t stream_above_bytes;     ///< streaming stores for outputs at least this large
  std::size_t parallel_above_points;  ///< OpenMP split for batches at least this large
  /// The kernel to run (one this CPU runs: simd::runnable); by default the widest.
  simd::Isa isa = simd::best_isa();
  /// Regions a streamed batch is walked in at once (1 to max_streamed_regions; more count as
  /// the most); 0, the default: default_streamed_regions. Every count gives the same bits.
  std::size_t streamed_regions = 0;
};
inline constexpr std::size_t never = std::numeric_limits<std::size_t>::max();
inline ProjectionPolicy default_projection_policy() {
#if defined(RTF_ENABLE_OPENMP)
  return {RTF_PROJECTION_STREAM_BYTES, RTF_PROJECTION_PARALLEL_POINTS};
#else
  return {RTF_PROJECTION_STREAM_BYTES, never};
#endif
}

/// Streaming stores start on a cache line: a write-combining buffer is written to memory
/// as one burst only when its whole 64-byte line has been filled, and the regions of
/// sum_over_streamed_tiles keep several lines open at once; lines that straddle tiles are
/// flushed half-filled (BENCH.md, "Kernel design").
inline constexpr std::size_t stream_alignment = 64;

/// The page whose offsets DelayedStream keeps two output streams apart in (x86's 4 KiB).
inline constexpr std::size_t page_bytes = 4096;

/// Whether v lies within a quarter page of u's offset in a page, either way round: the
/// structure-of-arrays outputs DelayedStream streams half a page apart.
template <class Scalar>
bool near_in_page(const Scalar* u, const Scalar* v) noexcept {
  const std::size_t offset = (reinterpret_cast<std::uintptr_t>(v) - reinterpret_cast<std::uintptr_t>(u)) % page_bytes;
  return offset < page_bytes / 4 || offset > page_bytes - page_bytes / 4;
}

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

/// How far ahead of its use each streamed tile's input is prefetched, in points: eight tiles
/// (of the pinhole's 16 points unless Tile says otherwise).
template <std::size_t Tile = projection_tile>
inline constexpr std::size_t prefetch_ahead = 8 * Tile;

/// Calls f(begin, end) for contiguous chunks of [0, n), one per OpenMP thread, each a
/// whole number of tiles of Tile points but the last, and sums the results. Every point is
/// computed the same way whichever chunk holds it, so the output does not depend on the
/// thread count.
template <std::size_t Tile = projection_tile, class F>
std::size_t split_across_threads(std::size_t n, F f) noexcept {
#if defined(_OPENMP)
  std::size_t valid = 0;
#pragma omp parallel reduction(+ : valid)
  {
    const auto threads = static_cast<std::size_t>(omp_get_num_threads());
    const auto thread = static_cast<std::size_t>(omp_get_thread_num());
    const std::size_t tiles = (n + Tile - 1) / Tile;
    const std::size_t per_thread = (tiles + threads - 1) / threads * Tile;
    const std::size_t begin = thread * per_thread < n ? thread * per_thread : n;
    const std::size_t end = begin + per_thread < n ? begin + per_thread : n;
    if (begin < end) valid += f(begin, end);
  }
  return valid;
#else
  return f(std::size_t{0}, n);
#endif
}

// The tiles, once per instruction set (see project_kernel_tiles.hpp).
#define RTF_DETAIL_PROJECTION_TILES 1
namespace scalar_kernel {
using simd::scalar::vec;
#include "rtf/camera/detail/project_kernel_tiles.hpp"
}  // namespace scalar_kernel
#if defined(RTF_SIMD_X86)
namespace sse2_kernel {
using simd::sse2::vec;
#include "rtf/camera/detail/project_kernel_tiles.hpp"
}  // namespace sse2_kernel
#endif
#if defined(RTF_SIMD_HAVE_AVX)
RTF_SIMD_BEGIN_AVX
namespace avx_kernel {
using simd::avx::vec;
#include "rtf/camera/detail/project_kernel_tiles.hpp"
}  // namespace avx_kernel
RTF_SIMD_END
#endif
#if defined(RTF_SIMD_HAVE_AVX512)
RTF_SIMD_BEGIN_AVX512
namespace avx512_kernel {
using simd::avx512::vec;
#include "rtf/camera/detail/project_kernel_tiles.hpp"
}  // namespace avx512_kernel
RTF_SIMD_END
#endif
#undef RTF_DETAIL_PROJECTION_TILES

/// Calls f with the kernel of `isa` (the scalar one for an instruction set this build has no
/// kernel for): f(avx512_kernel::Kernel{}) and so on, the one place that picks a kernel.
template <class F>
std::size_t on_kernel(simd::Isa isa, F f) noexcept {
  switch (isa) {
#if defined(RTF_SIMD_HAVE_AVX512)
    case simd::Isa::avx512:
      return f(avx512_kernel::Kernel{});
#endif
#if defined(RTF_SIMD_HAVE_AVX)
    case simd::Isa::avx:
      return f(avx_kernel::Kernel{});
#endif
#if defined(RTF_SIMD_X86)
    case simd::Isa::sse2:
      return f(sse2_kernel::Kernel{});
#endif
    default:
      return f(scalar_kernel::Kernel{});
  }
}

/// Whether Rows project through a lens (LensRows): the streamed walk's default regions differ.
template <class Rows>
inline constexpr bool rows_have_lens = false;
template <class Scalar, class Lens>
inline constexpr bool rows_have_lens<LensRows<Scalar, Lens>> = true;

/// How a batch of n points is written under `policy`: 0, with normal stores (its output is
/// below policy.stream_above_bytes); otherwise with streaming stores, walked in that many
/// regions.
template <class Rows, class Scalar>
std::size_t regions_to_stream(const ProjectionPolicy& policy, std::size_t n) noexcept {
  if (n < policy.stream_above_bytes / (2 * sizeof(Scalar))) return 0;
  if (policy.streamed_regions == 0) return default_streamed_regions(rows_have_lens<Rows>);
  return policy.streamed_regions < max_streamed_regions ? policy.streamed_regions : max_streamed_regions;
}

/// Structure of arrays: x, y, z in, u, v out, following `policy`: the kernel of its
/// instruction set, split across threads or serial, streamed or not (project_kernel_tiles.hpp). Returns
/// the number of valid pixels. Inputs and outputs must not overlap.
template <class Rows, class Scalar>
std::size_t project_soa(const Rows& m, const Scalar* x, const Scalar* y, const Scalar* z, std::size_t n, Scalar* u,
                        Scalar* v, const ProjectionPolicy& policy = default_projection_policy()) noexcept {
  const std::size_t regions = regions_to_stream<Rows, Scalar>(policy, n);
  const bool parallel = n >= policy.parallel_above_points;
  return on_kernel(policy.isa,
                   [&](auto kernel) { return decltype(kernel)::soa(m, x, y, z, n, u, v, regions, parallel); });
}

/// Interleaved: x0 y0 z0 x1 ... in, u0 v0 u1 ... out, following `policy`, as project_soa.
/// Returns the number of valid pixels. Input and output must not overlap.
template <class Rows, class Scalar>
std::size_t project_interleaved(const Rows& m, const Scalar* xyz, std::size_t n, Scalar* uv,
                                const ProjectionPolicy& policy = default_projection_policy()) noexcept {
  const std::size_t regions = regions_to_stream<Rows, Scalar>(policy, n);
  const bool parallel = n >= policy.parallel_above_points;
  return on_kernel(policy.isa,
                   [&](auto kernel) { return decltype(kernel)::interleaved(m, xyz, n, uv, regions, parallel); });
}

/// Projection with Jacobians (JacobianOutputs): structure-of-arrays x, y, z into planes
/// (out.planes = n), or interleaved xyz (y and z unused) into per-point blocks (out.planes =
/// 0), following `policy` (no streaming stores: the outputs are read by the optimizer next).
/// Returns the number of valid pixels. Inputs and outputs must not overlap.
template <class Scalar, class Lens>
std::size_t project_jacobians(const JacobianRows<Scalar, Lens>& m, const Scalar* x, const Scalar* y, const Scalar* z,
                              std::size_t n, const JacobianOutputs<Scalar>& out,
                              const ProjectionPolicy& policy = default_projection_policy()) noexcept {
  const bool parallel = n >= policy.parallel_above_points;
  return on_kernel(policy.isa, [&](auto kernel) {
    return out.planes != 0 ? decltype(kernel)::template jacobians<true>(m, x, y, z, n, out, parallel)
                           : decltype(kernel)::template jacobians<false>(m, x, y, z, n, out, parallel);
  });
}

}  // namespace rtf::detail
