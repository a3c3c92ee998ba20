# rtf: header-only C++17 rigid-body and camera geometry with compile-time frame tags.
# CMake >= 3.23 builds and installs the library; the workflow presets in
# CMakePresets.json need CMake >= 3.25.
cmake_minimum_required(VERSION 3.23...3.31)

# The one place the version lives. include/rtf/version.hpp is checked against it below.
project(rtf
  VERSION 0.1.0
  DESCRIPTION "Rigid transforms and pinhole cameras on Eigen with compile-time frame tags"
  HOMEPAGE_URL "https://github.com/rtf-geometry/rtf"
  LANGUAGES CXX)

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(rtfDependencies)
include(rtfVersionCheck)

option(RTF_BUILD_TESTS "Build the rtf tests" ${PROJECT_IS_TOP_LEVEL})
option(RTF_BUILD_BENCH "Build the rtf_bench benchmark binary" ${PROJECT_IS_TOP_LEVEL})
option(RTF_BUILD_EXAMPLES "Build the rtf examples" ${PROJECT_IS_TOP_LEVEL})
option(RTF_BUILD_FUZZERS "Build the libFuzzer harnesses of tests/fuzz and their ctest runs (clang++)" OFF)
option(RTF_INSTALL "Generate the rtf install and package-config rules" ${PROJECT_IS_TOP_LEVEL})
option(RTF_ENABLE_OPENMP
  "Split large batched projections across OpenMP threads (rtf::rtf then links OpenMP::OpenMP_CXX)" OFF)
if(DEFINED ENV{RTF_WARNINGS_AS_ERRORS})
  set(_rtf_werror_default "$ENV{RTF_WARNINGS_AS_ERRORS}")
else()
  set(_rtf_werror_default OFF)
endif()
option(RTF_WARNINGS_AS_ERRORS "Treat warnings in rtf's own targets as errors (CI sets this)" ${_rtf_werror_default})

rtf_check_header_version("${PROJECT_SOURCE_DIR}/include/rtf/version.hpp" "${PROJECT_VERSION}")

rtf_require_package(Eigen3
  DEBIAN libeigen3-dev BREW eigen VCPKG eigen3
  WHY "rtf is built on Eigen's fixed-size matrices"
  ARGS NO_MODULE)
if(Eigen3_VERSION VERSION_LESS 3.4)
  message(FATAL_ERROR
    "rtf needs Eigen >= 3.4, found Eigen ${Eigen3_VERSION} at ${Eigen3_DIR}. "
    "Install a newer one (Debian/Ubuntu: libeigen3-dev from bookworm/jammy or later; "
    "Homebrew: eigen; vcpkg: eigen3) and point CMAKE_PREFIX_PATH at it.")
endif()

# The target all_verify_interface_header_sets compiles every public header on its own (the
# test presets build it); set before add_library, which reads it. -D...=OFF skips it.
if(PROJECT_IS_TOP_LEVEL AND NOT DEFINED CMAKE_VERIFY_INTERFACE_HEADER_SETS)
  set(CMAKE_VERIFY_INTERFACE_HEADER_SETS ON)
endif()
add_library(rtf INTERFACE)
add_library(rtf::rtf ALIAS rtf)
target_compile_features(rtf INTERFACE cxx_std_17)
target_link_libraries(rtf INTERFACE Eigen3::Eigen)
if(RTF_ENABLE_OPENMP)
  rtf_require_package(OpenMP
    DEBIAN "libgomp1 (g++) or libomp-dev (clang++)" BREW libomp VCPKG "(the compiler's own)"
    WHY "RTF_ENABLE_OPENMP splits batched projections across OpenMP threads"
    ARGS COMPONENTS CXX)
  target_link_libraries(rtf INTERFACE OpenMP::OpenMP_CXX)
  target_compile_definitions(rtf INTERFACE RTF_ENABLE_OPENMP)
endif()
file(GLOB_RECURSE _rtf_headers CONFIGURE_DEPENDS
  RELATIVE "${PROJECT_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}/include/rtf/*.hpp")
# The optional headers need a library rtf itself does not (rtf/ceres.hpp: Ceres;
# rtf/interop/ros.hpp: ROS's geometry_msgs; rtf/interop/opencv.hpp: OpenCV; rtf/fmt.hpp: fmt);
# they are installed with the others but left out of the self-containment check, which their
# own tests make where the library is found.
set(_rtf_optional_headers include/rtf/ceres.hpp include/rtf/interop/ros.hpp include/rtf/interop/opencv.hpp
  include/rtf/fmt.hpp)
list(REMOVE_ITEM _rtf_headers ${_rtf_optional_headers})
target_sources(rtf INTERFACE
  FILE_SET HEADERS
  BASE_DIRS include
  FILES ${_rtf_headers}
  FILE_SET optional_headers TYPE HEADERS
  BASE_DIRS include
  FILES ${_rtf_optional_headers})
set_target_properties(rtf PROPERTIES INTERFACE_HEADER_SETS_TO_VERIFY HEADERS)

if(RTF_BUILD_TESTS OR RTF_BUILD_BENCH OR RTF_BUILD_EXAMPLES)
  include(rtfWarnings)
endif()

if(RTF_INSTALL)
  include(rtfInstall)
endif()

if(RTF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RTF_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(RTF_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(RTF_BUILD_FUZZERS)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()

if(RTF_BUILD_BENCH OR RTF_BUILD_EXAMPLES)
  # `run_bench`: what the bench preset runs after building: rtf_bench, then every example.
  set(_rtf_run_commands)
  if(RTF_BUILD_BENCH)
    list(APPEND _rtf_run_commands COMMAND $<TARGET_FILE:rtf_bench> ${RTF_BENCH_ARGS})
  endif()
  if(RTF_BUILD_EXAMPLES)
    foreach(_example IN LISTS RTF_EXAMPLES)
      list(APPEND _rtf_run_commands
        COMMAND ${CMAKE_COMMAND} -E echo "== example ${_example}"
        COMMAND $<TARGET_FILE:${_example}>)
    endforeach()
  endif()
  add_custom_target(run_bench ${_rtf_run_commands} USES_TERMINAL VERBATIM
    COMMENT "Running rtf_bench and the examples")
endif()
