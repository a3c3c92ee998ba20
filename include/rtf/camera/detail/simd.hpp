// rtf/camera/detail/simd.hpp: the few vector operations the projection kernel needs, per
// x86 instruction set: SSE2 (every x86-64 CPU), AVX and AVX-512F, fused multiply-add where
// the build's baseline has it, and a scalar stand-in with the same interface for other CPUs
// (or RTF_DISABLE_SIMD).
//
// With g++ and clang++ the AVX and AVX-512 versions are compiled even when the build does
// not target them (function target attributes, applied by RTF_SIMD_BEGIN_*), and the kernel
// picks the widest one the CPU has at run time (RTF_DISABLE_SIMD_DISPATCH turns that off).
// They fuse multiply-adds only when the baseline does, so every path of a build rounds
// alike and the output does not depend on the CPU the program runs on.
#pragma once

#include <cstddef>
#include <cstdint>

#include "rtf/camera/detail/project_point.hpp"
#include "rtf/detail/attributes.hpp"

#if !defined(RTF_DISABLE_SIMD) && (defined(__SSE2__) || defined(_M_X64) || (defined(_M_IX86_FP) && _M_IX86_FP >= 2))
#include <immintrin.h>
#define RTF_SIMD_X86 1
#if (defined(__GNUC__) || defined(__clang__)) && !defined(RTF_DISABLE_SIMD_DISPATCH)
#define RTF_SIMD_DISPATCH 1
#endif
#if defined(__AVX__) || defined(RTF_SIMD_DISPATCH)
#define RTF_SIMD_HAVE_AVX 1
#endif
#if defined(__AVX512F__) || defined(RTF_SIMD_DISPATCH)
#define RTF_SIMD_HAVE_AVX512 1
#endif
#endif

// Regions of code compiled for an instruction set the baseline may lack.
#if defined(RTF_SIMD_DISPATCH) && defined(__clang__)
#define RTF_SIMD_BEGIN_AVX _Pragma("clang attribute push(__attribute__((target(\"avx\"))), apply_to = function)")
#define RTF_SIMD_BEGIN_AVX512 \
  _Pragma("clang attribute push(__attribute__((target(\"avx512f,avx2,avx\"))), apply_to = function)")
#define RTF_SIMD_END _Pragma("clang attribute pop")
#elif defined(RTF_SIMD_DISPATCH)
#define RTF_SIMD_BEGIN_AVX _Pragma("GCC push_options") _Pragma("GCC target(\"avx\")")
#define RTF_SIMD_BEGIN_AVX512 _Pragma("GCC push_options") _Pragma("GCC target(\"avx512f,avx2,avx\")")
#define RTF_SIMD_END _Pragma("GCC pop_options")
#else
#define RTF_SIMD_BEGIN_AVX
#define RTF_SIMD_BEGIN_AVX512
#define RTF_SIMD_END
#endif

// Keeps a product rounded on its own: g++ fuses a multiply intrinsic and an add intrinsic
// into an FMA when the target has one (-ffp-contract=fast, its GNU-mode default), which
// would make the dispatched paths round differently from the baseline ones.
#if defined(__GNUC__) || defined(__clang__)
#define RTF_SIMD_ROUNDED(x) __asm__("" : "+v"(x))
#else
#define RTF_SIMD_ROUNDED(x) ((void)0)
#endif

// A product kept rounded on its own where the kernel's madd is a product and a sum (no FMA
// in the baseline): a lens formula adds products to products, and g++ would otherwise fuse
// one of them into an FMA inside a target region that has one. With FMA every sum is inside
// a madd, and nothing is left to fuse.
#if defined(RTF_SIMD_FMA)
#define RTF_SIMD_ROUNDED_PRODUCT(x) ((void)0)
#else
#define RTF_SIMD_ROUNDED_PRODUCT(x) RTF_SIMD_ROUNDED(x)
#endif

