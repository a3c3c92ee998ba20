// tests/kernel/runner.hpp: the Catch session of runner.cpp, shared by every kernel build.
#pragma once

/// Runs the test cases linked into this executable with Catch's command line; its exit code.
int rtf_kernel_test_run(int argc, char** argv);
