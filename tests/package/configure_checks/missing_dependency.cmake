# Configures rtf with Eigen hidden (CMAKE_DISABLE_FIND_PACKAGE_Eigen3) and checks that
# configure fails with one message naming Eigen3 and how to install it.
file(REMOVE_RECURSE "${WORK_DIR}")
execute_process(
  COMMAND "${CMAKE_COMMAND}" -S "${SOURCE_DIR}" -B "${WORK_DIR}" -G "${GENERATOR}"
    "-DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM}" "-DCMAKE_CXX_COMPILER=${CXX}"
    -DCMAKE_DISABLE_FIND_PACKAGE_Eigen3=ON
  RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _out)
if(_rc EQUAL 0)
  message(FATAL_ERROR "configure succeeded without Eigen3")
endif()
foreach(_text "rtf: missing dependency Eigen3" "apt-get install libeigen3-dev" "brew install eigen"
              "vcpkg install eigen3")
  string(FIND "${_out}" "${_text}" _at)
  if(_at EQUAL -1)
    message(FATAL_ERROR "configure output lacks \"${_text}\":\n${_out}")
  endif()
endforeach()
string(REGEX MATCHALL "CMake Error" _errors "${_out}")
list(LENGTH _errors _count)
if(NOT _count EQUAL 1)
  message(FATAL_ERROR "expected exactly one error message, got ${_count}:\n${_out}")
endif()