namespace rtf::detail::simd {

// Each namespace below has vec<float> and vec<double>, describing one vector register:
//   width, registers (how many the instruction set has), type, mask, set1, load,
//   madd (a * b + c), add (a + b, of two values that are not bare products: a sum with a
//   product is a madd, which every path rounds alike), div, mul, sqrt, less (a < b, false
//   for NaN), select (a where the mask is set, else b), invalid (the lanes without a pixel,
//   !(v * 0 + u * 0 < 1 / z): see pixel_exists), nan_where (all bits set, a NaN, in the
//   masked lanes), bits (one bit per lane), load_xyz (width interleaved points into x, y, z),
//   store/stream, store_uv/stream_uv (u, v interleaved; stream bypasses the cache). AVX's
//   vectors also have store_rows (vectors of entries into per-point blocks, for the
//   Jacobians). The AVX-512 vectors also have store_nan_where (a store, then a masked store
//   of the NaN), for the in-cache loop that only the instruction sets with 32 registers run
//   (one_vector_ahead).

#if defined(RTF_SIMD_HAVE_AVX512)
namespace avx512_indices {
// Lane indices for _mm512_permutex2var: from 3 * width interleaved scalars (in three
// registers r0 r1 r2), coordinate c of point k sits at 3k + c. Step one picks what lies in
// r0 r1 (index 3k + c < 2 width), step two keeps those and fills the rest from r2.
template <class Index, std::size_t Width>
struct Deinterleave {
  Index first[3][Width];
  Index second[3][Width];
  Index interleave_low[Width];
  Index interleave_high[Width];
};
template <class Index, std::size_t Width>
constexpr Deinterleave<Index, Width> deinterleave_indices() {
  Deinterleave<Index, Width> d{};
  for (std::size_t c = 0; c < 3; ++c) {
    for (std::size_t k = 0; k < Width; ++k) {
      const std::size_t at = 3 * k + c;
      d.first[c][k] = static_cast<Index>(at < 2 * Width ? at : 0);
      d.second[c][k] = static_cast<Index>(at < 2 * Width ? k : Width + (at - 2 * Width));
    }
  }
  // u0 v0 u1 v1 ...: lane 2j takes u[j], lane 2j + 1 takes v[j] (index Width + j).
  for (std::size_t k = 0; k < Width; ++k) {
    const std::size_t j = k / 2;
    d.interleave_low[k] = static_cast<Index>(k % 2 == 0 ? j : Width + j);
    d.interleave_high[k] = static_cast<Index>(k % 2 == 0 ? Width / 2 + j : Width + Width / 2 + j);
  }
  return d;
}
inline constexpr Deinterleave<std::int64_t, 8> double_indices = deinterleave_indices<std::int64_t, 8>();
inline constexpr Deinterleave<std::int32_t, 16> float_indices = deinterleave_indices<std::int32_t, 16>();
}  // namespace avx512_indices

RTF_SIMD_BEGIN_AVX512
namespace avx512 {
template <class Scalar>
struct vec;
template <>
struct vec<double> {
  static constexpr std::size_t width = 8;
  static constexpr std::size_t registers = 32;
  using type = __m512d;
  using mask = __mmask8;
  static type set1(double a) { return _mm512_set1_pd(a); }
  static type load(const double* p) { return _mm512_loadu_pd(p); }
  static void store(double* p, type a) { _mm512_storeu_pd(p, a); }
  static void stream(double* p, type a) { _mm512_stream_pd(p, a); }
  // A store, then the NaN over it in the masked lanes: the select costs no vector
  // operation (the vector ports bound the kernel in cache; stores have their own).
  static void store_nan_where(double* p, mask m, type a) {
    _mm512_storeu_pd(p, a);
    _mm512_mask_storeu_pd(p, m, _mm512_castsi512_pd(_mm512_set1_epi64(-1)));
  }
#if defined(RTF_SIMD_FMA)
  static type madd(type a, type b, type c) { return _mm512_fmadd_pd(a, b, c); }
#else
  static type madd(type a, type b, type c) {
    type product = _mm512_mul_pd(a, b);
    RTF_SIMD_ROUNDED(product);
    return _mm512_add_pd(product, c);
  }
#endif
  static type mul(type a, type b) {
    type product = _mm512_mul_pd(a, b);
    RTF_SIMD_ROUNDED_PRODUCT(product);
    return product;
  }
  static type div(type a, type b) { return _mm512_div_pd(a, b); }
  static type add(type a, type b) { return _mm512_add_pd(a, b); }
  // The masked form with every lane set: g++ 12's _mm512_sqrt_pd reads an undefined vector
  // and warns (-Wuninitialized) wherever it is inlined.
  static type sqrt(type a) { return _mm512_mask_sqrt_pd(a, static_cast<mask>(0xff), a); }
  static mask less(type a, type b) { return _mm512_cmp_pd_mask(a, b, _CMP_LT_OQ); }
  static type select(mask m, type a, type b) { return _mm512_mask_blend_pd(m, b, a); }
  static mask invalid(type inv_z, type u, type v) {
    return _mm512_cmp_pd_mask(madd(v, _mm512_setzero_pd(), mul(u, _mm512_setzero_pd())), inv_z, _CMP_NLT_UQ);
  }
  static type nan_where(mask m, type a) { return _mm512_mask_mov_pd(a, m, _mm512_castsi512_pd(_mm512_set1_epi64(-1))); }
  static unsigned bits(mask m) { return static_cast<unsigned>(m); }
  static __m512i index(const std::int64_t* i) { return _mm512_loadu_si512(static_cast<const void*>(i)); }
  static void load_xyz(const double* p, type& x, type& y, type& z) {
    const auto& d = avx512_indices::double_indices;
    const type r0 = load(p), r1 = load(p + 8), r2 = load(p + 16);
    x = _mm512_permutex2var_pd(_mm512_permutex2var_pd(r0, index(d.first[0]), r1), index(d.second[0]), r2);
    y = _mm512_permutex2var_pd(_mm512_permutex2var_pd(r0, index(d.first[1]), r1), index(d.second[1]), r2);
    z = _mm512_permutex2var_pd(_mm512_permutex2var_pd(r0, index(d.first[2]), r1), index(d.second[2]), r2);
  }
  static void store_uv(double* p, type u, type v) {
    const auto& d = avx512_indices::double_indices;
    store(p, _mm512_permutex2var_pd(u, index(d.interleave_low), v));
    store(p + 8, _mm512_permutex2var_pd(u, index(d.interleave_high), v));
  }
  static void stream_uv(double* p, type u, type v) {
    const auto& d = avx512_indices::double_indices;
    stream(p, _mm512_permutex2var_pd(u, index(d.interleave_low), v));
    stream(p + 8, _mm512_permutex2var_pd(u, index(d.interleave_high), v));
  }
};
template <>
struct vec<float> {
  static constexpr std::size_t width = 16;
  static constexpr std::size_t registers = 32;
  using type = __m512;
  using mask = __mmask16;
  static type set1(float a) { return _mm512_set1_ps(a); }
  static type load(const float* p) { return _mm512_loadu_ps(p); }
  static void store(float* p, type a) { _mm512_storeu_ps(p, a); }
  static void stream(float* p, type a) { _mm512_stream_ps(p, a); }
  static void store_nan_where(float* p, mask m, type a) {
    _mm512_storeu_ps(p, a);
    _mm512_mask_storeu_ps(p, m, _mm512_castsi512_ps(_mm512_set1_epi32(-1)));
  }
#if defined(RTF_SIMD_FMA)
  static type madd(type a, type b, type c) { return _mm512_fmadd_ps(a, b, c); }
#else
  static type madd(type a, type b, type c) {
    type product = _mm512_mul_ps(a, b);
    RTF_SIMD_ROUNDED(product);
    return _mm512_add_ps(product, c);
  }
#endif
  static type mul(type a, type b) {
    type product = _mm512_mul_ps(a, b);
    RTF_SIMD_ROUNDED_PRODUCT(product);
    return product;
  }
  static type div(type a, type b) { return _mm512_div_ps(a, b); }
  static type add(type a, type b) { return _mm512_add_ps(a, b); }
  static type sqrt(type a) { return _mm512_mask_sqrt_ps(a, static_cast<mask>(0xffff), a); }
  static mask less(type a, type b) { return _mm512_cmp_ps_mask(a, b, _CMP_LT_OQ); }
  static type select(mask m, type a, type b) { return _mm512_mask_blend_ps(m, b, a); }
  static mask invalid(type inv_z, type u, type v) {
    return _mm512_cmp_ps_mask(madd(v, _mm512_setzero_ps(), mul(u, _mm512_setzero_ps())), inv_z, _CMP_NLT_UQ);
  }
  static type nan_where(mask m, type a) { return _mm512_mask_mov_ps(a, m, _mm512_castsi512_ps(_mm512_set1_epi32(-1))); }
  static unsigned bits(mask m) { return static_cast<unsigned>(m); }
  static __m512i index(const std::int32_t* i) { return _mm512_loadu_si512(static_cast<const void*>(i)); }
  static void load_xyz(const float* p, type& x, type& y, type& z) {
    const auto& d = avx512_indices::float_indices;
    const type r0 = load(p), r1 = load(p + 16), r2 = load(p + 32);
    x = _mm512_permutex2var_ps(_mm512_permutex2var_ps(r0, index(d.first[0]), r1), index(d.second[0]), r2);
    y = _mm512_permutex2var_ps(_mm512_permutex2var_ps(r0, index(d.first[1]), r1), index(d.second[1]), r2);
    z = _mm512_permutex2var_ps(_mm512_permutex2var_ps(r0, index(d.first[2]), r1), index(d.second[2]), r2);
  }
  static void store_uv(float* p, type u, type v) {
    const auto& d = avx512_indices::float_indices;
    store(p, _mm512_permutex2var_ps(u, index(d.interleave_low), v));
    store(p + 16, _mm512_permutex2var_ps(u, index(d.interleave_high), v));
  }
  static void stream_uv(float* p, type u, type v) {
    const auto& d = avx512_indices::float_indices;
    stream(p, _mm512_permutex2var_ps(u, index(d.interleave_low), v));
    stream(p + 16, _mm512_permutex2var_ps(u, index(d.interleave_high), v));
  }
};
}  // namespace avx512
RTF_SIMD_END
#endif

#if defined(RTF_SIMD_HAVE_AVX)
RTF_SIMD_BEGIN_AVX
namespace avx {
template <class Scalar>
struct vec;
template <>
struct vec<double> {
  static constexpr std::size_t width = 4;
  static constexpr std::size_t registers = 16;  // on x86-64
  using type = __m256d;
  using mask = __m256d;
  static type set1(double a) { return _mm256_set1_pd(a); }
  static type load(const double* p) { return _mm256_loadu_pd(p); }
  static void store(double* p, type a) { _mm256_storeu_pd(p, a); }
  static void stream(double* p, type a) { _mm256_stream_pd(p, a); }
#if defined(RTF_SIMD_FMA)
  static type madd(type a, type b, type c) { return _mm256_fmadd_pd(a, b, c); }
#else
  static type madd(type a, type b, type c) {
    type product = _mm256_mul_pd(a, b);
    RTF_SIMD_ROUNDED(product);
    return _mm256_add_pd(product, c);
  }
#endif
  static type mul(type a, type b) {
    type product = _mm256_mul_pd(a, b);
    RTF_SIMD_ROUNDED_PRODUCT(product);
    return product;
  }
  static type div(type a, type b) { return _mm256_div_pd(a, b); }
  static type add(type a, type b) { return _mm256_add_pd(a, b); }
  static type sqrt(type a) { return _mm256_sqrt_pd(a); }
  static mask less(type a, type b) { return _mm256_cmp_pd(a, b, _CMP_LT_OQ); }
  static type select(mask m, type a, type b) { return _mm256_blendv_pd(b, a, m); }
  static mask invalid(type inv_z, type u, type v) {
    return _mm256_cmp_pd(madd(v, _mm256_setzero_pd(), mul(u, _mm256_setzero_pd())), inv_z, _CMP_NLT_UQ);
  }
  static type nan_where(mask m, type a) { return _mm256_or_pd(a, m); }
  static unsigned bits(mask m) { return static_cast<unsigned>(_mm256_movemask_pd(m)); }
  // r0 = x0 y0 z0 x1, r1 = y1 z1 x2 y2, r2 = z2 x3 y3 z3: regroup the 128-bit halves into
  // (x0 y0 | x2 y2), (z0 x1 | z2 x3), (y1 z1 | y3 z3), then pick one double from each pair.
  static void load_xyz(const double* p, type& x, type& y, type& z) {
    const type r0 = load(p), r1 = load(p + 4), r2 = load(p + 8);
    const type a = _mm256_blend_pd(r0, r1, 0xC);
    const type b = _mm256_permute2f128_pd(r0, r2, 0x21);
    const type c = _mm256_blend_pd(r1, r2, 0xC);
    x = _mm256_shuffle_pd(a, b, 0xA);
    y = _mm256_shuffle_pd(a, c, 0x5);
    z = _mm256_shuffle_pd(b, c, 0xA);
  }
  static void store_uv(double* p, type u, type v) {
    const type low = _mm256_unpacklo_pd(u, v), high = _mm256_unpackhi_pd(u, v);  // u0 v0 u2 v2, u1 v1 u3 v3
    store(p, _mm256_permute2f128_pd(low, high, 0x20));
    store(p + 4, _mm256_permute2f128_pd(low, high, 0x31));
  }
  static void stream_uv(double* p, type u, type v) {
    const type low = _mm256_unpacklo_pd(u, v), high = _mm256_unpackhi_pd(u, v);
    stream(p, _mm256_permute2f128_pd(low, high, 0x20));
    stream(p + 4, _mm256_permute2f128_pd(low, high, 0x31));
  }
  // Lane k of a, b, c, d to p + k stride, four consecutive scalars (a 4x4 transpose), and
  // of a, b to p + k stride, two: per-point blocks from vectors of entries.
  static void store_rows(double* p, std::size_t stride, type a, type b, type c, type d) {
    const type ab_low = _mm256_unpacklo_pd(a, b), ab_high = _mm256_unpackhi_pd(a, b);  // a0 b0 a2 b2, a1 b1 a3 b3
    const type cd_low = _mm256_unpacklo_pd(c, d), cd_high = _mm256_unpackhi_pd(c, d);
    store(p, _mm256_permute2f128_pd(ab_low, cd_low, 0x20));
    store(p + stride, _mm256_permute2f128_pd(ab_high, cd_high, 0x20));
    store(p + 2 * stride, _mm256_permute2f128_pd(ab_low, cd_low, 0x31));
    store(p + 3 * stride, _mm256_permute2f128_pd(ab_high, cd_high, 0x31));
  }
  static void store_rows(double* p, std::size_t stride, type a, type b) {
    const type low = _mm256_unpacklo_pd(a, b), high = _mm256_unpackhi_pd(a, b);
    _mm_storeu_pd(p, _mm256_castpd256_pd128(low));
    _mm_storeu_pd(p + stride, _mm256_castpd256_pd128(high));
    _mm_storeu_pd(p + 2 * stride, _mm256_extractf128_pd(low, 1));
    _mm_storeu_pd(p + 3 * stride, _mm256_extractf128_pd(high, 1));
  }
};
template <>
struct vec<float> {
  static constexpr std::size_t width = 8;
  static constexpr std::size_t registers = 16;  // on x86-64
  using type = __m256;
  using mask = __m256;
  static type set1(float a) { return _mm256_set1_ps(a); }
  static type load(const float* p) { return _mm256_loadu_ps(p); }
  static void store(float* p, type a) { _mm256_storeu_ps(p, a); }
  static void stream(float* p, type a) { _mm256_stream_ps(p, a); }
#if defined(RTF_SIMD_FMA)
  static type madd(type a, type b, type c) { return _mm256_fmadd_ps(a, b, c); }
#else
  static type madd(type a, type b, type c) {
    type product = _mm256_mul_ps(a, b);
    RTF_SIMD_ROUNDED(product);
    return _mm256_add_ps(product, c);
  }
#endif
  static type mul(type a, type b) {
    type product = _mm256_mul_ps(a, b);
    RTF_SIMD_ROUNDED_PRODUCT(product);
    return product;
  }
  static type div(type a, type b) { return _mm256_div_ps(a, b); }
  static type add(type a, type b) { return _mm256_add_ps(a, b); }
  static type sqrt(type a) { return _mm256_sqrt_ps(a); }
  static mask less(type a, type b) { return _mm256_cmp_ps(a, b, _CMP_LT_OQ); }
  static type select(mask m, type a, type b) { return _mm256_blendv_ps(b, a, m); }
  static mask invalid(type inv_z, type u, type v) {
    return _mm256_cmp_ps(madd(v, _mm256_setzero_ps(), mul(u, _mm256_setzero_ps())), inv_z, _CMP_NLT_UQ);
  }
  static type nan_where(mask m, type a) { return _mm256_or_ps(a, m); }
  static unsigned bits(mask m) { return static_cast<unsigned>(_mm256_movemask_ps(m)); }
  // Points 0-3 in the low 128-bit lanes, 4-7 in the high ones; then the SSE scheme per lane.
  static type halves(const float* low, const float* high) {
    return _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(low)), _mm_loadu_ps(high), 1);
  }
  static void load_xyz(const float* p, type& x, type& y, type& z) {
    const type r0 = halves(p, p + 12), r1 = halves(p + 4, p + 16), r2 = halves(p + 8, p + 20);
    x = _mm256_shuffle_ps(_mm256_shuffle_ps(r0, r0, _MM_SHUFFLE(3, 3, 0, 0)),
                          _mm256_shuffle_ps(r1, r2, _MM_SHUFFLE(1, 1, 2, 2)), _MM_SHUFFLE(2, 0, 2, 0));
    y = _mm256_shuffle_ps(_mm256_shuffle_ps(r0, r1, _MM_SHUFFLE(0, 0, 1, 1)),
                          _mm256_shuffle_ps(r1, r2, _MM_SHUFFLE(2, 2, 3, 3)), _MM_SHUFFLE(2, 0, 2, 0));
    z = _mm256_shuffle_ps(_mm256_shuffle_ps(r0, r1, _MM_SHUFFLE(1, 1, 2, 2)),
                          _mm256_shuffle_ps(r2, r2, _MM_SHUFFLE(3, 3, 0, 0)), _MM_SHUFFLE(2, 0, 2, 0));
  }
  static void store_uv(float* p, type u, type v) {
    const type low = _mm256_unpacklo_ps(u, v), high = _mm256_unpackhi_ps(u, v);  // u0 v0 u1 v1 | u4 v4 u5 v5, ...
    store(p, _mm256_permute2f128_ps(low, high, 0x20));
    store(p + 8, _mm256_permute2f128_ps(low, high, 0x31));
  }
  static void stream_uv(float* p, type u, type v) {
    const type low = _mm256_unpacklo_ps(u, v), high = _mm256_unpackhi_ps(u, v);
    stream(p, _mm256_permute2f128_ps(low, high, 0x20));
    stream(p + 8, _mm256_permute2f128_ps(low, high, 0x31));
  }
  // As vec<double>'s: lane k of a, b, c, d (of a, b) to p + k stride. The unpacks pair lanes
  // k, k + 1 of two inputs within each 128-bit half; the shuffles join the pairs into rows.
  static void store_rows(float* p, std::size_t stride, type a, type b, type c, type d) {
    const type ab_low = _mm256_unpacklo_ps(a, b), ab_high = _mm256_unpackhi_ps(a, b);  // a0 b0 a1 b1 | a4 b4 a5 b5, ...
    const type cd_low = _mm256_unpacklo_ps(c, d), cd_high = _mm256_unpackhi_ps(c, d);
    const type rows[4] = {_mm256_shuffle_ps(ab_low, cd_low, _MM_SHUFFLE(1, 0, 1, 0)),     // rows 0 | 4
                          _mm256_shuffle_ps(ab_low, cd_low, _MM_SHUFFLE(3, 2, 3, 2)),     // rows 1 | 5
                          _mm256_shuffle_ps(ab_high, cd_high, _MM_SHUFFLE(1, 0, 1, 0)),   // rows 2 | 6
                          _mm256_shuffle_ps(ab_high, cd_high, _MM_SHUFFLE(3, 2, 3, 2))};  // rows 3 | 7
    for (std::size_t k = 0; k < 4; ++k) {
      _mm_storeu_ps(p + k * stride, _mm256_castps256_ps128(rows[k]));
      _mm_storeu_ps(p + (k + 4) * stride, _mm256_extractf128_ps(rows[k], 1));
    }
  }
  static void store_rows(float* p, std::size_t stride, type a, type b) {
    const type pairs[2] = {_mm256_unpacklo_ps(a, b), _mm256_unpackhi_ps(a, b)};  // rows 0 1 | 4 5, rows 2 3 | 6 7
    for (std::size_t k = 0; k < 2; ++k) {
      const __m128 low = _mm256_castps256_ps128(pairs[k]), high = _mm256_extractf128_ps(pairs[k], 1);
      _mm_storel_pi(reinterpret_cast<__m64*>(p + 2 * k * stride), low);
      _mm_storeh_pi(reinterpret_cast<__m64*>(p + (2 * k + 1) * stride), low);
      _mm_storel_pi(reinterpret_cast<__m64*>(p + (2 * k + 4) * stride), high);
      _mm_storeh_pi(reinterpret_cast<__m64*>(p + (2 * k + 5) * stride), high);
    }
  }
};
}  // namespace avx
RTF_SIMD_END
#endif

