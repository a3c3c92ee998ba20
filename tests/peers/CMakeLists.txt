# rtf against the peer libraries its users come from, on the same inputs, when they are
# installed: KDL (Debian/Ubuntu: liborocos-kdl-dev) for the Denavit-Hartenberg links and
# chains, tf2 (libtf2-dev) for the frame trees, geometry_msgs (libgeometry-msgs-dev) for the
# ROS conversions, fmt (libfmt-dev) for the formatters, OpenCV (libopencv-dev) for its
# arrays. Without the peer its check is not built, and configuring says so.
find_package(orocos_kdl CONFIG QUIET)
find_path(RTF_KDL_INCLUDE_DIR kdl/chainfksolverpos_recursive.hpp HINTS ${orocos_kdl_INCLUDE_DIRS})
find_library(RTF_KDL_LIBRARY NAMES orocos-kdl)
if(orocos_kdl_FOUND AND RTF_KDL_INCLUDE_DIR AND RTF_KDL_LIBRARY)
  add_executable(rtf_kdl_tests kdl.cpp)
  target_include_directories(rtf_kdl_tests SYSTEM PRIVATE "${RTF_KDL_INCLUDE_DIR}")
  target_link_libraries(rtf_kdl_tests PRIVATE rtf_test_support "${RTF_KDL_LIBRARY}")
  catch_discover_tests(rtf_kdl_tests)
else()
  message(STATUS "rtf: KDL not found (liborocos-kdl-dev); the cross-check of rtf/dh.hpp against KDL is skipped")
endif()

find_path(RTF_TF2_INCLUDE_DIR tf2/buffer_core.h)
find_library(RTF_TF2_LIBRARY NAMES tf2)
find_library(RTF_ROSTIME_LIBRARY NAMES rostime)
find_library(RTF_CONSOLE_BRIDGE_LIBRARY NAMES console_bridge)
if(RTF_TF2_INCLUDE_DIR AND RTF_TF2_LIBRARY AND RTF_ROSTIME_LIBRARY AND RTF_CONSOLE_BRIDGE_LIBRARY)
  add_executable(rtf_tf2_tests tf2.cpp)
  # ROS 1's message headers (geometry_msgs) use std::allocator<void>::rebind, gone in C++20.
  set_target_properties(rtf_tf2_tests PROPERTIES CXX_STANDARD 17)
  target_include_directories(rtf_tf2_tests SYSTEM PRIVATE "${RTF_TF2_INCLUDE_DIR}")
  target_link_libraries(rtf_tf2_tests PRIVATE rtf_test_support "${RTF_TF2_LIBRARY}" "${RTF_ROSTIME_LIBRARY}"
    "${RTF_CONSOLE_BRIDGE_LIBRARY}")
  catch_discover_tests(rtf_tf2_tests)
else()
  message(STATUS "rtf: tf2 not found (libtf2-dev); the cross-check of rtf/tree/frame_tree.hpp against tf2 is skipped")
endif()

# rtf/interop/ros.hpp with ROS 1's message types (libgeometry-msgs-dev, header-only here).
find_path(RTF_GEOMETRY_MSGS_INCLUDE_DIR geometry_msgs/TransformStamped.h)
if(RTF_GEOMETRY_MSGS_INCLUDE_DIR)
  add_executable(rtf_ros_tests ros.cpp)
  set_target_properties(rtf_ros_tests PROPERTIES CXX_STANDARD 17)  # ROS 1's headers, as above
  target_include_directories(rtf_ros_tests SYSTEM PRIVATE "${RTF_GEOMETRY_MSGS_INCLUDE_DIR}")
  target_link_libraries(rtf_ros_tests PRIVATE rtf_test_support)
  catch_discover_tests(rtf_ros_tests)
else()
  message(STATUS "rtf: geometry_msgs not found (libgeometry-msgs-dev); the tests of rtf/interop/ros.hpp are skipped")
endif()

# rtf/fmt.hpp with fmt (libfmt-dev).
find_package(fmt CONFIG QUIET)
if(fmt_FOUND)
  add_executable(rtf_fmt_tests fmt.cpp)
  target_link_libraries(rtf_fmt_tests PRIVATE rtf_test_support fmt::fmt)
  catch_discover_tests(rtf_fmt_tests)
else()
  message(STATUS "rtf: fmt not found (libfmt-dev); the tests of rtf/fmt.hpp are skipped")
endif()

# rtf/interop/opencv.hpp against OpenCV's calib3d (libopencv-dev).
find_package(OpenCV QUIET COMPONENTS core calib3d)
if(OpenCV_FOUND)
  add_executable(rtf_opencv_tests opencv.cpp)
  target_include_directories(rtf_opencv_tests SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(rtf_opencv_tests PRIVATE rtf_test_support ${OpenCV_LIBS})
  catch_discover_tests(rtf_opencv_tests)
else()
  message(STATUS "rtf: OpenCV not found (libopencv-dev); the tests of rtf/interop/opencv.hpp are skipped")
endif()
