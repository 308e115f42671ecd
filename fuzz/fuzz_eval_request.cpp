// `rcac eval` requests, read and evaluated as the command does (engine/src/eval.cpp
// eval_request_text): every component, System B's included (plant, performance, rcac_step, igrf,
// orbit, dipole_allocation, magnetic_plant), with an inline scenario object or a built-in name.
// Input: one byte choosing the path and precision (byte % 3: fast double, reference long-double,
// reference double), then the request's JSON text.
// Findings: a crash, a sanitizer report, an exception other than the input errors, a response that
// is not a JSON object or does not serialize, or one without the component, path and precision.
#include "fuzz_common.hpp"

#include "rcac/engine/commands.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  static const char* const paths[][2] = {{"fast", "double"}, {"reference", "long-double"}, {"reference", "double"}};
  const auto& pp = paths[data[0] % 3];
  const std::string request(reinterpret_cast<const char*>(data) + 1, size - 1);
  // A scenario named by a file would read the file system; the fuzzer keeps to texts and built-ins.
  if (request.find('/') != std::string::npos) return 0;
  rcac_fuzz::expect_input_errors([&] {
    const nlohmann::json out = rcac::engine::eval_request_text(request, pp[0], pp[1]);
    if (!out.is_object()) rcac_fuzz::fail("eval: the response is not an object");
    if (!out.contains("component") || out["path"] != pp[0] || out["precision"] != pp[1])
      rcac_fuzz::fail("eval: the response lacks its component, path or precision");
    (void)out.dump();  // throws on invalid UTF-8: a finding (the request was valid JSON)
  });
  return 0;
}
