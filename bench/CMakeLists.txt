# Micro-benchmarks (Google Benchmark): costs of the planner's inner operations. They measure;
# they are not tests. Run: build/bench/bench_micro
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cc)
add_executable(bench_micro ${bench_sources})
target_link_libraries(bench_micro PRIVATE jist_all benchmark::benchmark benchmark::benchmark_main)
