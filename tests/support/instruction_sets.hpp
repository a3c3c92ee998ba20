// tests/support/instruction_sets.hpp: whether this CPU executes the instructions a test build
// targets, for the tests built once per instruction set (tests/kernel, tests/rotation_product,
// tests/tree_rows).
#pragma once

/// The first instruction-set extension this build needs that the CPU lacks, or nullptr.
inline const char* missing_instructions() {
#if defined(__GNUC__) || defined(__clang__)
#if defined(__AVX512F__)
  if (!__builtin_cpu_supports("avx512f")) return "AVX-512F";
#endif
#if defined(__AVX512DQ__)
  if (!__builtin_cpu_supports("avx512dq")) return "AVX-512DQ";
#endif
#if defined(__AVX2__)
  if (!__builtin_cpu_supports("avx2")) return "AVX2";
#endif
#if defined(__AVX__)
  if (!__builtin_cpu_supports("avx")) return "AVX";
#endif
#if defined(__FMA__)
  if (!__builtin_cpu_supports("fma")) return "FMA";
#endif
#endif
  return nullptr;
}
