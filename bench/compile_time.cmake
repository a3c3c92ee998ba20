# Compile-time cost of rtf, measured (never asserted) by the `compile_time` target:
#   cmake --build build/bench --target compile_time
# For each compiler in COMPILERS and each of the flag sets -O2 and -O3 -march=native, it
# compiles two pairs of translation units, alternately, RUNS times each, and prints the
# fastest of each and their ratio:
#   include   a file that only includes <rtf/rtf.hpp>, against one that only includes
#             <Eigen/Geometry> (target <= 1.2)
#   program   bench/compile_time/compositions_rtf.cpp, 50 typed compositions and 50 point
#             transforms along 51 frames, against its Isometry3d twin
#             compositions_eigen.cpp (target <= 1.3)
# Times are the compiler's user CPU time (getrusage of the child, via /usr/bin/time when it
# exists, else wall time), which the other jobs of a shared machine disturb less.
# With VALGRIND set (the `compile_time_instructions` target) it counts instead the
# instructions the compiler executes (callgrind, over the driver, the compiler proper and
# the assembler), once per file: the same on every run, so a change's effect can be told
# from the machine's noise. About half an hour for two compilers. Instruction ratios are
# not time ratios (with g++ -O2 the program counts 1.33x its twin and takes 1.18-1.30x
# its time): compare them with each other, across changes.
# Inputs: COMPILERS (a list), RTF_INCLUDE, EIGEN_INCLUDE, SOURCE_DIR, WORK_DIR, RUNS, VALGRIND,
# FLAG_SETS (a list; default -O2 and -O3 -march=native).
file(MAKE_DIRECTORY "${WORK_DIR}")
file(WRITE "${WORK_DIR}/include_rtf.cpp" "#include <rtf/rtf.hpp>\nint main() { return 0; }\n")
file(WRITE "${WORK_DIR}/include_eigen.cpp" "#include <Eigen/Geometry>\nint main() { return 0; }\n")
if(NOT FLAG_SETS)
  set(FLAG_SETS "-O2" "-O3 -march=native")
endif()
if(VALGRIND)
  set(RUNS 1)
  set(_unit "M instructions")
else()
  if(NOT RUNS)
    set(RUNS 7)
  endif()
  set(_unit "ms")
endif()
find_program(_time_program NAMES time PATHS /usr/bin NO_DEFAULT_PATH)

# Milliseconds (or, with VALGRIND, millions of instructions) of one compilation of `source`
# with `cxx` and `flags` into out_ms.
function(time_compile cxx flags source out_ms)
  # The object goes to the build tree, never beside a source under bench/.
  get_filename_component(_name "${source}" NAME)
  set(_object "${WORK_DIR}/${_name}.o")
  if(VALGRIND)
    execute_process(
      COMMAND "${VALGRIND}" --tool=callgrind --trace-children=yes --callgrind-out-file=/dev/null "${cxx}" -std=c++17
              ${flags} -I "${RTF_INCLUDE}" -isystem "${EIGEN_INCLUDE}" -c "${source}" -o "${_object}"
      RESULT_VARIABLE _rc ERROR_VARIABLE _err)
    string(REGEX MATCHALL "Collected : [0-9]+" _counts "${_err}")
    if(NOT _rc EQUAL 0 OR NOT _counts)
      message(FATAL_ERROR "counting ${source} with ${cxx} ${flags} failed:\n${_err}")
    endif()
    set(_millions 0)
    foreach(_count IN LISTS _counts)
      string(REGEX REPLACE "Collected : ([0-9]+)" "\\1" _n "${_count}")
      # Millions, without overflowing CMake's 64-bit math on the sum.
      math(EXPR _millions "${_millions} + ${_n} / 1000000")
    endforeach()
    set(${out_ms} ${_millions} PARENT_SCOPE)
    return()
  endif()
  if(_time_program)
    execute_process(
      COMMAND "${_time_program}" -f "rtf-cpu-seconds %U" "${cxx}" -std=c++17 ${flags} -I "${RTF_INCLUDE}"
              -isystem "${EIGEN_INCLUDE}" -c "${source}" -o "${_object}"
      RESULT_VARIABLE _rc ERROR_VARIABLE _err)
    string(REGEX MATCH "rtf-cpu-seconds ([0-9]+)\\.([0-9]+)" _match "${_err}")
    if(NOT _rc EQUAL 0 OR NOT _match)
      message(FATAL_ERROR "compiling ${source} with ${cxx} ${flags} failed:\n${_err}")
    endif()
    math(EXPR _ms "${CMAKE_MATCH_1} * 1000 + ${CMAKE_MATCH_2} * 10")
  else()
    string(TIMESTAMP _t0 "%s%f")
    execute_process(
      COMMAND "${cxx}" -std=c++17 ${flags} -I "${RTF_INCLUDE}" -isystem "${EIGEN_INCLUDE}" -c "${source}"
              -o "${_object}"
      RESULT_VARIABLE _rc ERROR_VARIABLE _err)
    string(TIMESTAMP _t1 "%s%f")
    if(NOT _rc EQUAL 0)
      message(FATAL_ERROR "compiling ${source} with ${cxx} ${flags} failed:\n${_err}")
    endif()
    math(EXPR _ms "(${_t1} - ${_t0}) / 1000")
  endif()
  set(${out_ms} ${_ms} PARENT_SCOPE)
