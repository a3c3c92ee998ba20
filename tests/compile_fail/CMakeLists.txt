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

function(rtf_add_compile_fail_test source)
  cmake_parse_arguments(PARSE_ARGV 1 arg "WILL_FAIL" "" "")
  get_filename_component(_name "${source}" NAME_WE)
  get_filename_component(_dir "${source}" DIRECTORY)
  get_filename_component(_dir "${_dir}" NAME)
  if(_dir STREQUAL "harness")
    set(_name "harness_${_name}")
  endif()
  add_test(NAME "compile_fail: ${_name}"
    COMMAND ${CMAKE_COMMAND}
      "-DCXX=${CMAKE_CXX_COMPILER}"
      "-DCXX_STANDARD=${_std}"
      "-DINCLUDE_DIRS=${PROJECT_SOURCE_DIR}/include"
      "-DSYSTEM_INCLUDE_DIRS=${_eigen_includes}"
      "-DSOURCE=${source}"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/run_snippet.cmake")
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
