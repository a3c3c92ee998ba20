# rtf_bench: Google Benchmark comparisons of rtf against the code its users write today,
# measured side by side in one run and summarised as ratios.
rtf_require_package(benchmark
  DEBIAN libbenchmark-dev BREW google-benchmark VCPKG benchmark
  WHY "rtf_bench is built on Google Benchmark")

file(GLOB _bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(rtf_bench ${_bench_sources})
target_link_libraries(rtf_bench PRIVATE rtf::rtf rtf_warnings benchmark::benchmark)

# cv::projectPoints is the baseline vision users know; the bench builds without it
# (Debian/Ubuntu: libopencv-dev).
find_package(OpenCV QUIET COMPONENTS core calib3d)
if(OpenCV_FOUND)
  target_link_libraries(rtf_bench PRIVATE ${OpenCV_LIBS})
  target_include_directories(rtf_bench SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_compile_definitions(rtf_bench PRIVATE RTF_BENCH_HAVE_OPENCV=1)
  message(STATUS "rtf: rtf_bench compares with OpenCV ${OpenCV_VERSION}")
else()
  message(STATUS "rtf: OpenCV not found; rtf_bench runs without the cv::projectPoints baseline")
endif()

# The bench preset's run: medians of 5 repetitions, randomly interleaved so that no
# benchmark always runs first (shared machines drift), summarised as ratios.
set(RTF_BENCH_ARGS
  "--benchmark_repetitions=5;--benchmark_enable_random_interleaving=true;--benchmark_report_aggregates_only=true;--benchmark_min_time=0.1"
  CACHE STRING "Arguments for rtf_bench when the bench preset runs it (a ;-list)")

# The typed Jacobians are measured against ceres::Jet autodiff of the same functions when
# ceres/jet.h is found (header only; Debian/Ubuntu: libceres-dev).
find_path(RTF_CERES_INCLUDE_DIR ceres/jet.h)
if(RTF_CERES_INCLUDE_DIR)
  target_include_directories(rtf_bench SYSTEM PRIVATE "${RTF_CERES_INCLUDE_DIR}")
  target_compile_definitions(rtf_bench PRIVATE RTF_BENCH_HAVE_CERES_JET=1)
else()
  message(STATUS "rtf: ceres/jet.h not found; rtf_bench runs without the Jacobians against autodiff")
endif()

# The frame trees are measured against tf2::BufferCore (Debian/Ubuntu: libtf2-dev), the DH
# links against KDL's forward kinematics (liborocos-kdl-dev), when they are found.
find_path(RTF_BENCH_TF2_INCLUDE_DIR tf2/buffer_core.h)
find_library(RTF_BENCH_TF2_LIBRARY NAMES tf2)
find_library(RTF_BENCH_ROSTIME_LIBRARY NAMES rostime)
find_library(RTF_BENCH_CONSOLE_BRIDGE_LIBRARY NAMES console_bridge)
if(RTF_BENCH_TF2_INCLUDE_DIR AND RTF_BENCH_TF2_LIBRARY AND RTF_BENCH_ROSTIME_LIBRARY AND RTF_BENCH_CONSOLE_BRIDGE_LIBRARY)
  target_include_directories(rtf_bench SYSTEM PRIVATE "${RTF_BENCH_TF2_INCLUDE_DIR}")
  target_link_libraries(rtf_bench PRIVATE "${RTF_BENCH_TF2_LIBRARY}" "${RTF_BENCH_ROSTIME_LIBRARY}"
    "${RTF_BENCH_CONSOLE_BRIDGE_LIBRARY}")
  target_compile_definitions(rtf_bench PRIVATE RTF_BENCH_HAVE_TF2=1)
else()
  message(STATUS "rtf: tf2 not found; rtf_bench runs without the frame trees against tf2::BufferCore")
endif()
find_path(RTF_BENCH_KDL_INCLUDE_DIR kdl/chainfksolverpos_recursive.hpp)
find_library(RTF_BENCH_KDL_LIBRARY NAMES orocos-kdl)
if(RTF_BENCH_KDL_INCLUDE_DIR AND RTF_BENCH_KDL_LIBRARY)
  target_include_directories(rtf_bench SYSTEM PRIVATE "${RTF_BENCH_KDL_INCLUDE_DIR}")
  target_link_libraries(rtf_bench PRIVATE "${RTF_BENCH_KDL_LIBRARY}")
  target_compile_definitions(rtf_bench PRIVATE RTF_BENCH_HAVE_KDL=1)
else()
  message(STATUS "rtf: KDL not found; rtf_bench runs without the DH chain against KDL")
endif()

# The batched Jacobians are measured against ceres::AutoDiffCostFunction of the same
# reprojection residual when Ceres is found (Debian/Ubuntu: libceres-dev).
find_package(Ceres 2.1 QUIET)
if(Ceres_FOUND)
  target_link_libraries(rtf_bench PRIVATE Ceres::ceres)
  target_compile_definitions(rtf_bench PRIVATE RTF_BENCH_HAVE_CERES=1)
else()
  message(STATUS "rtf: Ceres not found; rtf_bench runs without the batched Jacobians against AutoDiffCostFunction")
endif()

# rtf's parallel projection split and the all-core memory floor are measured when OpenMP
# is found (g++ has it; clang++ needs libomp-dev). Camera::project itself stays serial
# here: only RTF_ENABLE_OPENMP makes the library split by default.
find_package(OpenMP QUIET COMPONENTS CXX)
if(OpenMP_CXX_FOUND)
  target_link_libraries(rtf_bench PRIVATE OpenMP::OpenMP_CXX)
else()
  message(STATUS "rtf: OpenMP not found; rtf_bench runs without the parallel projection benchmarks")
endif()

# `compile_time`: the cost of including rtf and of a realistic program, against Eigen
# alone, with this build's compiler and the other of g++ / clang++ when it is installed, at
# -O2 and at -O3 -march=native (see the script).
get_target_property(_eigen_includes Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
list(GET _eigen_includes 0 _eigen_include)
set(_compile_time_compilers "${CMAKE_CXX_COMPILER}")
foreach(_other IN ITEMS g++ clang++)
  find_program(_rtf_other_${_other} NAMES ${_other})
  if(_rtf_other_${_other})
    get_filename_component(_resolved "${_rtf_other_${_other}}" REALPATH)
    get_filename_component(_own "${CMAKE_CXX_COMPILER}" REALPATH)
    if(NOT _resolved STREQUAL _own)
      list(APPEND _compile_time_compilers "${_rtf_other_${_other}}")
    endif()
  endif()
endforeach()
# One comparison target; further arguments are -D definitions for the script.
function(rtf_add_compile_time_target name)
  add_custom_target(${name}
    COMMAND ${CMAKE_COMMAND}
      "-DCOMPILERS=${_compile_time_compilers}" ${ARGN}
      "-DRTF_INCLUDE=${PROJECT_SOURCE_DIR}/include" "-DEIGEN_INCLUDE=${_eigen_include}"
      "-DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/compile_time"
      "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/compile_time"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/compile_time.cmake"
    USES_TERMINAL VERBATIM)
endfunction()
rtf_add_compile_time_target(compile_time)
# `compile_time_instructions`: the same comparison counted in instructions under valgrind's
# callgrind, repeatable on a noisy machine (about half an hour).
find_program(RTF_VALGRIND NAMES valgrind)
if(RTF_VALGRIND)
  rtf_add_compile_time_target(compile_time_instructions "-DVALGRIND=${RTF_VALGRIND}")
endif()

# `rtf_instructions` and `runtime_instructions`: the instructions of rtf's compositions and
# of the Eigen code they replace, counted under callgrind (bench/instructions.cmake).
add_executable(rtf_instructions instructions/main.cpp instructions/rtf.cpp instructions/eigen.cpp)
target_link_libraries(rtf_instructions PRIVATE rtf::rtf rtf_warnings)
# valgrind 3.19 (Debian 12) does not decode AVX-512: on a -march=native build for such a CPU
# the program keeps the rest of the native instruction set (AVX2, FMA) and leaves AVX-512 out.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-mno-avx512f RTF_COMPILER_HAS_NO_AVX512)
if(RTF_COMPILER_HAS_NO_AVX512)
  target_compile_options(rtf_instructions PRIVATE -mno-avx512f)
endif()
if(RTF_VALGRIND)
  add_custom_target(runtime_instructions
    COMMAND ${CMAKE_COMMAND} "-DVALGRIND=${RTF_VALGRIND}" "-DPROGRAM=$<TARGET_FILE:rtf_instructions>"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/instructions.cmake"
    DEPENDS rtf_instructions USES_TERMINAL VERBATIM)
endif()