#if defined(RTF_SIMD_X86)
namespace sse2 {
template <class Scalar>
struct vec;
template <>
struct vec<double> {
  static constexpr std::size_t width = 2;
  static constexpr std::size_t registers = 16;  // on x86-64
  using type = __m128d;
  using mask = __m128d;
  static type set1(double a) { return _mm_set1_pd(a); }
  static type load(const double* p) { return _mm_loadu_pd(p); }
  static void store(double* p, type a) { _mm_storeu_pd(p, a); }
  static void stream(double* p, type a) { _mm_stream_pd(p, a); }
#if defined(RTF_SIMD_FMA)
  static type madd(type a, type b, type c) { return _mm_fmadd_pd(a, b, c); }
#else
  static type madd(type a, type b, type c) {
    type product = _mm_mul_pd(a, b);
    RTF_SIMD_ROUNDED(product);
    return _mm_add_pd(product, c);
  }
#endif
  static type mul(type a, type b) {
    type product = _mm_mul_pd(a, b);
    RTF_SIMD_ROUNDED_PRODUCT(product);
    return product;
  }
  static type div(type a, type b) { return _mm_div_pd(a, b); }
  static type add(type a, type b) { return _mm_add_pd(a, b); }
  static type sqrt(type a) { return _mm_sqrt_pd(a); }
  static mask less(type a, type b) { return _mm_cmplt_pd(a, b); }
  static type select(mask m, type a, type b) { return _mm_or_pd(_mm_and_pd(m, a), _mm_andnot_pd(m, b)); }
  static mask invalid(type inv_z, type u, type v) {
    return _mm_cmpnlt_pd(madd(v, _mm_setzero_pd(), mul(u, _mm_setzero_pd())), inv_z);
  }
  static type nan_where(mask m, type a) { return _mm_or_pd(a, m); }
  static unsigned bits(mask m) { return static_cast<unsigned>(_mm_movemask_pd(m)); }
  // r0 = x0 y0, r1 = z0 x1, r2 = y1 z1.
  static void load_xyz(const double* p, type& x, type& y, type& z) {
    const type r0 = load(p), r1 = load(p + 2), r2 = load(p + 4);
    x = _mm_shuffle_pd(r0, r1, 0x2);
    y = _mm_shuffle_pd(r0, r2, 0x1);
    z = _mm_shuffle_pd(r1, r2, 0x2);
  }
  static void store_uv(double* p, type u, type v) {
    store(p, _mm_unpacklo_pd(u, v));
    store(p + 2, _mm_unpackhi_pd(u, v));
  }
  static void stream_uv(double* p, type u, type v) {
    stream(p, _mm_unpacklo_pd(u, v));
    stream(p + 2, _mm_unpackhi_pd(u, v));
  }
};
template <>
struct vec<float> {
  static constexpr std::size_t width = 4;
  static constexpr std::size_t registers = 16;  // on x86-64
  using type = __m128;
  using mask = __m128;
  static type set1(float a) { return _mm_set1_ps(a); }
  static type load(const float* p) { return _mm_loadu_ps(p); }
  static void store(float* p, type a) { _mm_storeu_ps(p, a); }
  static void stream(float* p, type a) { _mm_stream_ps(p, a); }
#if defined(RTF_SIMD_FMA)
  static type madd(type a, type b, type c) { return _mm_fmadd_ps(a, b, c); }
#else
  static type madd(type a, type b, type c) {
    type product = _mm_mul_ps(a, b);
    RTF_SIMD_ROUNDED(product);
    return _mm_add_ps(product, c);
  }
#endif
  static type mul(type a, type b) {
    type product = _mm_mul_ps(a, b);
    RTF_SIMD_ROUNDED_PRODUCT(product);
    return product;
  }
  static type div(type a, type b) { return _mm_div_ps(a, b); }
  static type add(type a, type b) { return _mm_add_ps(a, b); }
  static type sqrt(type a) { return _mm_sqrt_ps(a); }
  static mask less(type a, type b) { return _mm_cmplt_ps(a, b); }
  static type select(mask m, type a, type b) { return _mm_or_ps(_mm_and_ps(m, a), _mm_andnot_ps(m, b)); }
  static mask invalid(type inv_z, type u, type v) {
    return _mm_cmpnlt_ps(madd(v, _mm_setzero_ps(), mul(u, _mm_setzero_ps())), inv_z);
  }
  static type nan_where(mask m, type a) { return _mm_or_ps(a, m); }
  static unsigned bits(mask m) { return static_cast<unsigned>(_mm_movemask_ps(m)); }
  // r0 = x0 y0 z0 x1, r1 = y1 z1 x2 y2, r2 = z2 x3 y3 z3: each coordinate is first
  // gathered in pairs (x0 x0 x1 x1, x2 x2 x3 x3), then the pairs are joined.
  static void load_xyz(const float* p, type& x, type& y, type& z) {
    const type r0 = load(p), r1 = load(p + 4), r2 = load(p + 8);
    x = _mm_shuffle_ps(_mm_shuffle_ps(r0, r0, _MM_SHUFFLE(3, 3, 0, 0)), _mm_shuffle_ps(r1, r2, _MM_SHUFFLE(1, 1, 2, 2)),
                       _MM_SHUFFLE(2, 0, 2, 0));
    y = _mm_shuffle_ps(_mm_shuffle_ps(r0, r1, _MM_SHUFFLE(0, 0, 1, 1)), _mm_shuffle_ps(r1, r2, _MM_SHUFFLE(2, 2, 3, 3)),
                       _MM_SHUFFLE(2, 0, 2, 0));
    z = _mm_shuffle_ps(_mm_shuffle_ps(r0, r1, _MM_SHUFFLE(1, 1, 2, 2)), _mm_shuffle_ps(r2, r2, _MM_SHUFFLE(3, 3, 0, 0)),
                       _MM_SHUFFLE(2, 0, 2, 0));
  }
  static void store_uv(float* p, type u, type v) {
    store(p, _mm_unpacklo_ps(u, v));
    store(p + 4, _mm_unpackhi_ps(u, v));
  }
  static void stream_uv(float* p, type u, type v) {
    stream(p, _mm_unpacklo_ps(u, v));
    stream(p + 4, _mm_unpackhi_ps(u, v));
  }
};
}  // namespace sse2
#endif

