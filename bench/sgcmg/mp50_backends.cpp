// Would MPFR make the 50-digit reference faster? The nominal closed loop (simulate<T>, default
// settings, as `rcac run --precision mp50`) in three 50-digit types with the same 168-bit
// significand: rcac::mp50 (Boost cpp_bin_float<50>, the project's), mpfr_float_backend<50> (heap
// limbs) and mpfr_float_backend<50, allocate_stack>. Prints the wall time, the integrator's work
// (identical in the three) and the last sample to 45 digits, for the digits of agreement.
// Not part of the default build (docs/SPEED.md, "The 50-digit type"):
//   cmake --build build --target bench_mp50_backends
//   farm-bench -n 3 --warmup 0 --vs "build/bench/bench_mp50_backends mp50" -- build/bench/bench_mp50_backends mpfr50s
#include "rcac/reference/systems/sgcmg/system.hpp"

#include <boost/multiprecision/mpfr.hpp>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>

namespace bench_types {
using mpfr50 = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<50>, boost::multiprecision::et_off>;
using mpfr50_stack = boost::multiprecision::number<
    boost::multiprecision::mpfr_float_backend<50, boost::multiprecision::allocate_stack>, boost::multiprecision::et_off>;
}  // namespace bench_types

namespace rcac::reference::sgcmg {
template RunResult<bench_types::mpfr50> simulate<bench_types::mpfr50>(const Scenario&,
                                                                      const RunSettings<bench_types::mpfr50>&);
template RunResult<bench_types::mpfr50_stack> simulate<bench_types::mpfr50_stack>(
    const Scenario&, const RunSettings<bench_types::mpfr50_stack>&);
}  // namespace rcac::reference::sgcmg

namespace {
namespace ref = rcac::reference::sgcmg;

template <class T> void run(const char* label) {
  const rcac::Scenario sc = rcac::builtin_scenario("nominal");
  const ref::RunSettings<T> settings;  // default tolerance ε^(5/6), as rcac run without --tolerance
  const auto t0 = std::chrono::steady_clock::now();
  const ref::RunResult<T> r = ref::simulate<T>(sc, settings);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%s: wall %.3f s, %zu samples, %ld right-hand sides, %ld accepted, %ld rejected steps\n", label, wall_s,
              r.samples.size(), static_cast<long>(r.integrator.stats.rhs_evaluations),
              static_cast<long>(r.integrator.stats.accepted_steps), static_cast<long>(r.integrator.stats.rejected_steps));
  const auto& last = r.samples.back();
  for (int i = 0; i < 3; ++i)
    std::cout << label << " omega_" << i + 1 << " " << last.omega_rad_s(i).str(45, std::ios_base::scientific) << "\n";
  for (Eigen::Index i = 0; i < last.gimbal_angle_rad.size(); ++i)
    std::cout << label << " theta_" << i + 1 << " " << last.gimbal_angle_rad(i).str(45, std::ios_base::scientific) << "\n";
}
}  // namespace

int main(int argc, char** argv) {
  const std::string which = argc > 1 ? argv[1] : "all";
  if (which != "all" && which != "mp50" && which != "mpfr50" && which != "mpfr50s") {
    std::fprintf(stderr, "usage: bench_mp50_backends [all|mp50|mpfr50|mpfr50s]\n");
    return 2;
  }
  if (which == "mp50" || which == "all") run<rcac::mp50>("mp50");
  if (which == "mpfr50" || which == "all") run<bench_types::mpfr50>("mpfr50");
  if (which == "mpfr50s" || which == "all") run<bench_types::mpfr50_stack>("mpfr50s");
}
