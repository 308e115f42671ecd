// Proof checks of System B's dipole allocation (B.51–B.55), in 50 digits: B_SC = −b^×b^×/(bᵀb) is
// the orthogonal projector onto b^⊥ (symmetric, idempotent, rank 2, B_SC b = 0), and the torque of
// the allocated dipole, −b^× m, equals B_SC u. Random fields and torques (exact inputs), field
// magnitudes from 1e-6 T (the size at 450 km: 18–50 µT) to 1 T, so the checks do not rely on scale.
#include "proof_report.hpp"
#include "rcac/reference/systems/magnetic/allocation.hpp"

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

}  // namespace
}  // namespace rcac

int main() {
  rcac::proofs::Report rep;
  rcac::allocation(rep);
  return rep.exit_code();
}