namespace scalar {
/// One point at a time, with the vector interface: the kernel for CPUs without a known
/// vector unit, written so that compilers may still vectorize its fixed-size loops.
/// Its arithmetic (set1, madd, mul, div, sqrt, less, select) is the single-point lane's.
template <class Scalar>
struct vec : ScalarLane<Scalar> {
  using ScalarLane<Scalar>::madd;
  static constexpr std::size_t width = 1;
  static constexpr std::size_t registers = 0;  // none: its tiles are left to the compiler
  using type = Scalar;
  using mask = bool;
  static type load(const Scalar* p) { return *p; }
  static void store(Scalar* p, type a) { *p = a; }
  static void stream(Scalar* p, type a) { *p = a; }
  static mask invalid(type inv_z, type u, type v) { return !(madd(v, Scalar(0), u * Scalar(0)) < inv_z); }
  static type nan_where(mask m, type a) { return m ? no_pixel_coordinate<Scalar>() : a; }
  static unsigned bits(mask m) { return m ? 1u : 0u; }
  static void load_xyz(const Scalar* p, type& x, type& y, type& z) {
    x = p[0];
    y = p[1];
    z = p[2];
  }
  static void store_uv(Scalar* p, type u, type v) {
    p[0] = u;
    p[1] = v;
  }
  static void stream_uv(Scalar* p, type u, type v) { store_uv(p, u, v); }
};
}  // namespace scalar

