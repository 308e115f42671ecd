// Benchmarks of the fast path and, for scale, the reference path in double and long double.
//   cmake --build build -j1 --target rcac_bench && ./build/bench/rcac_bench
//
// The pairs that justify keeping code of the fast path's own (docs/ARCHITECTURE.md):
//   BM_FastCmgRhs              vs BM_ReferenceCmgRhsDouble              (fast/.../systems/sgcmg/plant.hpp)
//   BM_FastRcacStepStructured  vs BM_ReferenceRcacUpdateDoubleSymmetric (fast/.../systems/sgcmg/controller.hpp)
//   BM_FastNominal50s          vs BM_ReferenceNominal50sDouble          (the whole loop)
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <benchmark/benchmark.h>

#include "rcac/common/noise.hpp"
#include "rcac/fast/systems/sgcmg/controller.hpp"
#include "rcac/fast/systems/sgcmg/plant.hpp"
#include "rcac/fast/systems/sgcmg/system.hpp"
#include "rcac/reference/systems/sgcmg/plant.hpp"
#include "rcac/reference/systems/sgcmg/rcac.hpp"
#include "rcac/reference/systems/sgcmg/system.hpp"
#include "rcac/fast/systems/magnetic/field.hpp"
#include "rcac/fast/systems/magnetic/orbit.hpp"
#include "rcac/fast/systems/magnetic/system.hpp"
#include "rcac/reference/systems/magnetic/earth_rotation.hpp"
#include "rcac/reference/systems/magnetic/igrf.hpp"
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

// ---- System B: IGRF-14 field at degree 13, orbit, Earth rotation ----
// Points along the Table 1 orbit (Earth-fixed at the default epoch), cycled so that no two
// consecutive evaluations share a position.
struct OrbitPoints {
  std::vector<Eigen::Vector3d> earth_fixed_m;
  OrbitPoints() {
    const fast::magnetic::CircularOrbit o;
    for (int k = 0; k < 64; ++k) {
      const double t = 87.7 * k;
      const double era = fast::magnetic::earth_rotation_angle_rad(2455197.5, t / 86400.0);
      earth_fixed_m.push_back(fast::magnetic::inertial_to_earth_fixed(era) * o.position_m(t));
    }
  }
};

// One evaluation of the degree-13 field by `method` at the next of the 64 orbit points.
void igrf_earth_fixed(benchmark::State& st, Eigen::Vector3d (fast::magnetic::IgrfField::*method)(const Eigen::Vector3d&) const) {
  const OrbitPoints pts;
  const fast::magnetic::IgrfField field(2010.0);
  std::size_t k = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize((field.*method)(pts.earth_fixed_m[k]));
    k = (k + 1) & 63;
  }
}
// The fast path's Cunningham recursion, and GeographicLib's Clenshaw summation, which the fast path
// used before the recursion and keeps as its check.
void BM_FastIgrfEarthFixedDegree13(benchmark::State& st) { igrf_earth_fixed(st, &fast::magnetic::IgrfField::earth_fixed_nT); }
BENCHMARK(BM_FastIgrfEarthFixedDegree13);
void BM_FastIgrfEarthFixedClenshawDegree13(benchmark::State& st) {
  igrf_earth_fixed(st, &fast::magnetic::IgrfField::earth_fixed_clenshaw_nT);
}
BENCHMARK(BM_FastIgrfEarthFixedClenshawDegree13);

void BM_FastIgrfGeodeticDegree13(benchmark::State& st) {
  const fast::magnetic::IgrfField field(2010.0);
  int k = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(field.xyz_geodetic_nT(0.02 * (k - 32), 0.1 * k, 450.0));
    k = (k + 1) & 63;
  }
}
BENCHMARK(BM_FastIgrfGeodeticDegree13);

