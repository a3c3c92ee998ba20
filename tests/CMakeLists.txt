# rtf tests: Catch2 unit and property tests, compile-fail snippets, consumer packages.

# Catch2 v3 when available, else v2 (Debian/Ubuntu ship 2.13); tests/support/catch.hpp
# hides the difference so every test is written once.
find_package(Catch2 3 QUIET)
if(Catch2_FOUND)
  set(RTF_CATCH2_MAJOR 3)
else()
  rtf_require_package(Catch2
    DEBIAN catch2 BREW catch2 VCPKG catch2
    WHY "rtf's tests are written with Catch2 (v3, or v2.13)")
  set(RTF_CATCH2_MAJOR 2)
endif()
message(STATUS "rtf: tests use Catch2 ${Catch2_VERSION}")
list(APPEND CMAKE_MODULE_PATH "${Catch2_DIR}")
include(Catch)

# ceres::Jet is the autodiff scalar the scalar-genericity tests run with when Ceres is
# present (Debian/Ubuntu: libceres-dev); a small dual number in tests/support covers the
# same ground without it.
find_path(RTF_CERES_INCLUDE_DIR ceres/jet.h)

# rtf_test_common: tests/support and Catch2 without a main; rtf_test_support adds Catch's main.
add_library(rtf_test_common INTERFACE)
target_include_directories(rtf_test_common INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/support")
target_compile_definitions(rtf_test_common INTERFACE
  RTF_CATCH2_MAJOR=${RTF_CATCH2_MAJOR}
  RTF_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_link_libraries(rtf_test_common INTERFACE rtf::rtf rtf_warnings Catch2::Catch2)
if(RTF_CERES_INCLUDE_DIR)
  target_include_directories(rtf_test_common SYSTEM INTERFACE "${RTF_CERES_INCLUDE_DIR}")
  target_compile_definitions(rtf_test_common INTERFACE RTF_HAVE_CERES_JET=1)
endif()
add_library(rtf_test_support INTERFACE)
target_link_libraries(rtf_test_support INTERFACE rtf_test_common Catch2::Catch2WithMain)

add_subdirectory(concurrency)
option(RTF_ONLY_CONCURRENCY_TESTS "Build only the tests of tests/concurrency (the ThreadSanitizer preset)" OFF)
if(RTF_ONLY_CONCURRENCY_TESTS)
  return()
endif()

# One executable per folder; each test case becomes its own ctest test. The files are compiled
# several to a compiler run (CMake's unity build): each instantiates much the same rtf, Eigen and
# Catch templates, which an unoptimized build would otherwise compile again for every object.
# The batches are as large as keeps a compiler run within about 2 GB (the property tests are
# heavier per file).
option(RTF_UNITY_TESTS "Compile the unit, property and kernel tests several files to a compiler run" ON)
set(_batch_unit 8)
set(_batch_property 3)
# With Ninja, at most two such runs at a time (the pool rtf_test_batches): on a machine with
# two cores Ninja runs three jobs, and three of these would need 6 GB.
set_property(GLOBAL APPEND PROPERTY JOB_POOLS rtf_test_batches=2)
foreach(_kind unit property)
  file(GLOB _sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${_kind}/*.cpp")
  add_executable(rtf_${_kind}_tests ${_sources})
  target_link_libraries(rtf_${_kind}_tests PRIVATE rtf_test_support)
  set_target_properties(rtf_${_kind}_tests PROPERTIES UNITY_BUILD ${RTF_UNITY_TESTS}
                        UNITY_BUILD_BATCH_SIZE ${_batch_${_kind}} JOB_POOL_COMPILE rtf_test_batches)
  catch_discover_tests(rtf_${_kind}_tests)
endforeach()
# The lecture's closed-form formulas live with the lecture walkthrough example.
target_include_directories(rtf_unit_tests PRIVATE "${PROJECT_SOURCE_DIR}/examples")

# Catch's session, compiled once and linked into every test built once per instruction set.
add_library(rtf_catch_session OBJECT support/catch_session.cpp)
target_link_libraries(rtf_catch_session PRIVATE rtf_test_common)
add_subdirectory(kernel)
add_subdirectory(rotation_product)
add_subdirectory(ceres)
add_subdirectory(peers)
# After peers: it builds the cross-check against tf2 again when peers found tf2.
add_subdirectory(tree_rows)
add_subdirectory(layering)
add_subdirectory(readme)
# The compile-fail snippets are compiled without the build's flags (only the compiler and the
# standard matter to a diagnostic), so a configuration that differs from another only in its
# flags, such as the sanitizer build, can leave them out.
option(RTF_COMPILE_FAIL_TESTS "Run the compile-fail tests of rtf's compile-time diagnostics" ON)
if(RTF_COMPILE_FAIL_TESTS)
  add_subdirectory(compile_fail)
endif()
add_subdirectory(no_exceptions)
# The consumer tests install rtf, so they need its install rules.
if(RTF_INSTALL)
  add_subdirectory(package)
endif()
