// Benchmarks of System A's fast path and, for scale, its reference path in double and long double.
// The pairs that justify keeping code of the fast path's own (docs/ARCHITECTURE.md):
//   BM_FastCmgRhs              vs BM_ReferenceCmgRhsDouble              (fast/.../systems/sgcmg/plant.hpp)
//   BM_FastRcacStepStructured  vs BM_ReferenceRcacUpdateDoubleSymmetric (fast/.../systems/sgcmg/controller.hpp)
//   BM_FastNominal50s          vs BM_ReferenceNominal50sDouble          (the whole loop)
#include <benchmark/benchmark.h>

#include "rcac/common/noise.hpp"
#include "rcac/fast/systems/sgcmg/controller.hpp"
#include "rcac/fast/systems/sgcmg/plant.hpp"
#include "rcac/fast/systems/sgcmg/system.hpp"
#include "rcac/reference/systems/sgcmg/plant.hpp"
#include "rcac/reference/systems/sgcmg/rcac.hpp"
#include "rcac/reference/systems/sgcmg/system.hpp"
// (simulate<double> of System A is instantiated in reference/src/systems/sgcmg/closed_loop_double.cpp.)

namespace {

using namespace rcac;
using LD = long double;
namespace fsg = rcac::fast::sgcmg;
namespace rsg = rcac::reference::sgcmg;

// ---- closed loops ----
void BM_FastNominal50s(benchmark::State& st) {
  const Scenario sc = builtin_scenario("nominal");
  for (auto _ : st) benchmark::DoNotOptimize(fsg::simulate(sc));
}
BENCHMARK(BM_FastNominal50s)->Unit(benchmark::kMillisecond);

void BM_FastGimbalLock400s(benchmark::State& st) {
  const Scenario sc = builtin_scenario("gimbal-lock");
  for (auto _ : st) benchmark::DoNotOptimize(fsg::simulate(sc));
}
BENCHMARK(BM_FastGimbalLock400s)->Unit(benchmark::kMillisecond);

void BM_FastNominal50sDenseSymmetric(benchmark::State& st) {
  const Scenario sc = builtin_scenario("nominal");
  fsg::FastSettings fs;
  fs.allow_structured = false;
  for (auto _ : st) benchmark::DoNotOptimize(fsg::simulate(sc, fs));
}
BENCHMARK(BM_FastNominal50sDenseSymmetric)->Unit(benchmark::kMillisecond);

void BM_ReferenceNominal50sDouble(benchmark::State& st) {
  const Scenario sc = builtin_scenario("nominal");
  for (auto _ : st) benchmark::DoNotOptimize(rsg::simulate<double>(sc));
}
BENCHMARK(BM_ReferenceNominal50sDouble)->Unit(benchmark::kMillisecond);

void BM_ReferenceNominal50sLongDouble(benchmark::State& st) {
  const Scenario sc = builtin_scenario("nominal");
  for (auto _ : st) benchmark::DoNotOptimize(rsg::simulate<LD>(sc));
}
BENCHMARK(BM_ReferenceNominal50sLongDouble)->Unit(benchmark::kMillisecond);

// ---- one RCAC step (nominal dimensions: l_u = 4, l_z = 7, n_c = 2, l_Θ = 88) ----
// Inputs: a fixed pool of closed-loop-shaped z; the state is restored periodically (untimed) so
// the timing is that of a typical step, not of a covariance shrunk by millions of updates.
struct StepData {
  std::vector<fsg::Vec7> z;
  StepData() {
    NoiseStream n(3);
    for (int k = 0; k < 256; ++k) {
      fsg::Vec7 v;
      for (int i = 0; i < 7; ++i) v(i) = (i < 3 ? 0.1 : 1.0) * n.next_gaussian();
      z.push_back(v);
    }
  }
};

// fast::sgcmg::Controller; allow_structured = false runs its dense fallback, the reference
// controller at double (reference::sgcmg::RcacController<double>).
void fast_controller_step(benchmark::State& st, bool allow_structured) {
  const fsg::RcacConfig c = rsg::make_rcac_config<double>(builtin_scenario("nominal"));
  const StepData d;
  fsg::SmallVec u;
  fsg::Controller ctl(c, allow_structured);
  int k = 0;
  for (auto _ : st) {
    ctl.step(k, d.z[k % 256], u);
    benchmark::DoNotOptimize(u.data());
    if (++k == 4096) {  // keep P typical
      st.PauseTiming();
      ctl = fsg::Controller(c, allow_structured);
      k = 0;
      st.ResumeTiming();
    }
  }
}
void BM_FastRcacStepStructured(benchmark::State& st) { fast_controller_step(st, true); }
void BM_FastRcacStepDenseSymmetric(benchmark::State& st) { fast_controller_step(st, false); }
BENCHMARK(BM_FastRcacStepStructured);
BENCHMARK(BM_FastRcacStepDenseSymmetric)->Unit(benchmark::kMicrosecond);

// reference::sgcmg::rcac_update<T>, dense, with the given covariance form.
template <class T> void reference_update(benchmark::State& st, CovarianceUpdate form) {
  Scenario sc = builtin_scenario("nominal");
  sc.sgcmg().options.covariance_update = form;
  const auto c = rsg::make_rcac_config<T>(sc);
  const StepData d;
  const auto s0 = rsg::initial_rcac_state(c);
  const int p = c.phi_dim();
  VecX<T> phi_prev(p), phi(p), u_prev(c.l_u), z(c.l_z);
  NoiseStream n(9);
  for (int i = 0; i < p; ++i) phi_prev(i) = T(n.next_gaussian()), phi(i) = T(n.next_gaussian());
  for (int i = 0; i < c.l_u; ++i) u_prev(i) = T(0.1 * n.next_gaussian());
  VecX<T> Theta = s0.Theta;
  MatX<T> P = s0.P;
  int k = 0;
  for (auto _ : st) {
    z = d.z[k % 256].cast<T>();
    rsg::rcac_update<T>(c, Theta, P, phi_prev, u_prev, z, phi);
    benchmark::DoNotOptimize(Theta.data());
    if (++k == 256) {
      st.PauseTiming();
      Theta = s0.Theta;
      P = s0.P;
      k = 0;
      st.ResumeTiming();
    }
  }
}
void BM_ReferenceRcacUpdateDoubleLiteral(benchmark::State& st) { reference_update<double>(st, CovarianceUpdate::Literal); }
void BM_ReferenceRcacUpdateDoubleSymmetric(benchmark::State& st) { reference_update<double>(st, CovarianceUpdate::Symmetric); }
void BM_ReferenceRcacUpdateLongDoubleSymmetric(benchmark::State& st) { reference_update<LD>(st, CovarianceUpdate::Symmetric); }
BENCHMARK(BM_ReferenceRcacUpdateDoubleLiteral)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ReferenceRcacUpdateDoubleSymmetric)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ReferenceRcacUpdateLongDoubleSymmetric)->Unit(benchmark::kMicrosecond);

