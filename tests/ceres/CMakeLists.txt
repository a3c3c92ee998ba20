# rtf/ceres.hpp against Ceres' own manifold test helpers, when Ceres (2.1 or later) and
# GoogleTest with GoogleMock are installed (Debian/Ubuntu: libceres-dev libgtest-dev
# libgmock-dev); the helpers are written for GoogleTest.
find_package(Ceres 2.1 QUIET)
find_package(GTest QUIET)
find_library(RTF_GMOCK_LIBRARY gmock)
find_path(RTF_CERES_TEST_UTILS ceres/manifold_test_utils.h)
if(NOT Ceres_FOUND OR NOT GTest_FOUND OR NOT RTF_GMOCK_LIBRARY OR NOT RTF_CERES_TEST_UTILS)
  message(STATUS "rtf: Ceres 2.1 with GoogleTest and GoogleMock not found; rtf/ceres.hpp's tests are not built")
  return()
endif()
add_executable(rtf_ceres_tests manifold.cpp)
target_link_libraries(rtf_ceres_tests PRIVATE rtf::rtf rtf_warnings Ceres::ceres GTest::gtest_main ${RTF_GMOCK_LIBRARY})
include(GoogleTest)
gtest_discover_tests(rtf_ceres_tests TEST_PREFIX "ceres: ")
