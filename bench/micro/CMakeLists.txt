# Micro-benchmarks (Google Benchmark): costs of the planner's inner operations. They measure;
# they are not tests. Run: build/bench/micro/bench_micro
find_package(benchmark)
if(NOT benchmark_FOUND)
  message(FATAL_ERROR "the micro-benchmarks need Google Benchmark: run tools/install-deps.sh "
                      "--tests, or configure with -DJIST_BUILD_BENCHMARKS=OFF")
endif()
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cc)
add_executable(bench_micro ${bench_sources})
target_link_libraries(bench_micro PRIVATE jist_all benchmark::benchmark benchmark::benchmark_main)
