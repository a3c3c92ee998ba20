# Runs one harness for SECONDS from its seed corpus SEEDS, growing a working corpus in WORK
# (the committed seeds are never written), and fails on any finding: libFuzzer then leaves
# the input as crash-* in WORK's parent and prints it.
file(MAKE_DIRECTORY "${WORK}")
get_filename_component(_artifacts "${WORK}" DIRECTORY)
execute_process(
  COMMAND "${FUZZER}" -max_total_time=${SECONDS} -print_final_stats=1 "-artifact_prefix=${_artifacts}/"
          "${WORK}" "${SEEDS}"
  RESULT_VARIABLE _result OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
string(REGEX MATCH "stat::number_of_executed_units: *[0-9]+" _executions "${_err}")
message(STATUS "${FUZZER}: ${_executions}")
if(NOT _result EQUAL 0)
  message(FATAL_ERROR "${FUZZER} found an input that breaks a property (exit ${_result}):\n${_err}")
endif()
