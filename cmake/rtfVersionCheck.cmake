# rtf_check_header_version: stop configure if include/rtf/version.hpp disagrees with
# project(VERSION), so the version lives in one place and the header cannot drift.
function(rtf_check_header_version header expected)
  file(STRINGS "${header}" _lines REGEX "^#define RTF_VERSION_(MAJOR|MINOR|PATCH) ")
  set(_parts)
  foreach(_part MAJOR MINOR PATCH)
    set(_value "")
    foreach(_line IN LISTS _lines)
      if(_line MATCHES "^#define RTF_VERSION_${_part} +([0-9]+)")
        set(_value "${CMAKE_MATCH_1}")
      endif()
    endforeach()
    if(_value STREQUAL "")
      message(FATAL_ERROR "rtf: ${header} does not define RTF_VERSION_${_part}")
    endif()
    list(APPEND _parts "${_value}")
  endforeach()
  list(JOIN _parts "." _header_version)
  if(NOT _header_version VERSION_EQUAL expected)
    message(FATAL_ERROR
      "rtf: version mismatch: CMakeLists.txt says ${expected} but ${header} says "
      "${_header_version}. Update the RTF_VERSION_* macros to match project(VERSION).")
  endif()
endfunction()
