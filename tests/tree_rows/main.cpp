// tests/tree_rows/main.cpp: checks that this CPU executes AVX-512F and DQ (77, which ctest
// reports as skipped, when it does not) and that this build reads a frame tree's runs of eight
// lanes as vectors, then runs Catch (catch_session.cpp) on the frame-tree tests.
#include <rtf/tree/history.hpp>

#include <cstdio>

#include "catch_session.hpp"
#include "instruction_sets.hpp"

static_assert(rtf::detail::TransformHistory<double>::reads_rows_as_vectors,
              "rtf tests: the avx512 build of the frame-tree tests must read slots as vectors");
static_assert(!rtf::detail::TransformHistory<float>::reads_rows_as_vectors,
              "rtf tests: slots of floats are read value by value");

int main(int argc, char** argv) {
  if (const char* missing = missing_instructions()) {
    std::printf("skipped: this CPU lacks %s, which this build of the frame-tree tests targets\n", missing);
    return 77;
  }
  return run_catch_session(argc, argv);
}
