# libFuzzer targets of the readers (fuzz/README.md). Built only in the instrumented clang build,
# which is the main project configured as tests/toolchains/instrumented_build.sh does:
#   CC=clang-14 CXX=clang++-14 cmake -S . -B build/instrumented -DRCAC_SANITIZE=ON -DRCAC_MULTIPRECISION=OFF
# Every library there is compiled with ASan + UBSan and -fsanitize=fuzzer-no-link (top-level
# CMakeLists.txt), so the targets below only add libFuzzer's main. The readers of the CLI (eval
# requests, golden manifests) come from rcac_engine, without the multiprecision units.
foreach(t fuzz_scenario_json fuzz_trace_csv fuzz_theta_csv fuzz_eval_request fuzz_golden_manifest)
  add_executable(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE rcac_engine)
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
endforeach()