// ---- one plant right-hand side, at the same state and control ----
void BM_FastCmgRhs(benchmark::State& st) {
  const fsg::CmgPlant p = fsg::make_cmg_plant(builtin_scenario("nominal").sgcmg());
  fsg::CmgState x, xd;
  Eigen::Map<fsg::Mat3>(x.data()) = reference::rodrigues(0.7, fsg::Vec3(1, 2, 3));
  x.segment<3>(9) = fsg::Vec3(0.1, -0.05, 0.02);
  x.tail<4>() = fsg::Vec4(0.3, -1.2, 2.0, 0.5);
  const fsg::Vec4 u(0.1, -0.2, 0.3, 0.05);
  for (auto _ : st) {
    benchmark::DoNotOptimize(x.data());
    fsg::cmg_rhs(p, x, u, xd);
    benchmark::DoNotOptimize(xd.data());
  }
}
BENCHMARK(BM_FastCmgRhs);

// reference::sgcmg::cmg_rhs<T> at the state of BM_FastCmgRhs.
template <class T> void reference_cmg_rhs(benchmark::State& st) {
  const auto p = rsg::make_cmg_plant<T>(builtin_scenario("nominal").sgcmg());
  const VecX<T> x = rsg::pack_state<T>(reference::rodrigues<T>(T(0.7), Vec3<T>(T(1), T(2), T(3))),
                                       Vec3<T>(T(0.1), T(-0.05), T(0.02)),
                                       (VecX<T>(4) << T(0.3), T(-1.2), T(2.0), T(0.5)).finished());
  const VecX<T> u = (VecX<T>(4) << T(0.1), T(-0.2), T(0.3), T(0.05)).finished();
  for (auto _ : st) benchmark::DoNotOptimize(rsg::cmg_rhs<T>(p, x, u));
}
void BM_ReferenceCmgRhsDouble(benchmark::State& st) { reference_cmg_rhs<double>(st); }
void BM_ReferenceCmgRhsLongDouble(benchmark::State& st) { reference_cmg_rhs<LD>(st); }
BENCHMARK(BM_ReferenceCmgRhsDouble);
BENCHMARK(BM_ReferenceCmgRhsLongDouble);

}  // namespace
