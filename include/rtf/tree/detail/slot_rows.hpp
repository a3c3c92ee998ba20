// rtf/tree/detail/slot_rows.hpp: the entries of eight histories, one 64-byte slot each (a
// stamp and a pose of doubles), turned into eight vectors of one component each: the
// transposition that puts the entries around a stamp of a run of dynamic edges into the
// lanes they are interpolated in (rtf/tree/history.hpp), in AVX-512 registers instead of
// through scalar copies.
//
// Only where the build targets AVX-512F and DQ (the unsigned 64-bit conversions), and not
// under ThreadSanitizer: a slot is read as one vector, outside std::atomic, while the writer
// may be storing into it. The seqlock discards such a read (its counter changed), as it does
// a torn read of the atomics; ThreadSanitizer would report the race it cannot know is
// discarded, so its builds read every value through the atomics.
#pragma once

// ThreadSanitizer: g++ defines __SANITIZE_THREAD__, clang answers __has_feature.
#if defined(__SANITIZE_THREAD__)
#define RTF_DETAIL_THREAD_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define RTF_DETAIL_THREAD_SANITIZER 1
#endif
#endif

#if !defined(RTF_TREE_VECTOR_ROWS)
#if defined(__AVX512F__) && defined(__AVX512DQ__) && !defined(RTF_DISABLE_SIMD) && !defined(RTF_DETAIL_THREAD_SANITIZER)
#define RTF_TREE_VECTOR_ROWS 1
#else
#define RTF_TREE_VECTOR_ROWS 0
#endif
#endif

#if RTF_TREE_VECTOR_ROWS
#include <immintrin.h>

#include "rtf/detail/attributes.hpp"

namespace rtf::detail {

/// Rows r[0..7] of eight doubles to columns, in place: r[c][k] becomes the old r[k][c]. Three
/// steps of eight two-source shuffles: pairs of rows interleaved (unpack), then pairs of
/// 128-bit blocks and of 256-bit halves gathered (permutex2var, indices 0..7 from the first
/// source and 8..15 from the second).
RTF_ALWAYS_INLINE void transpose_rows(__m512d (&r)[8]) noexcept {
  // The masked unpacks with every lane set: g++ 12's _mm512_unpacklo_pd reads an undefined
  // vector and warns (-Wuninitialized) wherever it is inlined.
  const __mmask8 every_lane = 0xFF;
  __m512d pairs[8];  // pairs[2i] = r2i[0] r2i+1[0] r2i[2] r2i+1[2] ..., pairs[2i + 1] the odd columns
  for (int i = 0; i < 4; ++i) {
    pairs[2 * i] = _mm512_mask_unpacklo_pd(r[2 * i], every_lane, r[2 * i], r[2 * i + 1]);
    pairs[2 * i + 1] = _mm512_mask_unpackhi_pd(r[2 * i], every_lane, r[2 * i], r[2 * i + 1]);
  }
  // quads[4i + j]: columns j and j + 4 of rows 4i..4i+3 (j = 0..3), each in one half.
  const __m512i low_blocks = _mm512_set_epi64(13, 12, 5, 4, 9, 8, 1, 0);
  const __m512i high_blocks = _mm512_set_epi64(15, 14, 7, 6, 11, 10, 3, 2);
  __m512d quads[8];
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      quads[4 * i + j] = _mm512_permutex2var_pd(pairs[4 * i + j], low_blocks, pairs[4 * i + 2 + j]);
      quads[4 * i + 2 + j] = _mm512_permutex2var_pd(pairs[4 * i + j], high_blocks, pairs[4 * i + 2 + j]);
    }
  }
  const __m512i low_halves = _mm512_set_epi64(11, 10, 9, 8, 3, 2, 1, 0);
  const __m512i high_halves = _mm512_set_epi64(15, 14, 13, 12, 7, 6, 5, 4);
  for (int j = 0; j < 4; ++j) {
    r[j] = _mm512_permutex2var_pd(quads[j], low_halves, quads[4 + j]);
    r[4 + j] = _mm512_permutex2var_pd(quads[j], high_halves, quads[4 + j]);
  }
}

}  // namespace rtf::detail
#endif
