# Benchmarks (Google Benchmark), not part of ctest: build with --target rcac_bench.
find_package(benchmark REQUIRED)
# One executable: each system's benchmarks (<system>.cpp), whole processes and main (process.cpp).
file(GLOB RCAC_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(rcac_bench ${RCAC_BENCH_SOURCES})
target_link_libraries(rcac_bench PRIVATE rcac_fast rcac_reference benchmark::benchmark)
target_compile_options(rcac_bench PRIVATE -O3)
# The whole-process benchmarks spawn the rcac command line.
add_dependencies(rcac_bench rcac)
target_compile_definitions(rcac_bench PRIVATE RCAC_EXECUTABLE="$<TARGET_FILE:rcac>")
