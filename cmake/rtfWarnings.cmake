# rtf_warnings: warning flags for rtf's own tests, benchmarks and examples only.
# They never reach consumers of rtf::rtf (this target is neither linked by rtf nor exported).
add_library(rtf_warnings INTERFACE)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(rtf_warnings INTERFACE
    -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wshadow)
  if(RTF_WARNINGS_AS_ERRORS)
    target_compile_options(rtf_warnings INTERFACE -Werror)
  endif()
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    # g++ 12's -Wmaybe-uninitialized has false positives in its own headers that rtf's code
    # only instantiates: libstdc++'s std::function inside <regex> (Catch2) at -O2 with the
    # sanitizers, and the `__Y = __Y` of _mm512_undefined_pd in the AVX-512 intrinsics
    # wherever Eigen inlines them (GCC PR 105593, fixed in g++ 13).
    target_compile_options(rtf_warnings INTERFACE -Wno-maybe-uninitialized)
    # The same intrinsics also trip -Wuninitialized in builds that target AVX-512 (the
    # bench preset's -march=native).
    string(TOUPPER "${CMAKE_BUILD_TYPE}" _rtf_config)
    if("${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_rtf_config}}" MATCHES "-march=|-mavx512")
      target_compile_options(rtf_warnings INTERFACE -Wno-uninitialized)
    endif()
  endif()
elseif(MSVC)
  target_compile_options(rtf_warnings INTERFACE /W4 /permissive-)
  if(RTF_WARNINGS_AS_ERRORS)
    target_compile_options(rtf_warnings INTERFACE /WX)
  endif()
endif()
