# The batched projection kernel, built once per instruction set it has a path for, each
# run on this machine when its CPU has the instructions (else the test reports SKIPPED):
#   native   the build's own flags (SSE2 baseline on x86-64 without -march; the AVX and
#            AVX-512 kernels are compiled too and each is tested where the CPU runs it), with
#            OpenMP when it is found: RTF_ENABLE_OPENMP with a 64-point threshold and 3
#            threads, so that the public overloads take the parallel split with uneven chunks
#   optimized g++ only, -O2 with -mavx2 -mfma on x86: where g++ would contract a multiply and
#            an add into an FMA if the kernel let it (the test preset builds at -O0, and without
#            FMA in the baseline there is nothing to contract)
#   portable RTF_DISABLE_SIMD: the plain C++ loop used on other CPUs, and no OpenMP
#   avx2     -mavx2 -mfma: 256-bit tiles with fused multiply-add
#   avx512   -mavx512f -mfma: 512-bit tiles, mask registers, permute-based deinterleave
# Every build but native runs the serial split, and every build compiles the same tiles.
# A sanitizer build (-fsanitize in CMAKE_CXX_FLAGS) instruments the native build alone: its
# tiles, scalar loop and OpenMP split are the code the others recompile under other flags,
# which ASan and UBSan do not check, and a sanitized kernel test takes three times the compile
# time and memory of a plain one.
include(CheckCXXCompilerFlag)

function(rtf_add_kernel_test variant)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "OPTIONS;DEFINITIONS;LIBRARIES;ENVIRONMENT")
  set(target rtf_kernel_tests_${variant})
  add_executable(${target} main.cpp projection_paths.cpp jacobian_paths.cpp $<TARGET_OBJECTS:rtf_catch_session>)
  target_link_libraries(${target} PRIVATE rtf_test_common ${arg_LIBRARIES})
  # The files compile as one (RTF_UNITY_TESTS, tests/CMakeLists.txt): both instantiate the kernel.
  set_target_properties(${target} PROPERTIES UNITY_BUILD ${RTF_UNITY_TESTS} UNITY_BUILD_BATCH_SIZE 0
                                             JOB_POOL_COMPILE rtf_test_batches)
  if(CMAKE_CXX_FLAGS MATCHES "-fsanitize" AND NOT variant STREQUAL "native")
    target_compile_options(${target} PRIVATE -fno-sanitize=all)
  endif()
  target_compile_options(${target} PRIVATE ${arg_OPTIONS})
  target_compile_definitions(${target} PRIVATE ${arg_DEFINITIONS})
  # One ctest test per source file (Catch's filename tags; NoTests fails a tag that matches
  # nothing), so that ctest runs the halves side by side; the kernel tests are the longest, so
  # they start first (COST).
  set(_files projection_paths jacobian_paths)
  set(_checks "every projection path gives the reference's bits"
              "every path with Jacobians gives the single-point bits")
  foreach(_part IN ZIP_LISTS _files _checks)
    set(_test "projection kernel, ${variant} build: ${_part_1}")
    add_test(NAME "${_test}" COMMAND ${target} "-#" "[#${_part_0}]" --warn NoTests)
    # main.cpp returns 77 when the CPU lacks the instructions the build targets.
    set_tests_properties("${_test}" PROPERTIES SKIP_RETURN_CODE 77 ENVIRONMENT "${arg_ENVIRONMENT}" COST 1000)
  endforeach()
endfunction()

set(_x86 FALSE)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64|i.86)$")
  set(_x86 TRUE)
  check_cxx_compiler_flag("-mavx2 -mfma" RTF_COMPILER_HAS_AVX2)
  check_cxx_compiler_flag("-mavx512f -mfma" RTF_COMPILER_HAS_AVX512)
endif()

# The optimized build checks that no multiply and add are contracted into an FMA where the
# kernel keeps two roundings, so it needs a baseline with FMA. Only g++ needs it: g++ contracts
# across statements, and only when optimizing (-ffp-contract=fast); clang++ contracts within one
# expression at every level (-ffp-contract=on), which its -O0 avx2 build compiles already. It is
# the longest compilation of the build, so it is declared before the other kernel builds: Ninja
# starts the jobs of a pool (rtf_test_batches) in the order they are declared.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  if(_x86 AND RTF_COMPILER_HAS_AVX2)
    rtf_add_kernel_test(optimized OPTIONS -O2 -mavx2 -mfma)
  else()
    rtf_add_kernel_test(optimized OPTIONS -O2)
  endif()
endif()

find_package(OpenMP COMPONENTS CXX)
if(OpenMP_CXX_FOUND)
  # Passive waiting: idle threads sleep instead of spinning, which beside other tests would only
  # take their cores.
  rtf_add_kernel_test(native
    DEFINITIONS RTF_ENABLE_OPENMP RTF_PROJECTION_PARALLEL_POINTS=64
    LIBRARIES OpenMP::OpenMP_CXX
    ENVIRONMENT OMP_NUM_THREADS=3 OMP_WAIT_POLICY=PASSIVE)
else()
  message(STATUS "rtf: OpenMP not found; the parallel projection path is tested serially only")
  rtf_add_kernel_test(native)
endif()
rtf_add_kernel_test(portable DEFINITIONS RTF_DISABLE_SIMD)
# The avx2 and avx512 builds add the baseline compiled for those sets (the FMA in the scalar
# lanes, the __AVX__ and __AVX512F__ code of simd.hpp).
if(_x86 AND RTF_COMPILER_HAS_AVX2)
  rtf_add_kernel_test(avx2 OPTIONS -mavx2 -mfma)
endif()
if(_x86 AND RTF_COMPILER_HAS_AVX512)
  rtf_add_kernel_test(avx512 OPTIONS -mavx512f -mfma)
endif()
