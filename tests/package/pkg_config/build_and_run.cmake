# Builds consumer.cpp with the flags `pkg-config --cflags rtf` gives, then runs it.
set(ENV{PKG_CONFIG_PATH} "${PC_DIR}")
execute_process(
  COMMAND "${PKG_CONFIG}" --cflags rtf
  OUTPUT_VARIABLE _cflags OUTPUT_STRIP_TRAILING_WHITESPACE
  RESULT_VARIABLE _rc)
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "pkg-config --cflags rtf failed with PKG_CONFIG_PATH=${PC_DIR}")
endif()
separate_arguments(_cflags UNIX_COMMAND "${_cflags}")
execute_process(
  COMMAND "${CXX}" -std=c++17 ${_cflags} "${SOURCE}" -o "${OUTPUT}"
  RESULT_VARIABLE _rc)
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "build with pkg-config flags failed: ${_cflags}")
endif()
execute_process(COMMAND "${OUTPUT}" RESULT_VARIABLE _rc)
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "pkg-config consumer ran and failed (exit ${_rc})")
endif()
