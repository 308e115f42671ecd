// System B's point identities certified in interval arithmetic (proofs_checks/interval_report.hpp):
// the allocated torque is perpendicular to the field, τ · b = 0 for τ = d × b, d = b × u / |b|²
// (B.51–B.53), and the allocation matrix annihilates b, B_SC b = 0 (B.55), at random exact inputs.
#include "interval_report.hpp"
#include "rcac/reference/systems/magnetic/allocation.hpp"

namespace rcac {
namespace {
using T = interval;
using namespace rcac::reference;
using namespace rcac::reference::magnetic;

proofs::ExactUniform<T> uniform(13);

void torque_perpendicular_to_field(proofs::Report& rep) {
  for (int trial = 0; trial < 20; ++trial) {
    const Vec3<T> u = uniform.vector(3, 1.0), b = uniform.vector(3, 1.0);  // N·m and T, scale 1
    const Vec3<T> tau = magnetic_torque(dipole_for_torque(u, b), b);
    const Eigen::Matrix<T, 1, 1> tau_dot_b(tau.dot(b));
    proofs::certify_zero(rep, "(B.51-B.53) tau . b = 0, trial " + std::to_string(trial), tau_dot_b);
    proofs::certify_zero(rep, "(B.55) B_SC b = 0, trial " + std::to_string(trial), Vec3<T>(torque_projector(b) * b));
  }
}

}  // namespace
}  // namespace rcac

int main() {
  rcac::proofs::Report rep;
  rcac::torque_perpendicular_to_field(rep);
  return rep.exit_code();
}
