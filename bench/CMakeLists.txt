# rtf_bench: Google Benchmark comparisons of rtf against the code its users write today,
# measured side by side in one run and summarised as ratios.
rtf_require_package(benchmark
  DEBIAN libbenchmark-dev BREW google-benchmark VCPKG benchmark
  WHY "rtf_bench is built on Google Benchmark")

file(GLOB _bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(rtf_bench ${_bench_sources})
target_link_libraries(rtf_bench PRIVATE rtf::rtf rtf_warnings benchmark::benchmark)

set(RTF_BENCH_ARGS "" CACHE STRING "Extra arguments for rtf_bench when the bench preset runs it")
