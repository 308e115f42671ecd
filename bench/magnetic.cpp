// Benchmarks of System B's fast path (field, orbit, Earth rotation, closed loops) and, for scale,
// its reference path.
#include <benchmark/benchmark.h>

#include "rcac/common/noise.hpp"
#include "rcac/fast/systems/magnetic/field.hpp"
#include "rcac/fast/systems/magnetic/orbit.hpp"
#include "rcac/fast/systems/magnetic/rcac_block.hpp"
#include "rcac/fast/systems/magnetic/system.hpp"
#include "rcac/reference/systems/magnetic/earth_rotation.hpp"
#include "rcac/reference/systems/magnetic/igrf.hpp"
#include "rcac/reference/systems/magnetic/rcac.hpp"
#include "rcac/reference/systems/magnetic/system.hpp"

namespace {

using namespace rcac;
using LD = long double;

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
// 90×90, the decentralized 3 × 30×30 (the target: 50 ms, docs/SPEED.md).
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
// after another (the target: 2 s, docs/SPEED.md).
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

// ---- System B's RCAC block: the fast path's own pieces against the reference templates at double ----
// (docs/SPEED.md, "System B's RCAC block"): the RLS step of (B.32–B.33) on the lower triangle of P
// against the reference's full-matrix step, and the retrospective control of (B.21–B.26) with
// fixed-capacity matrices against the reference's dynamic ones, at the averaged controller's sizes
// (l_u = 3, l_z = 6, n_c = 2: n = 18). Each iteration starts from the same Θ and P (copied, in both).
namespace {
using namespace rcac;
namespace rls_bench {
constexpr int kLu = 3, kLz = 6, kN = 2 * (kLu + kLz);
struct Data {
  Eigen::MatrixXd Theta = Eigen::MatrixXd::Constant(kLu, kN, 0.01), P = Eigen::MatrixXd::Identity(kN, kN) * 10.0;
  Eigen::VectorXd phi = Eigen::VectorXd::LinSpaced(kN, -1.0, 1.0);
  Eigen::VectorXd u_hat = Eigen::VectorXd::LinSpaced(kLu, 0.1, 0.3);
  Eigen::MatrixXd H = Eigen::MatrixXd::Constant(kLz, kLu, 0.5) + Eigen::MatrixXd::Identity(kLz, kLu);
  Eigen::VectorXd z = Eigen::VectorXd::LinSpaced(kLz, -0.2, 0.2), u_prev = Eigen::VectorXd::LinSpaced(kLu, 0.0, 0.1);
  Eigen::VectorXd R_Z = Eigen::VectorXd::Constant(kLz, 2.0), R_U = Eigen::VectorXd::Constant(kLu, 0.5);
};
}  // namespace rls_bench

void BM_FastMagneticRlsStepLower(benchmark::State& state) {
  const rls_bench::Data d;
  Eigen::VectorXd Pphi(rls_bench::kN), v(rls_bench::kN);
  const fast::magnetic::Input u_hat = d.u_hat;
  for (auto _ : state) {
    Eigen::MatrixXd Theta = d.Theta, P = d.P;
    fast::magnetic::rls_step_lower(Theta, P, d.phi, u_hat, magnetic::RlsNormalization::UnitTerm, Pphi, v);
    benchmark::DoNotOptimize(P.data());
  }
}
BENCHMARK(BM_FastMagneticRlsStepLower);

void BM_ReferenceMagneticRlsStepDouble(benchmark::State& state) {
  const rls_bench::Data d;
  for (auto _ : state) {
    Eigen::MatrixXd Theta = d.Theta, P = d.P;
    reference::magnetic::rls_step<double>(Theta, P, d.phi, d.u_hat, magnetic::RlsNormalization::UnitTerm);
    benchmark::DoNotOptimize(P.data());
  }
}
BENCHMARK(BM_ReferenceMagneticRlsStepDouble);

void BM_FastMagneticRetrospectiveControl(benchmark::State& state) {
  const rls_bench::Data d;
  for (auto _ : state) benchmark::DoNotOptimize(fast::magnetic::retrospective_control(d.H, d.z, d.u_prev, d.R_Z, d.R_U));
}
BENCHMARK(BM_FastMagneticRetrospectiveControl);

void BM_ReferenceMagneticRetrospectiveControlDouble(benchmark::State& state) {
  const rls_bench::Data d;
  for (auto _ : state)
    benchmark::DoNotOptimize(reference::magnetic::retrospective_control<double>(d.H, d.z, d.u_prev, d.R_Z, d.R_U));
}
BENCHMARK(BM_ReferenceMagneticRetrospectiveControlDouble);
}  // namespace
