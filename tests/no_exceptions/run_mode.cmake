# Runs PROGRAM MODE and checks its end: EXPECTED_RESULT is an exit code, or `abort` for a
# program killed by a signal (what std::abort does); EXPECTED_OUTPUT a regular expression
# that stdout and stderr together must match.
execute_process(COMMAND "${PROGRAM}" "${MODE}"
  RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(output "${out}${err}")
message(STATUS "${PROGRAM} ${MODE}: result '${result}'\n${output}")
if(EXPECTED_RESULT STREQUAL "abort")
  # execute_process reports a signal as text ("Child aborted", "Subprocess killed"...), never
  # as a number; an exit code, 0 included, means the program went on after the failed check.
  if(result MATCHES "^[0-9]+$")
    message(FATAL_ERROR "expected the program to abort; it exited with ${result}")
  endif()
elseif(NOT result STREQUAL EXPECTED_RESULT)
  message(FATAL_ERROR "expected exit code ${EXPECTED_RESULT}, got '${result}'")
endif()
if(NOT output MATCHES "${EXPECTED_OUTPUT}")
  message(FATAL_ERROR "the output does not match '${EXPECTED_OUTPUT}'")
endif()