void BM_FastIgrfSetDecimalYear(benchmark::State& st) {
  fast::magnetic::IgrfField field(2010.0);
  double y = 2010.0;
  for (auto _ : st) {
    field.set_decimal_year(y);
    y = y < 2011.0 ? y + 1e-4 : 2010.0;
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_FastIgrfSetDecimalYear);

// One sample of the inertial field on the orbit: position, ERA, rotation, field, rotation back.
void BM_FastOrbitFieldInertial(benchmark::State& st) {
  const fast::magnetic::CircularOrbit o;
  const fast::magnetic::IgrfField field(2010.0);
  double t = 0.0;
  for (auto _ : st) {
    const Eigen::Matrix3d R =
        fast::magnetic::inertial_to_earth_fixed(fast::magnetic::earth_rotation_angle_rad(2455197.5, t / 86400.0));
    benchmark::DoNotOptimize(Eigen::Vector3d(R.transpose() * field.earth_fixed_nT(R * o.position_m(t))));
    t += 10.0;
  }
}
BENCHMARK(BM_FastOrbitFieldInertial);

// System B's loop, one orbit (562 intervals of 10 s) of the uncontrolled plant, and the PD test
// controller through the dipole allocation (the field evaluated at every right-hand side).
void BM_FastMagneticUncontrolledOrbit(benchmark::State& st) {
  const Scenario sc = builtin_scenario("orbit-uncontrolled");
  for (auto _ : st) benchmark::DoNotOptimize(fast::magnetic::simulate(sc));
}
BENCHMARK(BM_FastMagneticUncontrolledOrbit)->Unit(benchmark::kMillisecond);

void BM_FastMagneticPdOrbit(benchmark::State& st) {
  Scenario sc = builtin_scenario("orbit-pd");
  sc.duration_s = 5620;
  for (auto _ : st) benchmark::DoNotOptimize(fast::magnetic::simulate(sc));
}
BENCHMARK(BM_FastMagneticPdOrbit)->Unit(benchmark::kMillisecond);

// The paper's controllers over 10 orbits (5615 samples of 10 s), fast path: the averaged RLS is
// 90×90, the decentralized 3 × 30×30. (Issue 9's target: 50 ms.)
void magnetic_rcac_10_orbits(benchmark::State& st, const char* name, double R_U) {
  Scenario sc = builtin_scenario(name);
  sc.magnetic().R_U = R_U;
  for (auto _ : st) benchmark::DoNotOptimize(fast::magnetic::simulate(sc));
}
void BM_FastMagneticRcacAveraged10Orbits(benchmark::State& st) { magnetic_rcac_10_orbits(st, "M2R-arbitrary-averaged", 1e-4); }
void BM_FastMagneticRcacDecentralized10Orbits(benchmark::State& st) {
  magnetic_rcac_10_orbits(st, "M2R-arbitrary-decentralized", 1e-4);
}
// The tunings of the golden traces, where each controller settles (docs/ERRATA.md B-4).
void BM_FastMagneticRcacAveragedSettling10Orbits(benchmark::State& st) {
  magnetic_rcac_10_orbits(st, "M2R-arbitrary-averaged", 3e-4);
}
void BM_FastMagneticRcacDecentralizedSettling10Orbits(benchmark::State& st) {
  magnetic_rcac_10_orbits(st, "M2S-cylinder-decentralized", 3e-3);
}
BENCHMARK(BM_FastMagneticRcacAveraged10Orbits)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FastMagneticRcacDecentralized10Orbits)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FastMagneticRcacAveragedSettling10Orbits)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FastMagneticRcacDecentralizedSettling10Orbits)->Unit(benchmark::kMillisecond);

// The 12 built-in scenarios of section VI as published (Table 2 tuning, 10 orbits each), one
// after another. (Issue 9's target: 2 s.)
void BM_FastMagnetic12PublishedScenarios(benchmark::State& st) {
  std::vector<Scenario> scenarios;
  for (const char* m : {"M2R", "M2S"})
    for (const char* i : {"sphere", "cylinder", "arbitrary"})
      for (const char* c : {"averaged", "decentralized"})
        scenarios.push_back(builtin_scenario(std::string(m) + "-" + i + "-" + c));
  for (auto _ : st)
    for (const Scenario& sc : scenarios) benchmark::DoNotOptimize(fast::magnetic::simulate(sc));
}
BENCHMARK(BM_FastMagnetic12PublishedScenarios)->Unit(benchmark::kMillisecond);

void BM_ReferenceMagneticUncontrolledOrbitLongDouble(benchmark::State& st) {
  const Scenario sc = builtin_scenario("orbit-uncontrolled");
  for (auto _ : st) benchmark::DoNotOptimize(reference::magnetic::simulate<LD>(sc));
}
BENCHMARK(BM_ReferenceMagneticUncontrolledOrbitLongDouble)->Unit(benchmark::kMillisecond);

