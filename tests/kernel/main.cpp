// tests/kernel/main.cpp: checks that this CPU executes the instructions this build targets
// (77, which ctest reports as skipped, when it does not), then runs Catch (catch_session.cpp).
#include <rtf/camera/detail/simd.hpp>

#include <cstdio>

#include "catch_session.hpp"
#include "instruction_sets.hpp"

int main(int argc, char** argv) {
  if (const char* missing = missing_instructions()) {
    std::printf("skipped: this CPU lacks %s, which this build of the kernel targets\n", missing);
    return 77;
  }
  std::printf("projection kernel: %s on this CPU\n", rtf::detail::simd::isa_name(rtf::detail::simd::best_isa()));
  return run_catch_session(argc, argv);
}
