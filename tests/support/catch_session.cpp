// tests/support/catch_session.cpp: Catch's session, compiled once for every build of the tests
// built once per instruction set (the Catch runner is the slowest file to compile; the builds
// differ only in the code under test).
#if RTF_CATCH2_MAJOR == 3
#include <catch2/catch_session.hpp>
#else
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>
#endif

#include "catch_session.hpp"

int run_catch_session(int argc, char** argv) { return Catch::Session().run(argc, argv); }
