# Runs rtf_check_header_version against a header that says 9.9.9 and checks that it stops
# with a message naming both versions; and that a matching header passes.
file(MAKE_DIRECTORY "${WORK_DIR}")
file(WRITE "${WORK_DIR}/version.hpp"
  "#define RTF_VERSION_MAJOR 9\n#define RTF_VERSION_MINOR 9\n#define RTF_VERSION_PATCH 9\n")
file(WRITE "${WORK_DIR}/check.cmake"
  "list(APPEND CMAKE_MODULE_PATH \"${MODULE_DIR}\")\n"
  "include(rtfVersionCheck)\n"
  "rtf_check_header_version(\"${WORK_DIR}/version.hpp\" \"\${EXPECTED}\")\n")
execute_process(COMMAND "${CMAKE_COMMAND}" -DEXPECTED=0.1.0 -P "${WORK_DIR}/check.cmake"
  RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _out)
string(REGEX REPLACE "[ \n]+" " " _flat "${_out}")  # CMake wraps long messages
if(_rc EQUAL 0 OR NOT _flat MATCHES "version mismatch: CMakeLists.txt says 0.1.0 but .* says 9.9.9")
  message(FATAL_ERROR "a mismatching header was not reported (rc ${_rc}):\n${_out}")
endif()
execute_process(COMMAND "${CMAKE_COMMAND}" -DEXPECTED=9.9.9 -P "${WORK_DIR}/check.cmake"
  RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _out)
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "a matching header was rejected:\n${_out}")
endif()
