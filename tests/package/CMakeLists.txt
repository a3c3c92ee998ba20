# Consumer tests: rtf used the three ways a project picks it up, each built from scratch
# as a separate project and run.
set(_work "${CMAKE_CURRENT_BINARY_DIR}")
set(_prefix "${_work}/prefix")
set(_common_options
  "-DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}"
  "-DCMAKE_BUILD_TYPE=Release")

# 1. install into a temporary prefix ...
add_test(NAME "package: install into a temporary prefix"
  COMMAND ${CMAKE_COMMAND}
    "-DBUILD_DIR=${PROJECT_BINARY_DIR}" "-DPREFIX=${_prefix}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/install_fresh.cmake")
set_tests_properties("package: install into a temporary prefix" PROPERTIES
  FIXTURES_SETUP rtf_installed)

# ... and build a project that does find_package(rtf CONFIG REQUIRED).
add_test(NAME "package: find_package(rtf CONFIG) consumer"
  COMMAND ${CMAKE_CTEST_COMMAND}
    --build-and-test "${CMAKE_CURRENT_SOURCE_DIR}/find_package" "${_work}/find_package"
    --build-generator "${CMAKE_GENERATOR}"
    --build-makeprogram "${CMAKE_MAKE_PROGRAM}"
    --build-noclean
    --build-options ${_common_options} "-DCMAKE_PREFIX_PATH=${_prefix}"
    --test-command rtf_consumer)
set_tests_properties("package: find_package(rtf CONFIG) consumer" PROPERTIES
  FIXTURES_REQUIRED rtf_installed)

# The installed rtf.pc, for pkg-config users.
find_program(RTF_PKG_CONFIG pkg-config)
if(RTF_PKG_CONFIG)
  add_test(NAME "package: pkg-config consumer"
    COMMAND ${CMAKE_COMMAND}
      "-DPKG_CONFIG=${RTF_PKG_CONFIG}"
      "-DPC_DIR=${_prefix}/${CMAKE_INSTALL_DATADIR}/pkgconfig"
      "-DCXX=${CMAKE_CXX_COMPILER}"
      "-DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer.cpp"
      "-DOUTPUT=${_work}/pkg_config_consumer"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/pkg_config/build_and_run.cmake")
  set_tests_properties("package: pkg-config consumer" PROPERTIES
    FIXTURES_REQUIRED rtf_installed)
endif()

# 2. add_subdirectory(rtf) from a parent project.
add_test(NAME "package: add_subdirectory consumer"
  COMMAND ${CMAKE_CTEST_COMMAND}
    --build-and-test "${CMAKE_CURRENT_SOURCE_DIR}/add_subdirectory" "${_work}/add_subdirectory"
    --build-generator "${CMAKE_GENERATOR}"
    --build-makeprogram "${CMAKE_MAKE_PROGRAM}"
    --build-noclean
    --build-options ${_common_options} "-DRTF_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    --test-command rtf_consumer)

# 3. include/ vendored: a plain compiler call, no CMake in the consumer at all.
get_target_property(_eigen_includes Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
list(GET _eigen_includes 0 _eigen_include)
add_test(NAME "package: vendored include/ with a plain compiler call"
  COMMAND ${CMAKE_COMMAND}
    "-DCXX=${CMAKE_CXX_COMPILER}"
    "-DRTF_INCLUDE=${PROJECT_SOURCE_DIR}/include"
    "-DEIGEN_INCLUDE=${_eigen_include}"
    "-DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer.cpp"
    "-DOUTPUT=${_work}/vendored_consumer"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/vendored/build_and_run.cmake")

# Configure-time checks: a missing dependency stops configure with one message naming it
# and its packages; a version.hpp that disagrees with project(VERSION) stops it too.
add_test(NAME "package: a missing dependency fails configure with install hints"
  COMMAND ${CMAKE_COMMAND}
    "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}" "-DWORK_DIR=${_work}/missing_dependency"
    "-DGENERATOR=${CMAKE_GENERATOR}" "-DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}"
    "-DCXX=${CMAKE_CXX_COMPILER}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/configure_checks/missing_dependency.cmake")
add_test(NAME "package: a version.hpp that disagrees with project(VERSION) fails configure"
  COMMAND ${CMAKE_COMMAND}
    "-DMODULE_DIR=${PROJECT_SOURCE_DIR}/cmake" "-DWORK_DIR=${_work}/version_check"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/configure_checks/version_mismatch.cmake")
