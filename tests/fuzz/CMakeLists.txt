# libFuzzer harnesses (RTF_BUILD_FUZZERS, clang++ only): each checks properties of a part of
# the public API, not only that it does not crash, under AddressSanitizer and UBSan. Each is a
# ctest test that runs it for RTF_FUZZ_SECONDS from its committed seed corpus (corpus/<name>/),
# the short pass CI makes; README says how to run one longer.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "rtf: RTF_BUILD_FUZZERS needs clang++ (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_FLAGS "-fsanitize=fuzzer")
check_cxx_source_compiles([[
#include <cstddef>
#include <cstdint>
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }
]] RTF_HAVE_LIBFUZZER)
unset(CMAKE_REQUIRED_FLAGS)
if(NOT RTF_HAVE_LIBFUZZER)
  message(FATAL_ERROR "rtf: clang++ cannot link -fsanitize=fuzzer; install libFuzzer "
    "(Debian/Ubuntu: libclang-rt-14-dev, or the libclang-rt-dev of your clang)")
endif()

set(RTF_FUZZ_SECONDS 20 CACHE STRING "How long each fuzz test runs its harness")
set(_sanitizers -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
foreach(_harness IN ITEMS rotation_factories euler exp_log undistort camera_projective projection)
  set(_target rtf_fuzz_${_harness})
  add_executable(${_target} ${_harness}.cpp)
  target_link_libraries(${_target} PRIVATE rtf::rtf)
  target_compile_options(${_target} PRIVATE ${_sanitizers} -g -O1)
  target_link_options(${_target} PRIVATE ${_sanitizers})
  add_test(NAME "fuzz: ${_harness} for ${RTF_FUZZ_SECONDS} s"
    COMMAND ${CMAKE_COMMAND}
      "-DFUZZER=$<TARGET_FILE:${_target}>" "-DSEEDS=${CMAKE_CURRENT_SOURCE_DIR}/corpus/${_harness}"
      "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/corpus/${_harness}" "-DSECONDS=${RTF_FUZZ_SECONDS}"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake")
endforeach()
