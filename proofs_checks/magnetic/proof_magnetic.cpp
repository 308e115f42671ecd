// Proof checks of System B's physics, in 50 digits:
// - the dipole allocation (B.51–B.55): B_SC = −b^×b^×/(bᵀb) is the orthogonal projector onto b^⊥
//   (symmetric, idempotent, rank 2, B_SC b = 0), and the torque of the allocated dipole, −b^× m,
//   equals B_SC u. Random fields and torques (exact inputs), field magnitudes from 1e-6 T (the size
//   at 450 km: 18–50 µT) to 1 T, so the checks do not rely on scale;
// - the IGRF field is −∇V, with V written from its own formula (igrf.hpp potential_nT_km) and
//   differentiated by a fourth-order central difference; ∇·B = 0 and ∇×B = 0 by the same stencil
//   applied to the field, at random points from 300 to 2000 km altitude and random dates;
// - the uncontrolled plant (d = 0) conserves its kinetic energy and its inertial angular momentum
//   over one orbit of the closed loop (the loop's own right-hand side and integrator).
#include "proof_report.hpp"
#include "rcac/reference/systems/magnetic/allocation.hpp"
#include "rcac/reference/systems/magnetic/igrf.hpp"
#include "rcac/reference/systems/magnetic/system.hpp"
#include "rcac/scenario/scenario.hpp"

namespace rcac {
namespace {

using rcac::mp50;
using namespace rcac::reference;
using namespace rcac::reference::magnetic;
using T = mp50;

// |v| as sqrt(vᵀv): Eigen's norm() needs NumTraits<T>::infinity(), which Boost's number lacks.
T norm(const Vec3<T>& v) { return sqrt(v.squaredNorm()); }

void allocation(proofs::Report& rep) {
  proofs::ExactUniform<T> uniform(20261214);
  T sym = 0, idem = 0, kernel = 0, torque = 0, rank = 0, trace = 0;
  for (int n = 0; n < 200; ++n) {
    const T scale = pow(T(10), T(-6) + T(6) * uniform(0, 1));  // |b| from 1e-6 to 1 T
    const Vec3<T> b = Vec3<T>(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)) * scale;
    const Vec3<T> u(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));  // N·m
    const Mat3<T> B = torque_projector(b);
    sym = std::max(sym, T((B - B.transpose()).cwiseAbs().maxCoeff()));
    idem = std::max(idem, T((B * B - B).cwiseAbs().maxCoeff()));
    kernel = std::max(kernel, T(norm(Vec3<T>(B * b)) / norm(b)));
    trace = std::max(trace, T(abs(B.trace() - T(2))));  // a projector's trace is its rank
    // Rank 2: the eigenvalues are {0, 1, 1}, i.e. the characteristic polynomial is λ(λ − 1)²
    // = λ³ − 2λ² + λ: det B = 0 and the sum of the principal 2×2 minors is 1 (tr B = 2 below).
    const T minors = B(0, 0) * B(1, 1) - B(0, 1) * B(1, 0) + B(0, 0) * B(2, 2) - B(0, 2) * B(2, 0) +
                     B(1, 1) * B(2, 2) - B(1, 2) * B(2, 1);
    rank = std::max({rank, T(abs(B.determinant())), T(abs(minors - T(1)))});
    const Vec3<T> m = dipole_for_torque(u, b);
    torque = std::max(torque, T(norm(Vec3<T>(magnetic_torque(m, b) - B * u)) / norm(u)));
  }
  const T bound = T(1e-45);
  rep.check("(B.55) B_SC symmetric: max |B_SC - B_SC^T|", sym, T(1), bound);
  rep.check("(B.55) B_SC idempotent: max |B_SC^2 - B_SC|", idem, T(1), bound);
  rep.check("(B.55) B_SC b = 0: max |B_SC b| / |b|", kernel, T(1), bound);
  rep.check("(B.55) rank 2: det B_SC = 0 and principal minors sum to 1 (eigenvalues 0, 1, 1)", rank, T(1), bound);
  rep.check("(B.55) tr B_SC = 2 = rank", trace, T(2), bound);
  rep.check("(B.51-B.54) -b^x m = B_SC u for m = b^x u / (b^T b): max |diff| / |u|", torque, T(1), bound);
}

/// A random Earth-fixed point (m) from 300 to 2000 km altitude, at any latitude and longitude.
Vec3<T> random_point_m(proofs::ExactUniform<T>& uniform) {
  const T r = (T(6371.2) + uniform(300, 2000)) * T(1000);
  const T colat = uniform(0.01, 3.13), lon = uniform(-3.14, 3.14);
  return Vec3<T>(r * sin(colat) * cos(lon), r * sin(colat) * sin(lon), r * cos(colat));
}

/// f'(x) along e by the fourth-order central difference (f(x−2h) − 8 f(x−h) + 8 f(x+h) − f(x+2h)) / 12h.
template <class F> auto derivative(const F& f, const Vec3<T>& x, int axis, const T& h) {
  const Vec3<T> e = Vec3<T>::Unit(axis) * h;
  return (f(Vec3<T>(x - 2 * e)) - 8 * f(Vec3<T>(x - e)) + 8 * f(Vec3<T>(x + e)) - f(Vec3<T>(x + 2 * e))) / (12 * h);
}

