# The tests of rtf's concurrency rules (threads reading a FrameTree while another sets it).
# They run in every test build, and under ThreadSanitizer in the ci-thread preset, which
# builds them alone (RTF_ONLY_CONCURRENCY_TESTS).
find_package(Threads REQUIRED)
add_executable(rtf_concurrency_tests frame_tree_threads.cpp)
target_link_libraries(rtf_concurrency_tests PRIVATE rtf_test_support Threads::Threads)
catch_discover_tests(rtf_concurrency_tests)
