# rtf_warnings: warning flags for rtf's own tests, benchmarks and examples only.
# They never reach consumers of rtf::rtf (this target is neither linked by rtf nor exported).
add_library(rtf_warnings INTERFACE)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(rtf_warnings INTERFACE
    -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wshadow)
  if(RTF_WARNINGS_AS_ERRORS)
    target_compile_options(rtf_warnings INTERFACE -Werror)
  endif()
elseif(MSVC)
  target_compile_options(rtf_warnings INTERFACE /W4 /permissive-)
  if(RTF_WARNINGS_AS_ERRORS)
    target_compile_options(rtf_warnings INTERFACE /WX)
  endif()
endif()
