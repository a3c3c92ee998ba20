# rtf against the peer libraries its users come from, on the same inputs, when they are
# installed: KDL (Debian/Ubuntu: liborocos-kdl-dev) for the Denavit-Hartenberg links and
# chains. Without the peer its check is not built, and configuring says so.
find_package(orocos_kdl CONFIG QUIET)
find_path(RTF_KDL_INCLUDE_DIR kdl/chainfksolverpos_recursive.hpp HINTS ${orocos_kdl_INCLUDE_DIRS})
find_library(RTF_KDL_LIBRARY NAMES orocos-kdl)
if(orocos_kdl_FOUND AND RTF_KDL_INCLUDE_DIR AND RTF_KDL_LIBRARY)
  add_executable(rtf_kdl_tests kdl.cpp)
  target_include_directories(rtf_kdl_tests SYSTEM PRIVATE "${RTF_KDL_INCLUDE_DIR}")
  target_link_libraries(rtf_kdl_tests PRIVATE rtf_test_support "${RTF_KDL_LIBRARY}")
  catch_discover_tests(rtf_kdl_tests TEST_PREFIX "kdl: ")
else()
  message(STATUS "rtf: KDL not found (liborocos-kdl-dev); the cross-check of rtf/dh.hpp against KDL is skipped")
endif()
