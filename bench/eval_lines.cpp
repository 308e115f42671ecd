// Benchmarks of `rcac eval --lines` inside one process, phase by phase, for one fast `plant` request
// (the request of BM_ProcessRcacEvalLinesFastPlant100k in process.cpp): where the time of a line goes.
//   BM_EvalLineParse     the strict JSON parse of the request line
//   BM_EvalLineEvaluate  eval_request_text: parse, checks, the plant, the response as JSON
//   BM_EvalLineDump      the response JSON → its text
//   BM_EvalLineWhole     eval_line(...).dump(): one line of --lines --jobs 1, without the I/O
#include <benchmark/benchmark.h>

#include "rcac/common/json.hpp"
#include "rcac/engine/commands.hpp"

#include <string>

namespace {

const std::string kPlantRequest =
    "{\"component\":\"plant\",\"state\":{\"R\":[[1,0,0],[0,1,0],[0,0,1]],\"omega\":[0.010100,0.02,-0.03],"
    "\"gimbal_angle\":[0.000100,0.5,-0.25,1.0]},\"u\":[0.1,-0.2,0.299900,0.05]}";

void BM_EvalLineParse(benchmark::State& st) {
  for (auto _ : st) benchmark::DoNotOptimize(rcac::parse_json_strict(kPlantRequest, "request"));
}
BENCHMARK(BM_EvalLineParse);

void BM_EvalLineEvaluate(benchmark::State& st) {
  for (auto _ : st) benchmark::DoNotOptimize(rcac::engine::eval_request_text(kPlantRequest, "fast", ""));
}
BENCHMARK(BM_EvalLineEvaluate);

void BM_EvalLineDump(benchmark::State& st) {
  const nlohmann::json response = rcac::engine::eval_request_text(kPlantRequest, "fast", "");
  for (auto _ : st) benchmark::DoNotOptimize(response.dump());
}
BENCHMARK(BM_EvalLineDump);

void BM_EvalLineWhole(benchmark::State& st) {
  bool failed = false;
  for (auto _ : st) benchmark::DoNotOptimize(rcac::engine::eval_line(kPlantRequest, 1, "fast", "", failed).dump());
  if (failed) st.SkipWithError("the request failed");
}
BENCHMARK(BM_EvalLineWhole);

}  // namespace
