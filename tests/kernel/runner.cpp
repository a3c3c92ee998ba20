// tests/kernel/runner.cpp: Catch's session, compiled once for every build of the kernel test
// (the Catch runner is the slowest file to compile; the builds differ only in the kernel).
#if RTF_CATCH2_MAJOR == 3
#include <catch2/catch_session.hpp>
#else
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>
#endif

#include "runner.hpp"

int rtf_kernel_test_run(int argc, char** argv) { return Catch::Session().run(argc, argv); }
