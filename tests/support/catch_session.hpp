// tests/support/catch_session.hpp: the Catch session of catch_session.cpp, shared by the
// tests built once per instruction set.
#pragma once

/// Runs the test cases linked into this executable with Catch's command line; its exit code.
int run_catch_session(int argc, char** argv);
