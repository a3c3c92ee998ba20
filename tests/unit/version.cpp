// Tests for rtf/version.hpp.
#include <rtf/version.hpp>

#include "catch.hpp"

TEST_CASE("version: the integer encodes the three macros") {
  STATIC_REQUIRE(rtf::version == RTF_VERSION_MAJOR * 10000 + RTF_VERSION_MINOR * 100 + RTF_VERSION_PATCH);
  STATIC_REQUIRE(RTF_VERSION_MINOR < 100);
  STATIC_REQUIRE(RTF_VERSION_PATCH < 100);
}
