# A downstream project that finds an installed rtf.
cmake_minimum_required(VERSION 3.23)
project(rtf_find_package_consumer LANGUAGES CXX)
find_package(rtf 0.1 CONFIG REQUIRED)
add_executable(rtf_consumer ../consumer.cpp)
target_link_libraries(rtf_consumer PRIVATE rtf::rtf)