endfunction()

# "a / b" with three decimals into out.
function(ratio a b out)
  math(EXPR _x1000 "${a} * 1000 / ${b}")
  math(EXPR _whole "${_x1000} / 1000")
  math(EXPR _frac "${_x1000} % 1000")
  string(LENGTH "${_frac}" _len)
  if(_len EQUAL 1)
    set(_frac "00${_frac}")
  elseif(_len EQUAL 2)
    set(_frac "0${_frac}")
  endif()
  set(${out} "${_whole}.${_frac}" PARENT_SCOPE)
endfunction()

# Best of RUNS alternating compilations of rtf_source and eigen_source; prints one row.
function(compare label cxx flags rtf_source eigen_source target_x1000)
  set(_best_rtf 999999999)
  set(_best_eigen 999999999)
  foreach(_run RANGE 1 ${RUNS})
    time_compile("${cxx}" "${flags}" "${eigen_source}" _eigen)
    time_compile("${cxx}" "${flags}" "${rtf_source}" _rtf)
    if(_eigen LESS _best_eigen)
      set(_best_eigen ${_eigen})
    endif()
    if(_rtf LESS _best_rtf)
      set(_best_rtf ${_rtf})
    endif()
  endforeach()
  ratio(${_best_rtf} ${_best_eigen} _ratio)
  ratio(${target_x1000} 1000 _target)
  math(EXPR _ratio_x1000 "${_best_rtf} * 1000 / ${_best_eigen}")
  if(_ratio_x1000 GREATER target_x1000)
    set(_verdict "above the target ${_target}")
  else()
    set(_verdict "target <= ${_target} met")
  endif()
  message(STATUS "  ${label}  rtf ${_best_rtf} ${_unit}, Eigen ${_best_eigen} ${_unit}, ratio ${_ratio} (${_verdict})")
endfunction()

foreach(_cxx IN LISTS COMPILERS)
  get_filename_component(_cxx_name "${_cxx}" NAME)
  foreach(_flags_text IN LISTS FLAG_SETS)
    separate_arguments(_flags UNIX_COMMAND "${_flags_text}")
    if(VALGRIND)
      message(STATUS "compile cost in instructions, ${_cxx_name} ${_flags_text}:")
    else()
      message(STATUS "compile time, ${_cxx_name} ${_flags_text}, best of ${RUNS}:")
    endif()
    compare("include <rtf/rtf.hpp> / <Eigen/Geometry>:" "${_cxx}" "${_flags}"
            "${WORK_DIR}/include_rtf.cpp" "${WORK_DIR}/include_eigen.cpp" 1200)
    compare("50-composition program / Isometry3d twin:" "${_cxx}" "${_flags}"
            "${SOURCE_DIR}/compositions_rtf.cpp" "${SOURCE_DIR}/compositions_eigen.cpp" 1300)
  endforeach()
endforeach()
