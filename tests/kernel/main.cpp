// tests/kernel/main.cpp: checks that this CPU executes the instructions this build targets
// (77, which ctest reports as skipped, when it does not), then runs Catch (runner.cpp).
#include <rtf/camera/detail/simd.hpp>

#include <cstdio>

#include "runner.hpp"

namespace {
// The first instruction-set extension this build needs that the CPU lacks, or nullptr.
const char* missing_instructions() {
#if defined(__GNUC__) || defined(__clang__)
#if defined(__AVX512F__)
  if (!__builtin_cpu_supports("avx512f")) return "AVX-512F";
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
}  // namespace

int main(int argc, char** argv) {
  if (const char* missing = missing_instructions()) {
    std::printf("skipped: this CPU lacks %s, which this build of the kernel targets\n", missing);
    return 77;
  }
  std::printf("projection kernel: %s on this CPU\n", rtf::detail::simd::isa_name(rtf::detail::simd::best_isa()));
  return rtf_kernel_test_run(argc, argv);
}
