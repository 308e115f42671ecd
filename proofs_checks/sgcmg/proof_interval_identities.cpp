// System A's point identities certified in interval arithmetic (proofs_checks/interval_report.hpp):
// - z = 0 at the equilibrium R̃ = I, ω̃ = 0 (A.23), and S = 0, ω̃ = 0 at the three other
//   equilibria of Propositions 1–2, R̃ = R(π, e_i);
// - B₁ constant in the gimbal angles (A.13, the claim behind (A.B21)): B₁(θ) − B₁(θ') = 0.
// The rotations are exact decimals (products of the rotations with cosine 3/5, sine 4/5 about the
// axes), so R̃ = R_Cᵀ R_B is exactly I or R(π, e_i) and each identity holds exactly at the inputs.
#include "interval_report.hpp"
#include "rcac/reference/decimal.hpp"
#include "rcac/reference/systems/sgcmg/system.hpp"

namespace rcac {
namespace {
using T = interval;
using namespace rcac::reference;
using namespace rcac::reference::sgcmg;

proofs::ExactUniform<T> uniform(11);

/// A rotation with exact decimal entries: about axis `i` by the angle with cosine 3/5, sine 4/5.
Mat3<T> pythagorean(int i) {
  const T c("0.6"), s("0.8");
  const int j = (i + 1) % 3, k = (i + 2) % 3;
  Mat3<T> R = Mat3<T>::Identity();
  R(j, j) = c;
  R(j, k) = -s;
  R(k, j) = s;
  R(k, k) = c;
  return R;
}

void equilibria(proofs::Report& rep) {
  const Scenario sc = builtin_scenario("nominal");
  const Vec3<T> a = exact_cast<T>(sc.a);
  const Mat3<T> R_C = pythagorean(0) * pythagorean(1) * pythagorean(2) * pythagorean(0);
  const Vec3<T> omega_C = uniform.vector(3, 1.0);
  const Performance<T> at_identity = performance(R_C, omega_C, R_C, omega_C, a);
  proofs::certify_zero(rep, "(A.23) z = 0 at R~ = I, omega~ = 0 (R_B = R_C exact decimals)", z_of(at_identity));
  for (int i = 0; i < 3; ++i) {
    Mat3<T> D = -Mat3<T>::Identity();
    D(i, i) = T(1);  // R(π, e_i)
    const Mat3<T> R_B = R_C * D;
    // ω̃ = ω − R̃ᵀ ω_C = 0 with ω = R̃ᵀ ω_C = D ω_C.
    const Performance<T> p = performance(R_B, Vec3<T>(D * omega_C), R_C, omega_C, a);
    proofs::certify_zero(rep, "Propositions 1-2: S = 0 at R~ = R(pi, e" + std::to_string(i + 1) + ")", p.S);
    proofs::certify_zero(rep, "Propositions 1-2: omega~ = 0 there", p.omega_tilde);
  }
}

void b1_constant(proofs::Report& rep) {
  const Scenario sc = builtin_scenario("nominal");
  const CmgPlant<T> p = make_cmg_plant<T>(sc.sgcmg());
  const Vec3<T> omega = uniform.vector(3, 0.5);
  const MatX<T> B1_0 = cmg_matrices(p, VecX<T>(VecX<T>::Zero(4)), omega).B1;
  for (int trial = 0; trial < 20; ++trial) {
    const VecX<T> theta = uniform.vector(4, 3.0);  // gimbal angles in [−3, 3] rad
    const MatX<T> d = cmg_matrices(p, theta, omega).B1 - B1_0;
    proofs::certify_zero(rep, "(A.13) B1(theta) - B1(0) = 0, trial " + std::to_string(trial), d);
  }
}

}  // namespace
}  // namespace rcac

int main() {
  rcac::proofs::Report rep;
  rcac::equilibria(rep);
  rcac::b1_constant(rep);
  return rep.exit_code();
}
