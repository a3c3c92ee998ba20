# Installs the build tree BUILD_DIR into an emptied PREFIX, so no stale file can satisfy
# a consumer test.
file(REMOVE_RECURSE "${PREFIX}")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${PREFIX}"
  RESULT_VARIABLE _rc)
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "cmake --install ${BUILD_DIR} --prefix ${PREFIX} failed")
endif()
foreach(_file include/rtf/rtf.hpp share/cmake/rtf/rtfConfig.cmake
              share/cmake/rtf/rtfConfigVersion.cmake share/cmake/rtf/rtfTargets.cmake
              share/pkgconfig/rtf.pc)
  if(NOT EXISTS "${PREFIX}/${_file}")
    message(FATAL_ERROR "install did not produce ${_file}")
  endif()
endforeach()
