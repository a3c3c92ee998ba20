# Compile-fail tests. Each snippet opens with one or more lines
#     // expect: <text>
# and the test passes only if compiling it fails AND every <text> appears in the
# compiler's output. A snippet whose first expectation is `// expect: compiles` is a
# control: it must compile cleanly. harness/ holds snippets that break those rules on
# purpose; their tests are marked WILL_FAIL, so the suite proves the harness can fail.

get_target_property(_eigen_includes Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
if(DEFINED CMAKE_CXX_STANDARD)
  set(_std ${CMAKE_CXX_STANDARD})
else()
  set(_std 17)
endif()

# <rtf/rtf.hpp> is precompiled once per test run, by a fixture every snippet requires (see
# run_snippet.cmake): built by ctest rather than by the build, it can never be older than the
# headers the snippets are run against.
set(_pch_dir "${CMAKE_CURRENT_BINARY_DIR}/pch")
set(_snippet_arguments
  "-DCXX=${CMAKE_CXX_COMPILER}"
  "-DCXX_ID=${CMAKE_CXX_COMPILER_ID}"
  "-DCXX_STANDARD=${_std}"
  "-DINCLUDE_DIRS=${PROJECT_SOURCE_DIR}/include"
  "-DSYSTEM_INCLUDE_DIRS=${_eigen_includes}"
  "-DPCH_DIR=${_pch_dir}")
add_test(NAME "compile_fail: precompile <rtf/rtf.hpp>"
  COMMAND ${CMAKE_COMMAND} ${_snippet_arguments} -DPRECOMPILE=ON -P "${CMAKE_CURRENT_SOURCE_DIR}/run_snippet.cmake")
set_tests_properties("compile_fail: precompile <rtf/rtf.hpp>" PROPERTIES FIXTURES_SETUP rtf_precompiled_header)

function(rtf_add_compile_fail_test source)
  cmake_parse_arguments(PARSE_ARGV 1 arg "WILL_FAIL" "" "")
  get_filename_component(_name "${source}" NAME_WE)
  get_filename_component(_dir "${source}" DIRECTORY)
  get_filename_component(_dir "${_dir}" NAME)
  if(_dir STREQUAL "harness")
    set(_name "harness_${_name}")
  endif()
  add_test(NAME "compile_fail: ${_name}"
    COMMAND ${CMAKE_COMMAND} ${_snippet_arguments} "-DSOURCE=${source}" -P "${CMAKE_CURRENT_SOURCE_DIR}/run_snippet.cmake")
  set_tests_properties("compile_fail: ${_name}" PROPERTIES FIXTURES_REQUIRED rtf_precompiled_header)
  if(arg_WILL_FAIL)
    set_tests_properties("compile_fail: ${_name}" PROPERTIES WILL_FAIL TRUE)
  endif()
endfunction()

file(GLOB _snippets CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
foreach(_snippet IN LISTS _snippets)
  rtf_add_compile_fail_test("${_snippet}")
endforeach()

file(GLOB _harness_snippets CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/harness/*.cpp")
foreach(_snippet IN LISTS _harness_snippets)
  rtf_add_compile_fail_test("${_snippet}" WILL_FAIL)
endforeach()
