# Examples: small programs a user copies from. Each is built, run by the bench preset
# (target run_bench) and registered as a test that checks its output.
set(RTF_EXAMPLES)

# rtf_add_example(<name> EXPECT <regex>): examples/<name>.cpp; the test passes when the
# program exits 0 and its output matches <regex>.
function(rtf_add_example name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "EXPECT" "")
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE rtf::rtf rtf_warnings)
  if(RTF_BUILD_TESTS)
    add_test(NAME "example: ${name}" COMMAND ${name})
    # (A pass expression makes ctest ignore the exit code, so failures must print.)
    set_tests_properties("example: ${name}" PROPERTIES
      PASS_REGULAR_EXPRESSION "${arg_EXPECT}" FAIL_REGULAR_EXPRESSION "MISMATCH|FAILED")
  endif()
  set(RTF_EXAMPLES ${RTF_EXAMPLES} ${name} PARENT_SCOPE)
endfunction()

rtf_add_example(quickstart EXPECT "tool tip in World: Point<World>\\(1\\.5, 0\\.5, 1\\)")
rtf_add_example(robot_arm EXPECT "forward kinematics agree")
rtf_add_example(interop EXPECT "interop ok")

rtf_add_example(lecture_walkthrough EXPECT "lecture walkthrough: all [0-9]+ checks match the lecture")
rtf_add_example(camera_rig EXPECT "camera rig ok")
rtf_add_example(sensor_rig EXPECT "sensor rig ok")
rtf_add_example(perturbations EXPECT "perturbations ok")
rtf_add_example(pose_refinement EXPECT "pose refinement converged")

# autodiff needs ceres::Jet (header only; Debian/Ubuntu: libceres-dev).
find_path(RTF_CERES_INCLUDE_DIR ceres/jet.h)
if(RTF_CERES_INCLUDE_DIR)
  rtf_add_example(autodiff EXPECT "autodiff and analytic Jacobians agree")
  target_include_directories(autodiff SYSTEM PRIVATE "${RTF_CERES_INCLUDE_DIR}")
else()
  message(STATUS "rtf: ceres/jet.h not found; the autodiff example is not built")
endif()

# pose_graph needs the Ceres solver (Debian/Ubuntu: libceres-dev) and rtf/ceres.hpp.
find_package(Ceres 2.1 QUIET)
if(Ceres_FOUND)
  rtf_add_example(pose_graph EXPECT "pose graph: the three solutions agree")
  target_link_libraries(pose_graph PRIVATE Ceres::ceres)
else()
  message(STATUS "rtf: Ceres 2.1 not found; the pose_graph example is not built")
endif()

set(RTF_EXAMPLES ${RTF_EXAMPLES} PARENT_SCOPE)

# The test preset builds at -O0, where g++ inlines nothing and so reports nothing that only
# optimized code shows (-Warray-bounds once Eigen's vectorized loops are inlined into rtf's). The
# examples that stack twists and pass through the Ceres manifold compile a second time, not
# linked, as the bench preset would build them on an AVX2 machine (-O3, AVX2, FMA), so that a
# warning rtf's headers would give a user's optimized build fails CI's build (-Werror) too.
if(RTF_BUILD_TESTS AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  # The check tests/kernel makes for its avx2 build (a cached result: not compiled again).
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag("-mavx2 -mfma" RTF_COMPILER_HAS_AVX2)
  if(RTF_COMPILER_HAS_AVX2)
    add_library(rtf_examples_optimized OBJECT perturbations.cpp pose_refinement.cpp)
    target_link_libraries(rtf_examples_optimized PRIVATE rtf::rtf rtf_warnings)
    target_compile_options(rtf_examples_optimized PRIVATE -O3 -mavx2 -mfma)
    if(TARGET pose_graph)
      target_sources(rtf_examples_optimized PRIVATE pose_graph.cpp)
      target_link_libraries(rtf_examples_optimized PRIVATE Ceres::ceres)
    endif()
  endif()
endif()
