// Both paths against the golden traces of golden/ (50-digit reference path, see golden/README.md):
// per channel the normwise digits of agreement, how they evolve per 10 s window, and the first
// sample where agreement drops below 6 digits. Limits: golden/<case>/limits.json.
//
// Metric: per channel, normwise digits d = −log10(max_k |x_k − g_k| / scale) over the trace, with
// scale the largest |g| of the channel's family (R_B, omega, gimbal_angle, z, u, …), at least its
// floor (rcac/common/accuracy.hpp: digits_of_agreement, family_scales); a path passes when the
// smallest d over the compared channels is at least its case's limit. Each limit is the measured
// value (printed here; also in the case's limits.json) rounded down, less one digit: a one-ulp
// change in a libm result grows through the closed loop as the path's own rounding does, so a
// factor of 10 covers another platform; more would hide a real change of method.
#include <gtest/gtest.h>

#include "rcac/engine/engine.hpp"
#include "rcac/scenario/scenario_json.hpp"
#include "rcac/common/trace.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace rcac {
namespace {
namespace fs = std::filesystem;

struct Agreement {
  double min_digits = 40;
  std::string worst_channel;
};

long double value(const std::string& s) { return std::strtold(s.c_str(), nullptr); }

/// Normwise digits per channel, per-window digits, and the first sample below 6 digits.
Agreement compare_and_report(const std::string& label, const Table& golden, const Table& cand) {
  std::map<std::string, size_t> cand_col;
  for (size_t j = 0; j < cand.columns.size(); ++j) cand_col[cand.columns[j]] = j;
  const size_t rows = std::min(golden.rows.size(), cand.rows.size());
  EXPECT_EQ(golden.rows.size(), cand.rows.size()) << label;
  size_t t_col = 0;
  for (size_t j = 0; j < golden.columns.size(); ++j) if (golden.columns[j] == "t_s") t_col = j;
  // Differences are measured against the largest value of the channel's family (family_scales),
  // because some channels are zero in exact arithmetic by symmetry (e.g. R_B_12 in the slew about
  // e₂): the golden holds their rounding noise (~1e-45), and relative to it any other path would show
  // no digits at all.
  const std::map<std::string, long double> family_max = family_scales<long double>(golden);
  std::printf("%s: %zu samples\n  %-18s %12s %12s %8s %14s  digits per 10 s window\n", label.c_str(), rows, "channel",
              "max |diff|", "max |family|", "digits", "first < 6 (s)");
  WorstChannel worst(40);
  for (size_t j = 0; j < golden.columns.size(); ++j) {
    const std::string& name = golden.columns[j];
    if (name == "k" || name == "t_s" || !counts_toward_min_digits(name)) continue;
    EXPECT_TRUE(cand_col.count(name)) << label << ": candidate lacks " << name;
    if (!cand_col.count(name)) continue;
    const long double max_g = family_max.at(channel_family(name));
    long double max_d = 0;
    std::vector<long double> window_max;
    double first_below = NAN;
    for (size_t i = 0; i < rows; ++i) {
      const long double d = std::fabs(value(cand.rows[i][cand_col[name]]) - value(golden.rows[i][j]));
      max_d = std::max(max_d, d);
      const size_t w = static_cast<size_t>(value(golden.rows[i][t_col]) / 10);
      if (window_max.size() <= w) window_max.resize(w + 1, 0);
      window_max[w] = std::max(window_max[w], d);
      if (std::isnan(first_below) && d > 1e-6L * max_g) first_below = static_cast<double>(value(golden.rows[i][t_col]));
    }
    const double digits = digits_of_agreement(max_d, max_g, 40.0);
    std::printf("  %-18s %12.3Le %12.3Le %8.2f %14s ", name.c_str(), max_d, max_g, digits,
                std::isnan(first_below) ? "never" : std::to_string(first_below).c_str());
    for (long double wm : window_max) std::printf(" %5.1f", digits_of_agreement(wm, max_g, 40.0));
    std::printf("\n");
    worst.add(name, digits);
  }
  std::printf("  => smallest: %.2f digits (%s)\n", worst.digits, worst.column.c_str());
  return {worst.digits, worst.column};
}

std::vector<fs::path> golden_dirs() {
  std::vector<fs::path> dirs;
  for (const auto& e : fs::directory_iterator(fs::path(RCAC_SOURCE_DIR) / "golden"))
    if (e.is_directory() && fs::exists(e.path() / "manifest.json")) dirs.push_back(e.path());
  std::sort(dirs.begin(), dirs.end());
  return dirs;
}

TEST(GoldenComparison, BothPathsAgreeWithEveryGoldenTraceToTheStatedDigits) {
  const auto dirs = golden_dirs();
  ASSERT_FALSE(dirs.empty()) << "no golden traces found";
  for (const fs::path& dir : dirs) {
    const std::string name = dir.filename().string();
    std::ifstream in(dir / "manifest.json");
    const nlohmann::json manifest = nlohmann::json::parse(in);
    const Scenario sc = scenario_from_json(manifest.at("scenario"));
    const Table golden = read_csv((dir / "trace.csv").string());
    engine::RunRequest req;
    req.max_intervals = static_cast<int>(golden.rows.size()) - 1;
    ASSERT_TRUE(fs::exists(dir / "limits.json")) << "no limits stated for golden/" << name << " (limits.json)";
    std::ifstream limits_in(dir / "limits.json");
    const nlohmann::json limits = nlohmann::json::parse(limits_in);
    const engine::RunOutcome fast = engine::run_engine("fast", "double", sc, req);
    const Agreement af = compare_and_report(name + " | fast double", golden, fast.trace);
    EXPECT_GE(af.min_digits, limits.at("fast_double_digits").get<double>()) << name << " fast: " << af.worst_channel;
    const engine::RunOutcome ld = engine::run_engine("reference", "long-double", sc, req);
    const Agreement al = compare_and_report(name + " | reference long double", golden, ld.trace);
    EXPECT_GE(al.min_digits, limits.at("reference_long_double_digits").get<double>())
        << name << " long double: " << al.worst_channel;
  }
}

}  // namespace
}  // namespace rcac
