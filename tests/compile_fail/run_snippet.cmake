# Runs one compile-fail snippet (see CMakeLists.txt next to this file).
# Inputs: CXX, CXX_STANDARD, INCLUDE_DIRS, SYSTEM_INCLUDE_DIRS, SOURCE.
file(STRINGS "${SOURCE}" _expect_lines REGEX "^// expect: ")
if(NOT _expect_lines)
  message(FATAL_ERROR "${SOURCE}: no `// expect: ` line; every snippet must declare its outcome")
endif()
set(_expected)
foreach(_line IN LISTS _expect_lines)
  string(REGEX REPLACE "^// expect: " "" _text "${_line}")
  list(APPEND _expected "${_text}")
endforeach()
list(GET _expected 0 _first)

set(_args "-std=c++${CXX_STANDARD}" -fsyntax-only -fdiagnostics-color=never)
foreach(_dir IN LISTS INCLUDE_DIRS)
  list(APPEND _args "-I${_dir}")
endforeach()
foreach(_dir IN LISTS SYSTEM_INCLUDE_DIRS)
  list(APPEND _args -isystem "${_dir}")
endforeach()

# LC_ALL=C: plain ASCII quotes in diagnostics, so expectations match on any machine.
execute_process(
  COMMAND ${CMAKE_COMMAND} -E env LC_ALL=C "${CXX}" ${_args} "${SOURCE}"
  RESULT_VARIABLE _rc
  OUTPUT_VARIABLE _out
  ERROR_VARIABLE _out)

if(_first STREQUAL "compiles")
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "control snippet ${SOURCE} must compile but did not:\n${_out}")
  endif()
  message(STATUS "control snippet compiles, as it must")
  return()
endif()

if(_rc EQUAL 0)
  message(FATAL_ERROR "${SOURCE} compiled, but it must not (expected: ${_expected})")
endif()
foreach(_text IN LISTS _expected)
  string(FIND "${_out}" "${_text}" _at)
  if(_at EQUAL -1)
    message(FATAL_ERROR
      "${SOURCE} failed to compile, but the diagnostic lacks the expected text\n"
      "  \"${_text}\"\ncompiler output:\n${_out}")
  endif()
endforeach()
message(STATUS "failed to compile with the expected diagnostic")
