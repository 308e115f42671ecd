// Theta.csv of a golden case. Its only reader is `rcac golden verify` (engine/src/golden.cpp; the whole
// manifest path is fuzz_golden_manifest), which reads it with parse_csv, checks that
// the first column is k and that every row's k is a stored step, and compares the stored rows
// k <= K with re-simulated ones by compare_tables. This target does the same with the code of
// common/: parse_csv, the k checks (as golden.cpp writes them), and compare_tables of the stored
// table against itself with its rows k > K dropped, K taken from the input's length.
#include "fuzz_common.hpp"

#include "rcac/common/compare.hpp"
#include "rcac/common/csv.hpp"

#include <algorithm>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  rcac_fuzz::expect_input_errors([&] {
    const rcac::Table th = rcac::parse_csv(input, "Theta.csv");
    if (th.columns.empty() || th.columns[0] != "k") return;  // golden verify: "first column must be k"
    for (const auto& row : th.rows)
      if (row.size() != th.columns.size()) rcac_fuzz::fail("parse_csv: a row of the wrong length");
    const int K = static_cast<int>(size % 64);
    rcac::Table stored = th;
    stored.rows.erase(std::remove_if(stored.rows.begin(), stored.rows.end(),
                                     [&](const std::vector<std::string>& row) { return std::atoi(row[0].c_str()) > K; }),
                      stored.rows.end());
    const rcac::CompareResult r = rcac::compare_tables(stored, stored, {}, 1e-12, 1e-12);
    if (!r.within_tolerance) rcac_fuzz::fail("a Theta table is not within tolerance of itself");
    (void)rcac::table_to_csv(th);
  });
  return 0;
}
