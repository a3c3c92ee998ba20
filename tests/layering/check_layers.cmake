# The include graph of include/rtf follows the layers of the architecture (README,
# "Layout"). Each header belongs to one layer, by its path:
#   0 foundation  version, error, tolerance, frame, euler, time, and rtf/detail's math
#   1 values      point, tangent, tangent2, rotation, rotation2, transform, transform2 and their
#                 detail bases
#   2 operations  motion, compose, interpolation, dh (Denavit-Hartenberg links)
#   3 lie         rtf/lie/: Jacobians, plus and minus, the calculus of each group
#   4 tree        rtf/tree/: frame trees
#   5 projective  rtf/projective/
#   6 camera      rtf/camera/ (its detail/ is the batched kernel), and the optional rtf/ceres.hpp
#   7 interop     rtf/interop/: the optional conversions to other libraries' types
#   8 umbrella    rtf.hpp, and the optional rtf/fmt.hpp over it
# and fails when a header includes one of a higher layer, when a plane header (rotation2,
# transform2, tangent2, lie/so2, lie/se2) includes a space one (rotation, transform, tangent, lie/so3,
# lie/se3), when a header other than
# rtf/camera/batched.hpp includes the SIMD kernel, or when a header has no layer.
# Run as: cmake -DINCLUDE_DIR=<dir holding rtf/> -P check_layers.cmake
if(NOT INCLUDE_DIR)
  message(FATAL_ERROR "check_layers.cmake: pass -DINCLUDE_DIR=<the folder holding rtf/>")
endif()

function(layer_of header out)
  set(_layer -1)
  if(header MATCHES "^rtf/(version|error|tolerance|frame|euler|time)\\.hpp$"
     OR header MATCHES "^rtf/detail/(attributes|literal|space|so2|so3|quaternion|euler|rotation_check|rotation_product|scale|invertible|lie_coefficients|sin_cos)\\.hpp$")
    set(_layer 0)
  elseif(header MATCHES "^rtf/(point|tangent|tangent2|rotation|rotation2|transform|transform2)\\.hpp$"
         OR header MATCHES "^rtf/detail/(rigid_map|rotation_base|transform_base|tangent_base)\\.hpp$")
    set(_layer 1)
  elseif(header MATCHES "^rtf/(motion|compose|interpolation|dh)\\.hpp$")
    set(_layer 2)
  elseif(header MATCHES "^rtf/lie/[a-z0-9_]+\\.hpp$")
    set(_layer 3)
  elseif(header MATCHES "^rtf/tree/([a-z0-9_]+|detail/[a-z0-9_]+)\\.hpp$")
    set(_layer 4)
  elseif(header MATCHES "^rtf/projective/[a-z0-9_]+\\.hpp$")
    set(_layer 5)
  elseif(header MATCHES "^rtf/camera/([a-z0-9_]+|detail/[a-z0-9_]+)\\.hpp$" OR header STREQUAL "rtf/ceres.hpp")
    set(_layer 6)
  elseif(header MATCHES "^rtf/interop/[a-z0-9_]+\\.hpp$")
    set(_layer 7)
  elseif(header STREQUAL "rtf/rtf.hpp" OR header STREQUAL "rtf/fmt.hpp")
    set(_layer 8)
  endif()
  set(${out} ${_layer} PARENT_SCOPE)
endfunction()

set(_plane "^rtf/(rotation2|transform2|tangent2|lie/so2|lie/se2)\\.hpp$")
set(_space "^rtf/(rotation|transform|tangent|lie/so3|lie/se3)\\.hpp$")
set(_kernel "^rtf/camera/detail/(project_kernel|project_kernel_tiles|simd)\\.hpp$")

file(GLOB_RECURSE _headers RELATIVE "${INCLUDE_DIR}" "${INCLUDE_DIR}/rtf/*.hpp")
set(_problems "")
set(_edges 0)
foreach(_header IN LISTS _headers)
  layer_of("${_header}" _layer)
  if(_layer EQUAL -1)
    string(APPEND _problems "  ${_header} belongs to no layer (place it in tests/layering/check_layers.cmake)\n")
    continue()
  endif()
  file(STRINGS "${INCLUDE_DIR}/${_header}" _lines REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]rtf/")
  foreach(_line IN LISTS _lines)
    string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*[<\"](rtf/[^>\"]+)[>\"].*$" "\\1" _included "${_line}")
    math(EXPR _edges "${_edges} + 1")
    layer_of("${_included}" _included_layer)
    if(_included_layer GREATER _layer)
      string(APPEND _problems
        "  ${_header} (layer ${_layer}) includes ${_included} (layer ${_included_layer}), a higher layer\n")
    endif()
    if(_header MATCHES "${_plane}" AND _included MATCHES "${_space}")
      string(APPEND _problems "  ${_header} is of the plane and includes ${_included}, of space\n")
    endif()
    if(_included MATCHES "${_kernel}" AND NOT _header STREQUAL "rtf/camera/batched.hpp"
       AND NOT _header MATCHES "${_kernel}")
      string(APPEND _problems
        "  ${_header} includes the SIMD kernel ${_included}; only rtf/camera/batched.hpp may\n")
    endif()
  endforeach()
endforeach()

list(LENGTH _headers _count)
if(_count EQUAL 0)
  message(FATAL_ERROR "no headers found under ${INCLUDE_DIR}/rtf")
endif()
if(_problems)
  message(FATAL_ERROR "rtf's include layers are broken:\n${_problems}")
endif()
message(STATUS "${_count} headers, ${_edges} includes of rtf headers, every one downward or within its layer")