/// The kernels, narrowest first.
enum class Isa { scalar, sse2, avx, avx512 };

inline const char* isa_name(Isa isa) {
#if defined(RTF_SIMD_FMA)
  constexpr bool fma = true;
#else
  constexpr bool fma = false;
#endif
  switch (isa) {
    case Isa::avx512:
      return fma ? "AVX-512F + FMA" : "AVX-512F";
    case Isa::avx:
      return fma ? "AVX + FMA" : "AVX";
    case Isa::sse2:
      return fma ? "SSE2 + FMA" : "SSE2";
    default:
      return "portable C++";
  }
}

/// Whether this build has the kernel for `isa` and this CPU can run it.
inline bool runnable(Isa isa) {
  switch (isa) {
    case Isa::scalar:
      return true;
#if defined(RTF_SIMD_X86)
    case Isa::sse2:
      return true;
#endif
#if defined(RTF_SIMD_HAVE_AVX)
    case Isa::avx:
#if defined(__AVX__)
      return true;
#else
      return __builtin_cpu_supports("avx");
#endif
#endif
#if defined(RTF_SIMD_HAVE_AVX512)
    case Isa::avx512:
#if defined(__AVX512F__)
      return true;
#else
      return __builtin_cpu_supports("avx512f");
#endif
#endif
    default:
      return false;
  }
}