void field_is_a_potential_field(proofs::Report& rep) {
  proofs::ExactUniform<T> uniform(20261215);
  // h = 1e-3 m at r ≈ 7e6 m: truncation ~ (h/r)^4 ≈ 4e-40, rounding ~ 1e-50 r / h ≈ 7e-41 (relative).
  const T h = T(1) / T(1000);
  T grad = 0, div = 0, curl = 0;
  for (int n = 0; n < 12; ++n) {
    const GaussCoefficients<T> k = igrf14_at(T(uniform(1900, 2029.99)));
    const Vec3<T> x = random_point_m(uniform);
    const Vec3<T> B = field_earth_fixed_nT(k, x);
    const T scale_B = norm(B), r = norm(x);
    // V is in nT·km and x in m: −∂V/∂x (nT) = −1000 ∂V/∂x_m.
    const auto V = [&](const Vec3<T>& p) { return potential_nT_km(k, p); };
    Vec3<T> minus_grad;
    for (int i = 0; i < 3; ++i) minus_grad(i) = -T(1000) * derivative(V, x, i, h);
    grad = std::max(grad, T(norm(Vec3<T>(minus_grad - B)) / scale_B));
    // Jacobian ∂B_i/∂x_j (nT/m); ∇·B and ∇×B against the size of its entries, |B| / r.
    const auto Bf = [&](const Vec3<T>& p) { return Vec3<T>(field_earth_fixed_nT(k, p)); };
    Mat3<T> D;
    for (int j = 0; j < 3; ++j) D.col(j) = derivative(Bf, x, j, h);
    div = std::max(div, T(abs(D.trace()) / (scale_B / r)));
    curl = std::max(curl, T(Vec3<T>(D(2, 1) - D(1, 2), D(0, 2) - D(2, 0), D(1, 0) - D(0, 1)).cwiseAbs().maxCoeff() /
                            (scale_B / r)));
  }
  const T bound = T(1e-35);
  rep.check("IGRF: B = -grad V (V by its own formula, 4th-order differences): max |diff| / |B|", grad, T(1), bound);
  rep.check("IGRF: div B = 0: max |tr dB/dx| / (|B| / r)", div, T(1), bound);
  rep.check("IGRF: curl B = 0: max |curl B| / (|B| / r)", curl, T(1), bound);
}

void uncontrolled_plant_conserves(proofs::Report& rep) {
  // The paper's M2R initial rate, 0.001 [0, -1, 0] rad/s, about an axis that is not principal for
  // the arbitrary inertia: the body tumbles (ω moves in the body frame) for the whole orbit.
  // (A faster tumble costs proportionally more right-hand sides, each an IGRF evaluation in mp50.)
  const Scenario sc = builtin_scenario("orbit-uncontrolled");
  const RunResult<T> run = simulate<T>(sc, T(1e-36));
  const auto& s = run.samples;
  const Mat3<T> J = exact_cast<T>(sc.magnetic().J_kgm2);
  const T E0 = kinetic_energy_J(J, s.front().omega_rad_s);
  const Vec3<T> H0 = inertial_momentum_Nms(J, s.front().R, s.front().omega_rad_s);
  T dE = 0, dH = 0, orth = 0;
  for (const auto& x : s) {
    dE = std::max(dE, T(abs(kinetic_energy_J(J, x.omega_rad_s) - E0)));
    dH = std::max(dH, T(norm(Vec3<T>(inertial_momentum_Nms(J, x.R, x.omega_rad_s) - H0))));
    orth = std::max(orth, T((x.R.transpose() * x.R - Mat3<T>::Identity()).cwiseAbs().maxCoeff()));
  }
  T moved = 0;  // how far ω turns in the body frame: the check is not passed by a body at rest
  for (const auto& x : s) moved = std::max(moved, T(norm(Vec3<T>(x.omega_rad_s - s.front().omega_rad_s)) / norm(s.front().omega_rad_s)));
  rep.note("one orbit (" + std::to_string(s.size() - 1) + " intervals of 10 s), integrator tolerance 1e-36, " +
           std::to_string(run.integrator.stats.rhs_evaluations) + " right-hand sides; max |omega - omega(0)| / |omega(0)| = " +
           std::to_string(static_cast<double>(moved)));
  const T bound = T(1e-30);
  rep.check("uncontrolled (B.1-B.2): kinetic energy constant over one orbit: max |E - E0|", dE, E0, T(E0 * bound));
  rep.check("uncontrolled (B.1-B.2): inertial momentum R J omega constant: max |H - H0|", dH, norm(H0), T(norm(H0) * bound));
  rep.check("uncontrolled (B.2): R stays a rotation: max |R^T R - I|", orth, T(1), bound);
}

}  // namespace
}  // namespace rcac

int main() {
  rcac::proofs::Report rep;
  rcac::allocation(rep);
  rcac::field_is_a_potential_field(rep);
  rcac::uncontrolled_plant_conserves(rep);
  return rep.exit_code();
}
