# Benchmarks (Google Benchmark), not part of ctest: build with --target rcac_bench.
find_package(benchmark REQUIRED)
add_executable(rcac_bench bench_main.cpp)
target_link_libraries(rcac_bench PRIVATE rcac_fast rcac_reference benchmark::benchmark)
target_compile_options(rcac_bench PRIVATE -O3)
# The whole-process benchmarks spawn the rcac command line.
add_dependencies(rcac_bench rcac)
target_compile_definitions(rcac_bench PRIVATE RCAC_EXECUTABLE="$<TARGET_FILE:rcac>")
