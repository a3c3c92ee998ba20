// rtf/camera/detail/simd.hpp: the few vector operations the projection kernel needs, on
// x86 SSE2 (every x86-64 CPU) and AVX when the compiler targets it; absent elsewhere, where
// the kernel's portable loop is used instead.
#pragma once

#include <cstddef>
#include <cstdint>

#if defined(__AVX__)
#include <immintrin.h>
#define RTF_SIMD_AVX 1
#elif defined(__SSE2__) || defined(_M_X64) || (defined(_M_IX86_FP) && _M_IX86_FP >= 2)
#include <emmintrin.h>
#define RTF_SIMD_SSE2 1
#endif

namespace rtf::detail::simd {

/// vec<Scalar> is undefined where no vector unit is known; `available` says which.
template <class Scalar>
struct vec {
  static constexpr bool available = false;
};

#if defined(RTF_SIMD_AVX)
template <>
struct vec<double> {
  static constexpr bool available = true;
  static constexpr std::size_t width = 4;
  static constexpr std::size_t alignment = 32;
  using type = __m256d;
  static type set1(double a) { return _mm256_set1_pd(a); }
  static type load(const double* p) { return _mm256_loadu_pd(p); }
  static void store(double* p, type a) { _mm256_storeu_pd(p, a); }
  static void stream(double* p, type a) { _mm256_stream_pd(p, a); }
  static type add(type a, type b) { return _mm256_add_pd(a, b); }
  static type mul(type a, type b) { return _mm256_mul_pd(a, b); }
  static type div(type a, type b) { return _mm256_div_pd(a, b); }
  static type greater(type a, type b) { return _mm256_cmp_pd(a, b, _CMP_GT_OQ); }
  static type less_equal(type a, type b) { return _mm256_cmp_pd(a, b, _CMP_LE_OQ); }
  static type bit_and(type a, type b) { return _mm256_and_pd(a, b); }
  static type and_not(type a, type b) { return _mm256_andnot_pd(a, b); }  // ~a & b
  static type bit_or(type a, type b) { return _mm256_or_pd(a, b); }
  static int mask(type a) { return _mm256_movemask_pd(a); }
};
template <>
struct vec<float> {
  static constexpr bool available = true;
  static constexpr std::size_t width = 8;
  static constexpr std::size_t alignment = 32;
  using type = __m256;
  static type set1(float a) { return _mm256_set1_ps(a); }
  static type load(const float* p) { return _mm256_loadu_ps(p); }
  static void store(float* p, type a) { _mm256_storeu_ps(p, a); }
  static void stream(float* p, type a) { _mm256_stream_ps(p, a); }
  static type add(type a, type b) { return _mm256_add_ps(a, b); }
  static type mul(type a, type b) { return _mm256_mul_ps(a, b); }
  static type div(type a, type b) { return _mm256_div_ps(a, b); }
  static type greater(type a, type b) { return _mm256_cmp_ps(a, b, _CMP_GT_OQ); }
  static type less_equal(type a, type b) { return _mm256_cmp_ps(a, b, _CMP_LE_OQ); }
  static type bit_and(type a, type b) { return _mm256_and_ps(a, b); }
  static type and_not(type a, type b) { return _mm256_andnot_ps(a, b); }
  static type bit_or(type a, type b) { return _mm256_or_ps(a, b); }
  static int mask(type a) { return _mm256_movemask_ps(a); }
};
#elif defined(RTF_SIMD_SSE2)
template <>
struct vec<double> {
  static constexpr bool available = true;
  static constexpr std::size_t width = 2;
  static constexpr std::size_t alignment = 16;
  using type = __m128d;
  static type set1(double a) { return _mm_set1_pd(a); }
  static type load(const double* p) { return _mm_loadu_pd(p); }
  static void store(double* p, type a) { _mm_storeu_pd(p, a); }
  static void stream(double* p, type a) { _mm_stream_pd(p, a); }
  static type add(type a, type b) { return _mm_add_pd(a, b); }
  static type mul(type a, type b) { return _mm_mul_pd(a, b); }
  static type div(type a, type b) { return _mm_div_pd(a, b); }
  static type greater(type a, type b) { return _mm_cmpgt_pd(a, b); }
  static type less_equal(type a, type b) { return _mm_cmple_pd(a, b); }
  static type bit_and(type a, type b) { return _mm_and_pd(a, b); }
  static type and_not(type a, type b) { return _mm_andnot_pd(a, b); }
  static type bit_or(type a, type b) { return _mm_or_pd(a, b); }
  static int mask(type a) { return _mm_movemask_pd(a); }
};
template <>
struct vec<float> {
  static constexpr bool available = true;
  static constexpr std::size_t width = 4;
  static constexpr std::size_t alignment = 16;
  using type = __m128;
  static type set1(float a) { return _mm_set1_ps(a); }
  static type load(const float* p) { return _mm_loadu_ps(p); }
  static void store(float* p, type a) { _mm_storeu_ps(p, a); }
  static void stream(float* p, type a) { _mm_stream_ps(p, a); }
  static type add(type a, type b) { return _mm_add_ps(a, b); }
  static type mul(type a, type b) { return _mm_mul_ps(a, b); }
  static type div(type a, type b) { return _mm_div_ps(a, b); }
  static type greater(type a, type b) { return _mm_cmpgt_ps(a, b); }
  static type less_equal(type a, type b) { return _mm_cmple_ps(a, b); }
  static type bit_and(type a, type b) { return _mm_and_ps(a, b); }
  static type and_not(type a, type b) { return _mm_andnot_ps(a, b); }
  static type bit_or(type a, type b) { return _mm_or_ps(a, b); }
  static int mask(type a) { return _mm_movemask_ps(a); }
};
#endif

/// Bits set in an 8-bit lane mask.
inline std::size_t popcount8(int m) {
  std::size_t c = 0;
  for (int i = 0; i < 8; ++i) c += static_cast<std::size_t>((m >> i) & 1);
  return c;
}

}  // namespace rtf::detail::simd
