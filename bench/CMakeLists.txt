# Benchmarks (Google Benchmark), not part of ctest: build with --target rcac_bench.
find_package(benchmark REQUIRED)
# One executable: each system's benchmarks (<system>.cpp), whole processes and main (process.cpp).
file(GLOB RCAC_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(rcac_bench ${RCAC_BENCH_SOURCES})
target_link_libraries(rcac_bench PRIVATE rcac_engine benchmark::benchmark)
target_compile_options(rcac_bench PRIVATE -O3)
# The whole-process benchmarks spawn the rcac command line.
add_dependencies(rcac_bench rcac)
target_compile_definitions(rcac_bench PRIVATE RCAC_EXECUTABLE="$<TARGET_FILE:rcac>")
# The 50-digit type: rcac::mp50 against MPFR's in System A's nominal closed loop (<system>/mp50_backends.cpp;
# docs/SPEED.md). Built on request only: cmake --build build --target bench_mp50_backends.
file(GLOB RCAC_BENCH_MP50_BACKENDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/mp50_backends.cpp)
if(RCAC_MULTIPRECISION AND RCAC_MPFR_LIBRARY AND RCAC_GMP_LIBRARY AND RCAC_BENCH_MP50_BACKENDS)
  add_executable(bench_mp50_backends EXCLUDE_FROM_ALL ${RCAC_BENCH_MP50_BACKENDS})
  target_link_libraries(bench_mp50_backends PRIVATE rcac_reference ${RCAC_MPFR_LIBRARY} ${RCAC_GMP_LIBRARY})
endif()
