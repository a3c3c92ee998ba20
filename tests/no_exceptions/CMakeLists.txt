# rtf with exceptions disabled: tests/no_exceptions/main.cpp built with -fno-exceptions (g++,
# clang++), run in each of its modes by run_mode.cmake, which checks the exit status and
# the message. CI covers it with g++ (the README's test command) and clang++ (ci-clang).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  return()
endif()

add_executable(rtf_no_exceptions main.cpp)
target_link_libraries(rtf_no_exceptions PRIVATE rtf::rtf rtf_warnings)
target_compile_options(rtf_no_exceptions PRIVATE -fno-exceptions)
target_include_directories(rtf_no_exceptions PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../support")

function(rtf_add_no_exceptions_test name mode expected_result expected_output)
  add_test(NAME "no exceptions: ${name}"
    COMMAND ${CMAKE_COMMAND}
      "-DPROGRAM=$<TARGET_FILE:rtf_no_exceptions>" "-DMODE=${mode}"
      "-DEXPECTED_RESULT=${expected_result}" "-DEXPECTED_OUTPUT=${expected_output}"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/run_mode.cmake")
endfunction()

rtf_add_no_exceptions_test("every try_ factory answers as with exceptions" try 0
  "every try_ check passed")
rtf_add_no_exceptions_test("a failed check prints its message and aborts by default" default abort
  "rtf: rtf::Rotation::from_matrix: .*not orthonormal")
rtf_add_no_exceptions_test("set_error_handler installs the handler a failed check calls" custom 42
  "custom handler: rtf::Transform::from_matrix: last row")
rtf_add_no_exceptions_test("a handler that returns is followed by abort" returning abort
  "returning handler: rtf::Rotation::from_matrix")
rtf_add_no_exceptions_test("set_error_handler(nullptr) restores the default" reset 0 "")
