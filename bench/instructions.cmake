# The runtime_instructions target: counts, with valgrind's callgrind, the instructions each
# measured function of rtf_instructions (bench/instructions/) executes over its 4096
# inputs, and prints them per operation with the ratios of rtf to the Eigen code it replaces.
# Counts repeat exactly from run to run, unlike timings on a shared machine.
#   cmake -DVALGRIND=<valgrind> -DPROGRAM=<rtf_instructions> -P instructions.cmake
set(_operations 4096)
set(_comparisons
  "compose_transform_rtf compose_transform_eigen_matrix_vector"
  "compose_transform_rtf compose_transform_eigen_isometry"
  "compose_rotation_rtf compose_rotation_eigen"
  "transform_point_rtf transform_point_eigen_matrix_vector"
  "transform_point_rtf transform_point_eigen_isometry")

function(count_instructions function out)
  execute_process(
    COMMAND "${VALGRIND}" --tool=callgrind "--toggle-collect=${function}" --callgrind-out-file=/dev/null
            "${PROGRAM}" "${function}"
    RESULT_VARIABLE _result OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
  if(NOT _result EQUAL 0)
    message(FATAL_ERROR "${PROGRAM} ${function} under callgrind failed (${_result}):\n${_out}${_err}")
  endif()
  if(NOT _err MATCHES "Collected : ([0-9]+)")
    message(FATAL_ERROR "no instruction count in callgrind's output:\n${_err}")
  endif()
  set(${out} ${CMAKE_MATCH_1} PARENT_SCOPE)
endfunction()

# Instructions per operation with two decimals, from a total over _operations.
function(per_operation total out)
  math(EXPR _hundredths "(${total} * 100 + ${_operations} / 2) / ${_operations}")
  math(EXPR _whole "${_hundredths} / 100")
  math(EXPR _fraction "${_hundredths} % 100")
  if(_fraction LESS 10)
    set(_fraction "0${_fraction}")
  endif()
  set(${out} "${_whole}.${_fraction}" PARENT_SCOPE)
endfunction()

message(STATUS "Instructions per operation over ${_operations} inputs (callgrind):")
foreach(_pair IN LISTS _comparisons)
  separate_arguments(_pair)
  list(GET _pair 0 _rtf)
  list(GET _pair 1 _baseline)
  count_instructions(${_rtf} _rtf_total)
  count_instructions(${_baseline} _baseline_total)
  per_operation(${_rtf_total} _rtf_each)
  per_operation(${_baseline_total} _baseline_each)
  math(EXPR _thousandths "(${_rtf_total} * 1000 + ${_baseline_total} / 2) / ${_baseline_total}")
  math(EXPR _whole "${_thousandths} / 1000")
  math(EXPR _fraction "${_thousandths} % 1000")
  string(LENGTH "${_fraction}" _digits)
  while(_digits LESS 3)
    set(_fraction "0${_fraction}")
    string(LENGTH "${_fraction}" _digits)
  endwhile()
  message(STATUS "  ${_rtf} ${_rtf_each} / ${_baseline} ${_baseline_each} = ${_whole}.${_fraction}")
endforeach()