// The reference recursion (reference/.../magnetic/igrf.hpp) at T, at the same points as the fast
// field's benchmark: at double it is the candidate a faster fast-path field would have to beat.
template <class T> void reference_igrf_earth_fixed(benchmark::State& st) {
  const OrbitPoints pts;
  std::vector<Vec3<T>> p;
  for (const auto& q : pts.earth_fixed_m) p.push_back(q.cast<T>());
  const auto coef = reference::magnetic::igrf14_at(T(2010));
  std::size_t k = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(reference::magnetic::field_earth_fixed_nT(coef, p[k]));
    k = (k + 1) & 63;
  }
}
void BM_ReferenceIgrfEarthFixedLongDouble(benchmark::State& st) { reference_igrf_earth_fixed<LD>(st); }
void BM_ReferenceIgrfEarthFixedDouble(benchmark::State& st) { reference_igrf_earth_fixed<double>(st); }
BENCHMARK(BM_ReferenceIgrfEarthFixedLongDouble);
BENCHMARK(BM_ReferenceIgrfEarthFixedDouble);

void BM_ReferenceIgrfCoefficientsAtDateLongDouble(benchmark::State& st) {
  LD y = 2010.0L;
  for (auto _ : st) {
    benchmark::DoNotOptimize(reference::magnetic::igrf14_at(y));
    y = y < 2011.0L ? y + 1e-4L : 2010.0L;
  }
}
BENCHMARK(BM_ReferenceIgrfCoefficientsAtDateLongDouble);

}  // namespace

BENCHMARK_MAIN();

extern char** environ;

// ---------------------------------------------------------------- whole processes
// `rcac run --path fast` of the nominal scenario as a user runs it: spawn, run, exit (issue 10's
// 5 ms target), with /bin/true spawned the same way as the floor that no command can beat.
namespace {
void spawn_and_wait(benchmark::State& state, std::vector<std::string> args) {
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  for (auto _ : state) {
    pid_t pid = 0;
    if (posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ) != 0) {
      state.SkipWithError("cannot start the process");
      break;
    }
    int status = 0;
    waitpid(pid, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      state.SkipWithError("the process failed");
      break;
    }
  }
  posix_spawn_file_actions_destroy(&actions);
}
}  // namespace

static void BM_ProcessRcacRunFastNominal(benchmark::State& state) {
  spawn_and_wait(state, {RCAC_EXECUTABLE, "run", "--path", "fast"});
}
BENCHMARK(BM_ProcessRcacRunFastNominal)->Unit(benchmark::kMillisecond)->UseRealTime();

static void BM_ProcessTrue(benchmark::State& state) { spawn_and_wait(state, {"/bin/true"}); }
BENCHMARK(BM_ProcessTrue)->Unit(benchmark::kMillisecond)->UseRealTime();

// `rcac eval --lines --jobs N --path fast` with 100 000 plant requests (distinct gimbal angles and
// rates) through one process: items per second is the throughput an outside implementation checked at
// 10⁵ points gets (the goal is ≥ 100 000/s), process start and the writing of the responses included.
static void BM_ProcessRcacEvalLinesFastPlant100k(benchmark::State& state) {
  constexpr int kLines = 100000;
  char path[] = "/tmp/rcac_bench_eval_lines_XXXXXX";
  const int fd = mkstemp(path);
  if (fd < 0) {
    state.SkipWithError("cannot create the request file");
    return;
  }
  std::string text;
  for (int i = 0; i < kLines; ++i) {
    const double a = 1e-4 * i;
    text += "{\"component\":\"plant\",\"state\":{\"R\":[[1,0,0],[0,1,0],[0,0,1]],\"omega\":[" + std::to_string(0.01 + a) +
            ",0.02,-0.03],\"gimbal_angle\":[" + std::to_string(a) + ",0.5,-0.25,1.0]},\"u\":[0.1,-0.2," +
            std::to_string(0.3 - a) + ",0.05]}\n";
  }
  const bool written = write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
  close(fd);
  if (!written) {
    state.SkipWithError("cannot write the request file");
  } else {
    spawn_and_wait(state, {RCAC_EXECUTABLE, "eval", "--lines", "--jobs", std::to_string(state.range(0)), "--path", "fast",
                           "--request", path});
    state.SetItemsProcessed(state.iterations() * kLines);
  }
  unlink(path);
}
BENCHMARK(BM_ProcessRcacEvalLinesFastPlant100k)->Arg(1)->Arg(2)->ArgName("jobs")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
