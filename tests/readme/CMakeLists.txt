# The README's code blocks are the tested code (tests/unit/readme_tour.cpp); the harness test
# proves the check notices a drifted line.
add_test(NAME "readme: the tour's code blocks are the code readme_tour.cpp checks"
  COMMAND ${CMAKE_COMMAND} "-DREADME=${PROJECT_SOURCE_DIR}/README.md"
    "-DTOUR=${PROJECT_SOURCE_DIR}/tests/unit/readme_tour.cpp" -P "${CMAKE_CURRENT_SOURCE_DIR}/check_snippets.cmake")
add_test(NAME "readme: the ROS messages block is the code tests/peers/ros.cpp checks"
  COMMAND ${CMAKE_COMMAND} "-DREADME=${PROJECT_SOURCE_DIR}/README.md" "-DTOUR=${PROJECT_SOURCE_DIR}/tests/peers/ros.cpp"
    "-DPAIRS=### ROS messages|ros" -P "${CMAKE_CURRENT_SOURCE_DIR}/check_snippets.cmake")
add_test(NAME "readme: the OpenCV block is the code tests/peers/opencv.cpp checks"
  COMMAND ${CMAKE_COMMAND} "-DREADME=${PROJECT_SOURCE_DIR}/README.md" "-DTOUR=${PROJECT_SOURCE_DIR}/tests/peers/opencv.cpp"
    "-DPAIRS=### OpenCV arrays|opencv" -P "${CMAKE_CURRENT_SOURCE_DIR}/check_snippets.cmake")
add_test(NAME "readme: harness: a drifted line fails the check"
  COMMAND ${CMAKE_COMMAND} "-DREADME=${PROJECT_SOURCE_DIR}/README.md"
    "-DTOUR=${CMAKE_CURRENT_SOURCE_DIR}/harness/drifted_tour.txt" -P "${CMAKE_CURRENT_SOURCE_DIR}/check_snippets.cmake")
set_tests_properties("readme: harness: a drifted line fails the check" PROPERTIES WILL_FAIL TRUE)
