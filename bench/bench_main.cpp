// Benchmarks of the fast path and, for scale, the reference path in long double.
//   cmake --build build -j1 --target rcac_bench && ./build/bench/rcac_bench
#include <benchmark/benchmark.h>

#include "rcac/common/noise.hpp"
#include "rcac/fast/closed_loop.hpp"
#include "rcac/fast/plant.hpp"
#include "rcac/fast/rcac.hpp"
#include "rcac/fast/systems/magnetic/field.hpp"
#include "rcac/fast/systems/magnetic/orbit.hpp"
#include "rcac/reference/closed_loop.hpp"
#include "rcac/reference/plant.hpp"
#include "rcac/reference/rcac.hpp"
#include "rcac/reference/systems/magnetic/earth_rotation.hpp"
#include "rcac/reference/systems/magnetic/igrf.hpp"

namespace {

using namespace rcac;
using LD = long double;

// ---- closed loops ----
void BM_FastNominal50s(benchmark::State& st) {
  const Scenario sc = builtin_scenario("nominal");
  for (auto _ : st) benchmark::DoNotOptimize(fast::simulate(sc));
}
BENCHMARK(BM_FastNominal50s)->Unit(benchmark::kMillisecond);

void BM_FastGimbalLock400s(benchmark::State& st) {
  const Scenario sc = builtin_scenario("gimbal-lock");
  for (auto _ : st) benchmark::DoNotOptimize(fast::simulate(sc));
}
BENCHMARK(BM_FastGimbalLock400s)->Unit(benchmark::kMillisecond);

void BM_FastNominal50sDenseSymmetric(benchmark::State& st) {
  const Scenario sc = builtin_scenario("nominal");
  fast::FastSettings fs;
  fs.allow_structured = false;
  for (auto _ : st) benchmark::DoNotOptimize(fast::simulate(sc, fs));
}
BENCHMARK(BM_FastNominal50sDenseSymmetric)->Unit(benchmark::kMillisecond);

void BM_ReferenceNominal50sLongDouble(benchmark::State& st) {
  const Scenario sc = builtin_scenario("nominal");
  for (auto _ : st) benchmark::DoNotOptimize(reference::simulate<LD>(sc));
}
BENCHMARK(BM_ReferenceNominal50sLongDouble)->Unit(benchmark::kMillisecond);

// ---- one RCAC step (nominal dimensions: l_u = 4, l_z = 7, n_c = 2, l_Θ = 88) ----
// Inputs: a fixed pool of closed-loop-shaped z; the state is restored periodically (untimed) so
// the timing is that of a typical step, not of a covariance shrunk by millions of updates.
struct StepData {
  std::vector<fast::Vec7> z;
  StepData() {
    NoiseStream n(3);
    for (int k = 0; k < 256; ++k) {
      fast::Vec7 v;
      for (int i = 0; i < 7; ++i) v(i) = (i < 3 ? 0.1 : 1.0) * n.next_gaussian();
      z.push_back(v);
    }
  }
};

void BM_FastRcacStepStructured(benchmark::State& st) {
  const fast::RcacConfig c = fast::make_rcac_config(builtin_scenario("nominal"));
  const StepData d;
  fast::SmallVec u;
  fast::Controller ctl(c, true);
  int k = 0;
  for (auto _ : st) {
    ctl.step(k, d.z[k % 256], u);
    benchmark::DoNotOptimize(u.data());
    if (++k == 4096) {  // keep P typical
      st.PauseTiming();
      ctl = fast::Controller(c, true);
      k = 0;
      st.ResumeTiming();
    }
  }
}
BENCHMARK(BM_FastRcacStepStructured);

void BM_FastRcacStepDenseSymmetric(benchmark::State& st) {
  const fast::RcacConfig c = fast::make_rcac_config(builtin_scenario("nominal"));
  const StepData d;
  fast::SmallVec u;
  fast::Controller ctl(c, false);
  int k = 0;
  for (auto _ : st) {
    ctl.step(k, d.z[k % 256], u);
    benchmark::DoNotOptimize(u.data());
    if (++k == 4096) {
      st.PauseTiming();
      ctl = fast::Controller(c, false);
      k = 0;
      st.ResumeTiming();
    }
  }
}
BENCHMARK(BM_FastRcacStepDenseSymmetric)->Unit(benchmark::kMicrosecond);

// reference::rcac_update<T>, dense, with the given covariance form.
template <class T> void reference_update(benchmark::State& st, CovarianceUpdate form) {
  Scenario sc = builtin_scenario("nominal");
  sc.options.covariance_update = form;
  const auto c = reference::make_rcac_config<T>(sc);
  const StepData d;
  auto s0 = reference::initial_rcac_state(c);
  const int p = c.phi_dim();
  VecX<T> phi_prev(p), phi(p), u_prev(c.l_u), z(c.l_z);
  NoiseStream n(9);
  for (int i = 0; i < p; ++i) phi_prev(i) = T(n.next_gaussian()), phi(i) = T(n.next_gaussian());
  for (int i = 0; i < c.l_u; ++i) u_prev(i) = T(0.1 * n.next_gaussian());
  VecX<T> theta = s0.theta;
  MatX<T> P = s0.P;
  int k = 0;
  for (auto _ : st) {
    z = d.z[k % 256].cast<T>();
    reference::rcac_update<T>(c, theta, P, phi_prev, u_prev, z, phi);
    benchmark::DoNotOptimize(theta.data());
    if (++k == 256) {
      st.PauseTiming();
      theta = s0.theta;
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

// ---- one plant right-hand side ----
void BM_FastCmgRhs(benchmark::State& st) {
  const fast::CmgPlant p = fast::make_cmg_plant(builtin_scenario("nominal"));
  fast::CmgState x, xd;
  Eigen::Map<fast::Mat3>(x.data()) = reference::rodrigues(0.7, fast::Vec3(1, 2, 3));
  x.segment<3>(9) = fast::Vec3(0.1, -0.05, 0.02);
  x.tail<4>() = fast::Vec4(0.3, -1.2, 2.0, 0.5);
  const fast::Vec4 u(0.1, -0.2, 0.3, 0.05);
  for (auto _ : st) {
    benchmark::DoNotOptimize(x.data());
    fast::cmg_rhs(p, x, u, xd);
    benchmark::DoNotOptimize(xd.data());
  }
}
BENCHMARK(BM_FastCmgRhs);

void BM_ReferenceCmgRhsLongDouble(benchmark::State& st) {
  const auto p = reference::make_cmg_plant<LD>(builtin_scenario("nominal"));
  VecX<LD> x(16), u(4);
  x << 1, 0, 0, 0, 1, 0, 0, 0, 1, 0.1, -0.05, 0.02, 0.3, -1.2, 2.0, 0.5;
  u << 0.1, -0.2, 0.3, 0.05;
  for (auto _ : st) benchmark::DoNotOptimize(reference::cmg_rhs<LD>(p, x, u));
}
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

void BM_FastIgrfEarthFixedDegree13(benchmark::State& st) {
  const OrbitPoints pts;
  const fast::magnetic::IgrfField field(2010.0);
  std::size_t k = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(field.earth_fixed_nT(pts.earth_fixed_m[k]));
    k = (k + 1) & 63;
  }
}
BENCHMARK(BM_FastIgrfEarthFixedDegree13);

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

void BM_ReferenceIgrfEarthFixedLongDouble(benchmark::State& st) {
  const OrbitPoints pts;
  std::vector<Vec3<LD>> p;
  for (const auto& q : pts.earth_fixed_m) p.push_back(q.cast<LD>());
  const auto coef = reference::magnetic::igrf14_at(2010.0L);
  std::size_t k = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(reference::magnetic::field_earth_fixed_nT(coef, p[k]));
    k = (k + 1) & 63;
  }
}
BENCHMARK(BM_ReferenceIgrfEarthFixedLongDouble);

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
