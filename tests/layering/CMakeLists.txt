# The include layers of include/rtf (check_layers.cmake says which). The harness/ trees each
# break one rule on purpose; their tests pass only if the check fails with that rule's
# message, so the suite proves the check can fail.
set(_check "${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake")
add_test(NAME "layering: every include of include/rtf points down the layers"
  COMMAND ${CMAKE_COMMAND} "-DINCLUDE_DIR=${PROJECT_SOURCE_DIR}/include" -P "${_check}")

function(rtf_add_layering_harness name expected)
  add_test(NAME "layering: harness ${name}"
    COMMAND ${CMAKE_COMMAND} "-DINCLUDE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/harness/${name}" -P "${_check}")
  set_tests_properties("layering: harness ${name}" PROPERTIES PASS_REGULAR_EXPRESSION "${expected}")
endfunction()
rtf_add_layering_harness(upward_include "rtf/point.hpp \\(layer 1\\) includes rtf/camera/camera.hpp \\(layer 6\\)")
rtf_add_layering_harness(plane_includes_space "rtf/rotation2.hpp is of the plane and includes rtf/rotation.hpp")
rtf_add_layering_harness(unplaced_header "rtf/gadget.hpp belongs to no layer")
rtf_add_layering_harness(kernel_outside_batched
  "rtf/camera/camera.hpp includes the SIMD kernel rtf/camera/detail/simd.hpp; only rtf/camera/batched.hpp may")
