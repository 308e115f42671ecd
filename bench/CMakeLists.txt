# Benchmarks (Google Benchmark), not part of ctest: build with --target rcac_bench.
find_package(benchmark REQUIRED)
add_executable(rcac_bench bench_main.cpp)
target_link_libraries(rcac_bench PRIVATE rcac_fast rcac_magnetic_fast rcac_reference benchmark::benchmark)
target_compile_options(rcac_bench PRIVATE -O3)
