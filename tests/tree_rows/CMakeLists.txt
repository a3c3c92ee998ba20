# The frame tree's reads of a run of five to eight dynamic edges of doubles have a form for
# AVX-512 (F and DQ): a slot loaded as one vector and the slots transposed into the lanes
# (rtf/tree/detail/slot_rows.hpp). The test builds compile it only where the compiler's flags
# target AVX-512, so here the frame-tree unit tests, the concurrency tests and the cross-check
# against tf2 (when tests/peers found it) are built again with them, run on this machine when
# its CPU has the instructions (else SKIPPED); main.cpp checks that the build compiled that form.
include(CheckCXXCompilerFlag)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64|i.86)$")
  check_cxx_compiler_flag("-mavx512f -mavx512dq -mfma" RTF_COMPILER_HAS_AVX512DQ)
  if(RTF_COMPILER_HAS_AVX512DQ)
    function(rtf_add_tree_rows_test target name)
      cmake_parse_arguments(PARSE_ARGV 2 arg "" "" "SOURCES;LIBRARIES")
      add_executable(${target} main.cpp ${arg_SOURCES} $<TARGET_OBJECTS:rtf_catch_session>)
      target_link_libraries(${target} PRIVATE rtf_test_common ${arg_LIBRARIES})
      target_compile_options(${target} PRIVATE -mavx512f -mavx512dq -mfma)
      if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
        # The sanitizers check these files in their own test executables already.
        target_compile_options(${target} PRIVATE -fno-sanitize=all)
      endif()
      set(_test "frame tree, avx512 build: ${name}")
      add_test(NAME "${_test}" COMMAND ${target})
      # main.cpp returns 77 when the CPU lacks the instructions the build targets.
      set_tests_properties("${_test}" PROPERTIES SKIP_RETURN_CODE 77)
    endfunction()
    find_package(Threads REQUIRED)
    rtf_add_tree_rows_test(rtf_tree_rows_tests_avx512 "runs of eight lanes read as vectors give the edges' lookups"
      SOURCES ../unit/frame_tree.cpp ../concurrency/frame_tree_threads.cpp LIBRARIES Threads::Threads)
    if(TARGET rtf_tf2_tests)
      rtf_add_tree_rows_test(rtf_tree_rows_tf2_tests_avx512 "runs of eight lanes read as vectors equal tf2's"
        SOURCES ../peers/tf2.cpp
        LIBRARIES "${RTF_TF2_LIBRARY}" "${RTF_ROSTIME_LIBRARY}" "${RTF_CONSOLE_BRIDGE_LIBRARY}")
      # As rtf_tf2_tests: ROS 1's message headers need C++17.
      set_target_properties(rtf_tree_rows_tf2_tests_avx512 PROPERTIES CXX_STANDARD 17)
      target_include_directories(rtf_tree_rows_tf2_tests_avx512 SYSTEM PRIVATE "${RTF_TF2_INCLUDE_DIR}")
    endif()
  endif()
endif()