/// The widest kernel this CPU runs, found once.
inline Isa best_isa() {
  static const Isa best = [] {
    for (Isa isa : {Isa::avx512, Isa::avx, Isa::sse2}) {
      if (runnable(isa)) return isa;
    }
    return Isa::scalar;
  }();
  return best;
}

/// Whether the CPU is AMD's, found once: the streamed walk's region count was measured per
/// maker (project_kernel.hpp, default_streamed_regions).
inline bool amd_cpu() {
#if defined(RTF_SIMD_X86) && (defined(__GNUC__) || defined(__clang__))
  static const bool amd = __builtin_cpu_is("amd");
  return amd;
#else
  return false;
#endif
}

/// Orders the streaming stores issued so far before later stores (no-op without x86).
inline void stream_fence() {
#if defined(RTF_SIMD_X86)
  _mm_sfence();
#endif
}

/// Asks for the cache lines of [p, p + bytes) ahead of their use (no-op without x86).
inline void prefetch(const void* p, std::size_t bytes) {
#if defined(RTF_SIMD_X86)
  const char* at = static_cast<const char*>(p);
  for (std::size_t line = 0; line < bytes; line += 64) _mm_prefetch(at + line, _MM_HINT_T0);
#else
  (void)p;
  (void)bytes;
#endif
}

/// Number of set bits (a tile's valid points).
inline std::size_t popcount(std::uint32_t b) {
#if defined(__POPCNT__) && (defined(__GNUC__) || defined(__clang__))
  return static_cast<std::size_t>(__builtin_popcount(b));
#else
  b = b - ((b >> 1) & 0x55555555u);
  b = (b & 0x33333333u) + ((b >> 2) & 0x33333333u);
  b = (b + (b >> 4)) & 0x0F0F0F0Fu;
  return static_cast<std::size_t>((b * 0x01010101u) >> 24);
#endif
}

}  // namespace rtf::detail::simd
