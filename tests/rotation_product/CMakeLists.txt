# The product of rotations (rtf/detail/rotation_product.hpp) has a form for each instruction
# set Eigen vectorizes doubles with. The property tests run its drift tests (property/drift.cpp)
# with the build's own flags (the SSE2 form on x86-64 without -march); here they are built
# again for the other forms, each run on this machine when its CPU has the instructions (else
# SKIPPED), and each build checks that it compiled the form it is named for:
#   scalar  EIGEN_DONT_VECTORIZE: the plain C++ form used for other scalars and CPUs
#   avx2    -mavx2 -mfma: one column per 256-bit register
include(CheckCXXCompilerFlag)

function(rtf_add_rotation_product_test variant form)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "" "OPTIONS;DEFINITIONS")
  set(target rtf_rotation_product_tests_${variant})
  add_executable(${target} main.cpp ../property/drift.cpp $<TARGET_OBJECTS:rtf_catch_session>)
  target_link_libraries(${target} PRIVATE rtf_test_common)
  target_compile_options(${target} PRIVATE ${arg_OPTIONS})
  target_compile_definitions(${target} PRIVATE ${arg_DEFINITIONS} "RTF_EXPECTED_PRODUCT_FORM=\"${form}\"")
  set(test "rotation product, ${variant} build: products stay in SO(n), the peer drift tests pass")
  add_test(NAME "${test}" COMMAND ${target})
  # main.cpp returns 77 when the CPU lacks the instructions the build targets.
  set_tests_properties("${test}" PROPERTIES SKIP_RETURN_CODE 77)
endfunction()

rtf_add_rotation_product_test(scalar "scalar" DEFINITIONS EIGEN_DONT_VECTORIZE)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64|i.86)$")
  check_cxx_compiler_flag("-mavx2 -mfma" RTF_COMPILER_HAS_AVX2)
  if(RTF_COMPILER_HAS_AVX2)
    rtf_add_rotation_product_test(avx2 "AVX2 with FMA" OPTIONS -mavx2 -mfma)
  endif()
endif()
