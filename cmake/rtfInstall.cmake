# Install rules: headers through the file set, the exported rtf::rtf target, the CMake
# package files (find_package(rtf CONFIG)) and rtf.pc for pkg-config users.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(RTF_INSTALL_CMAKEDIR "${CMAKE_INSTALL_DATADIR}/cmake/rtf"
  CACHE STRING "Where rtfConfig.cmake is installed, relative to the prefix")

install(TARGETS rtf EXPORT rtfTargets FILE_SET HEADERS FILE_SET optional_headers)
install(EXPORT rtfTargets
  NAMESPACE rtf::
  DESTINATION "${RTF_INSTALL_CMAKEDIR}")

configure_package_config_file(
  "${PROJECT_SOURCE_DIR}/cmake/rtfConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/rtfConfig.cmake"
  INSTALL_DESTINATION "${RTF_INSTALL_CMAKEDIR}")
# A header-only library does not depend on the consumer's pointer size.
write_basic_package_version_file(
  "${PROJECT_BINARY_DIR}/rtfConfigVersion.cmake"
  COMPATIBILITY SameMajorVersion
  ARCH_INDEPENDENT)
install(FILES
  "${PROJECT_BINARY_DIR}/rtfConfig.cmake"
  "${PROJECT_BINARY_DIR}/rtfConfigVersion.cmake"
  DESTINATION "${RTF_INSTALL_CMAKEDIR}")

# pkg-config: relative to the .pc file's own location so a relocated prefix still works.
configure_file("${PROJECT_SOURCE_DIR}/cmake/rtf.pc.in" "${PROJECT_BINARY_DIR}/rtf.pc" @ONLY)
install(FILES "${PROJECT_BINARY_DIR}/rtf.pc"
  DESTINATION "${CMAKE_INSTALL_DATADIR}/pkgconfig")
