# Runs one compile-fail snippet (see CMakeLists.txt next to this file), or, given PRECOMPILE,
# precompiles <rtf/rtf.hpp> for the snippets that open with it.
# Inputs: CXX, CXX_ID (GNU, Clang or other), CXX_STANDARD, INCLUDE_DIRS, SYSTEM_INCLUDE_DIRS,
# PCH_DIR, and SOURCE (a snippet) or PRECOMPILE (any value).
#
# The precompiled header takes the parse of <rtf/rtf.hpp> (about 1.3 s of the 1.5 s a snippet
# takes g++, 1.5 of 2.4 s for clang) out of every snippet. It changes no diagnostic: the
# snippet compiles the same header, with the same flags, only loaded instead of parsed. g++
# finds PCH_DIR/rtf/rtf.hpp.gch itself, ahead of the header, when <rtf/rtf.hpp> is the
# snippet's first include (and ignores it otherwise); clang loads PCH_DIR/rtf.pch when told
# to, so it is told only for the snippets whose first include is <rtf/rtf.hpp>.
set(_args "-std=c++${CXX_STANDARD}" -fdiagnostics-color=never)
foreach(_dir IN LISTS INCLUDE_DIRS)
  list(APPEND _args "-I${_dir}")
endforeach()
foreach(_dir IN LISTS SYSTEM_INCLUDE_DIRS)
  list(APPEND _args -isystem "${_dir}")
endforeach()

# Where the precompiled header goes: where g++ looks for it, or any file for clang.
set(_pch)
if(CXX_ID STREQUAL "GNU")
  set(_pch "${PCH_DIR}/rtf/rtf.hpp.gch")
elseif(CXX_ID STREQUAL "Clang")
  set(_pch "${PCH_DIR}/rtf.pch")
endif()

if(DEFINED PRECOMPILE)
  if(NOT _pch)
    message(STATUS "no precompiled header for ${CXX_ID}: every snippet parses <rtf/rtf.hpp>")
    return()
  endif()
  list(GET INCLUDE_DIRS 0 _include)
  get_filename_component(_pch_parent "${_pch}" DIRECTORY)
  file(MAKE_DIRECTORY "${_pch_parent}")
  # A header compiled on its own is the "main file" to the compiler, which warns of its
  # #pragma once (clang lets that warning be silenced; g++'s is in the output, which is dropped).
  if(CXX_ID STREQUAL "Clang")
    list(APPEND _args -Wno-pragma-once-outside-header)
  endif()
  execute_process(
    COMMAND ${CMAKE_COMMAND} -E env LC_ALL=C "${CXX}" ${_args} -x c++-header
            "${_include}/rtf/rtf.hpp" -o "${_pch}"
    RESULT_VARIABLE _rc
    OUTPUT_VARIABLE _out
    ERROR_VARIABLE _out)
  if(NOT _rc EQUAL 0)
    file(REMOVE "${_pch}")
    message(FATAL_ERROR "precompiling <rtf/rtf.hpp> failed:\n${_out}")
  endif()
  message(STATUS "precompiled <rtf/rtf.hpp> to ${_pch}")
  return()
endif()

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

list(APPEND _args -fsyntax-only)
file(STRINGS "${SOURCE}" _includes REGEX "^#include ")
set(_first_include)
if(_includes)
  list(GET _includes 0 _first_include)
endif()
if(_first_include STREQUAL "#include <rtf/rtf.hpp>")
  if(CXX_ID STREQUAL "GNU")
    list(PREPEND _args "-I${PCH_DIR}")
  elseif(CXX_ID STREQUAL "Clang")
    list(PREPEND _args -include-pch "${_pch}")
  endif()
endif()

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
