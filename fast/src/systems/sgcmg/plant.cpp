#include "rcac/fast/systems/sgcmg/plant.hpp"

#include "rcac/fast/sincos.hpp"

#include "rcac/reference/systems/sgcmg/plant.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rcac::fast::sgcmg {
namespace {

inline Mat3 cross_matrix(const Vec3& x) {
  Mat3 m;
  m << 0, -x(2), x(1),
       x(2), 0, -x(0),
      -x(1), x(0), 0;
  return m;
}

/// J⁻¹ b for a symmetric positive definite 3 × 3 J given by its lower triangle (j00, j10, j20, j11,
/// j21, j22), by J = L D Lᵀ written out: no square root and three divisions (Cholesky L Lᵀ needs
/// three square roots and eight divisions, and these dominated the right-hand side's latency).
/// LDLᵀ without pivoting is Gaussian elimination without pivoting, which is stable for symmetric
/// positive definite matrices (Wilkinson; Higham, Accuracy and Stability of Numerical Algorithms,
/// 2nd ed., ch. 10); J is one (A.9–A.10). Checked against the long-double reference by
/// FastPlant.MatricesAndRhsMatchReferenceAtRandomStates.
inline void solve_spd3_ldlt(double j00, double j10, double j20, double j11, double j21, double j22, const double b[3],
                            double* x) {
  const double inv_d0 = 1 / j00;
  const double l10 = j10 * inv_d0, l20 = j20 * inv_d0;
  const double inv_d1 = 1 / (j11 - l10 * j10);
  const double t21 = j21 - l20 * j10;  // d1 l21
  const double l21 = t21 * inv_d1;
  const double inv_d2 = 1 / (j22 - l20 * j20 - l21 * t21);
  // L y = b, D z = y, Lᵀ x = z.
  const double y1 = b[1] - l10 * b[0];
  const double y2 = b[2] - l20 * b[0] - l21 * y1;
  const double x2 = y2 * inv_d2;
  const double x1 = y1 * inv_d1 - l21 * x2;
  x[2] = x2;
  x[1] = x1;
  x[0] = b[0] * inv_d0 - l10 * x1 - l20 * x2;
}

/// vec(R [ω]×) (A.1), column-major into out[0..8]: column j of R [ω]× is Σ_k R_{:,k} [ω]×_{kj}
/// without the zero term, the same sums (in the same order) as R * cross_matrix(ω).
inline void set_R_cross(const Eigen::Map<const Mat3>& R, const Vec3& w, double* out) {
  for (int i = 0; i < 3; ++i) {
    out[i] = R(i, 1) * w(2) + R(i, 2) * -w(1);
    out[3 + i] = R(i, 0) * -w(2) + R(i, 2) * w(0);
    out[6 + i] = R(i, 0) * w(1) + R(i, 1) * -w(0);
  }
}

}  // namespace

CmgPlant make_cmg_plant(const Parameters& s) {
  // Construction only: reuse the reference geometry so that C_i (A.32, A.39) and J_B are the very
  // same doubles in both paths.
  const reference::sgcmg::CmgPlant<double> ref = reference::sgcmg::make_cmg_plant<double>(s);
  if (ref.n() != kWheels) throw InputError("wheels", "the fast path needs exactly 4 wheels");
  CmgPlant p;
  p.J_B = ref.J_B;
  p.J_const = ref.J_B;
  for (int i = 0; i < kWheels; ++i) {
    p.C[i] = ref.C[i];
    p.C_e1.col(i) = ref.C[i].col(0);
    p.C_e3.col(i) = ref.C[i].col(2);
    p.alpha(i) = ref.alpha[i];
    p.beta(i) = ref.beta[i];
    p.mass(i) = ref.mass[i];
    p.nu(i) = ref.nu[i];
    p.alpha_nu(i) = ref.alpha[i] * ref.nu[i];
    p.beta_minus_alpha(i) = ref.beta[i] - ref.alpha[i];
    p.r[i] = ref.r[i];
    p.B1.col(i) = -ref.beta[i] * ref.C[i].col(1);  // (A.13): O_i e₂ = C_i e₂
    const Mat3 rx = cross_matrix(ref.r[i]);
    p.J_const += ref.beta[i] * Mat3::Identity() - ref.mass[i] * rx * rx;  // (A.9–A.10), β_i I part
  }
  p.tau_dist = ref.tau_dist;
  return p;
}

ThrusterPlant make_thruster_plant(const Parameters& s) {
  const reference::sgcmg::ThrusterPlant<double> ref = reference::sgcmg::make_thruster_plant<double>(s);
  ThrusterPlant p;
  p.J_B = ref.J_B;
  p.J_B_llt.compute(ref.J_B);
  p.tau_dist = ref.tau_dist;
  return p;
}

Mat3 gimbal_orientation(const CmgPlant& p, int i, double gimbal_angle_rad) {
  double s, c;
  sincos_rad(gimbal_angle_rad, s, c);
  Mat3 R;  // R(θ, e₂) (A.33)
  R << c, 0, s,
       0, 1, 0,
      -s, 0, c;
  return p.C[i] * R;
}

void cmg_matrices(const CmgPlant& p, const Vec4& gimbal_angle_rad, const Vec3& omega, CmgMatrices& m) {
  m.J = p.J_const;
  m.wheel_momentum.setZero();
  for (int i = 0; i < kWheels; ++i) {
    double s, c;
    sincos_rad(gimbal_angle_rad(i), s, c);
    const Vec3 o1 = c * p.C_e1.col(i) - s * p.C_e3.col(i);  // O_i e₁
    const Vec3 o3 = s * p.C_e1.col(i) + c * p.C_e3.col(i);  // O_i e₃
    m.o1.col(i) = o1;
    m.o3.col(i) = o3;
    m.J.noalias() += (p.alpha(i) - p.beta(i)) * (o1 * o1.transpose());                 // (A.9–A.10)
    m.B2.col(i) = p.beta_minus_alpha(i) * (o1 * o3.dot(omega) + o3 * o1.dot(omega))  // (A.14)
                  - p.alpha_nu(i) * o3;
    m.wheel_momentum += p.alpha_nu(i) * o1;
  }
  m.B1 = p.B1;                                                                          // (A.13)
  for (int i = 0; i < kWheels; ++i) m.B_cmg.col(i) = omega.cross(Vec3(p.B1.col(i))) - m.B2.col(i);  // (A.15)
}

Vec3 cmg_omega_dot(const CmgPlant& p, const CmgMatrices& m, const Vec3& omega, const Vec4& u) {
  const Vec3 rhs = -omega.cross(m.J * omega + m.wheel_momentum) + m.B_cmg * u + p.tau_dist;  // (A.11)
  return m.J.llt().solve(rhs);
}

namespace {
/// The right-hand side of cmg_rhs, and with kServo that of cmg_rhs_servo (+ B₁ẇ, the same
/// arithmetic otherwise): u is the held u_k, or the servo's rate w.
///
/// The same equations as cmg_matrices + cmg_omega_dot, rearranged for the ~6 000 calls of a 50 s
/// run (docs/SPEED.md); tests/sgcmg/test_fast_path.cpp holds it to the long-double reference at 1e-13 of the
/// size of the terms. In scalars rather than Eigen 3-vectors (whose SSE2 shuffles and spills cost
/// more than the arithmetic), with:
///  * J by its lower triangle: J = J_const + Σ (α_i − β_i) o₁ o₁ᵀ is symmetric (A.9–A.10);
///  * −ω × (J ω + h) + ω × (B₁u) as one cross product ω × (B₁u − J ω − h), h = Σ α ν o₁;
///  * B₂u (A.14) = Σ u_i [(β−α)((o₃·ω) o₁ + (o₁·ω) o₃) − αν o₃] as Σ (a_i o₁ + b_i o₃), B₂ not formed;
///  * J⁻¹ by LDLᵀ (solve_spd3_ldlt).
template <bool kServo>
inline void cmg_rhs_impl(const CmgPlant& p, const CmgState& x, const Vec4& u, const Vec4& u_dot, CmgState& xdot) {
  const double w0 = x(9), w1 = x(10), w2 = x(11);
  const double* Jc = p.J_const.data();  // column-major
  double j00 = Jc[0], j10 = Jc[1], j20 = Jc[2], j11 = Jc[4], j21 = Jc[5], j22 = Jc[8];
  double h0 = 0, h1 = 0, h2 = 0;  // h = Σ α ν O e₁, N·m·s
  double q0 = 0, q1 = 0, q2 = 0;  // B₂ u
  // The sines and cosines first (sincos_rad falls back to a call for |θ| > 1.6e6 rad, and a call
  // clobbers every xmm register: inside the loop below it would spill its twelve accumulators).
  double cos_theta[kWheels], sin_theta[kWheels];
  for (int i = 0; i < kWheels; ++i) sincos_rad(x(12 + i), sin_theta[i], cos_theta[i]);
  for (int i = 0; i < kWheels; ++i) {
    const double c = cos_theta[i], s = sin_theta[i];
    const double* e1 = p.C_e1.data() + 3 * i;  // C_i e₁
    const double* e3 = p.C_e3.data() + 3 * i;  // C_i e₃
    const double o10 = c * e1[0] - s * e3[0], o11 = c * e1[1] - s * e3[1], o12 = c * e1[2] - s * e3[2];  // O_i e₁
    const double o30 = s * e1[0] + c * e3[0], o31 = s * e1[1] + c * e3[1], o32 = s * e1[2] + c * e3[2];  // O_i e₃
    const double k = -p.beta_minus_alpha(i);  // α_i − β_i
    const double k0 = k * o10, k1 = k * o11, k2 = k * o12;
    j00 += k0 * o10;
    j10 += k1 * o10;
    j20 += k2 * o10;
    j11 += k1 * o11;
    j21 += k2 * o11;
    j22 += k2 * o12;
    const double an = p.alpha_nu(i);
    h0 += an * o10;
    h1 += an * o11;
    h2 += an * o12;
    const double bma = p.beta_minus_alpha(i);
    const double a = u(i) * (bma * (o30 * w0 + o31 * w1 + o32 * w2));
    const double b = u(i) * (bma * (o10 * w0 + o11 * w1 + o12 * w2) - an);
    q0 += a * o10 + b * o30;
    q1 += a * o11 + b * o31;
    q2 += a * o12 + b * o32;
  }
  const double* B1 = p.B1.data();  // column-major 3 × 4
  double g0 = -h0, g1 = -h1, g2 = -h2;  // B₁u − J ω − h
  for (int i = 0; i < kWheels; ++i) {
    g0 += B1[3 * i] * u(i);
    g1 += B1[3 * i + 1] * u(i);
    g2 += B1[3 * i + 2] * u(i);
  }
  g0 -= j00 * w0 + j10 * w1 + j20 * w2;
  g1 -= j10 * w0 + j11 * w1 + j21 * w2;
  g2 -= j20 * w0 + j21 * w1 + j22 * w2;
  double rhs[3] = {w1 * g2 - w2 * g1 - q0 + p.tau_dist(0),  // (A.11), (A.15)
                   w2 * g0 - w0 * g2 - q1 + p.tau_dist(1),
                   w0 * g1 - w1 * g0 - q2 + p.tau_dist(2)};
  if constexpr (kServo) {  // (A.12): B₁ẇ
    for (int i = 0; i < kWheels; ++i) {
      rhs[0] += B1[3 * i] * u_dot(i);
      rhs[1] += B1[3 * i + 1] * u_dot(i);
      rhs[2] += B1[3 * i + 2] * u_dot(i);
    }
  }
  set_R_cross(Eigen::Map<const Mat3>(x.data()), x.segment<3>(9), xdot.data());  // (A.1)
  solve_spd3_ldlt(j00, j10, j20, j11, j21, j22, rhs, xdot.data() + 9);
  xdot.tail<4>() = u;  // θ̇ = u (or w)
}
}  // namespace

void cmg_rhs(const CmgPlant& p, const CmgState& x, const Vec4& u, CmgState& xdot) {
  cmg_rhs_impl<false>(p, x, u, u, xdot);
}

void cmg_rhs_servo(const CmgPlant& p, const CmgState& x, const Vec4& w, const Vec4& w_dot, CmgState& xdot) {
  cmg_rhs_impl<true>(p, x, w, w_dot, xdot);
}

void thruster_rhs(const ThrusterPlant& p, const ThrusterState& x, const Vec3& u, ThrusterState& xdot) {
  const Eigen::Map<const Mat3> R(x.data());
  const Vec3 omega = x.segment<3>(9);
  Eigen::Map<Mat3>(xdot.data()) = R * cross_matrix(omega);
  xdot.segment<3>(9) = p.J_B_llt.solve(Vec3(-omega.cross(p.J_B * omega) + u + p.tau_dist));
}

namespace {
/// The smallest and the largest eigenvalue of the symmetric 3 × 3 matrix a by cyclic Jacobi
/// rotations (Golub & Van Loan, Alg. 8.5.3), which reach |a_pq| ≤ ε tr a in 2–4 sweeps. Each rotation
/// is backward stable, so the eigenvalues have an absolute error of a few ε λ_max whatever their
/// spacing. (Eigen's closed form, SelfAdjointEigenSolver::computeDirect, does not: with two
/// eigenvalues close together its smallest one is off by ~1e-5 relative at λ_min/λ_max ~ 1e-3.)
/// False if not converged in kMaxSweeps sweeps (NaN or Inf in a).
inline bool extreme_eigenvalues3(double a[3][3], double& lambda_min, double& lambda_max) {
  constexpr int kMaxSweeps = 10;
  const double tol = std::numeric_limits<double>::epsilon() * (a[0][0] + a[1][1] + a[2][2]);
  for (int sweep = 0; sweep < kMaxSweeps; ++sweep) {
    if (std::abs(a[0][1]) <= tol && std::abs(a[0][2]) <= tol && std::abs(a[1][2]) <= tol) {
      lambda_min = std::min({a[0][0], a[1][1], a[2][2]});
      lambda_max = std::max({a[0][0], a[1][1], a[2][2]});
      return true;
    }
    for (int p = 0; p < 2; ++p)
      for (int q = p + 1; q < 3; ++q) {
        const double apq = a[p][q];
        if (apq == 0) continue;
        const int r = 3 - p - q;
        // The rotation that zeroes a_pq: t = tan θ, the root of t² + 2τ t − 1 = 0 of smaller modulus.
        const double tau = (a[q][q] - a[p][p]) / (2 * apq);
        const double t = (tau >= 0 ? 1.0 : -1.0) / (std::abs(tau) + std::sqrt(1 + tau * tau));
        const double c = 1 / std::sqrt(1 + t * t), s = t * c;
        a[p][p] -= t * apq;
        a[q][q] += t * apq;
        a[p][q] = a[q][p] = 0;
        const double arp = a[r][p], arq = a[r][q];
        a[r][p] = a[p][r] = c * arp - s * arq;
        a[r][q] = a[q][r] = s * arp + c * arq;
      }
  }
  return false;
}
}  // namespace

double min_singular_value(const Mat34& B) {
  // σ_min² = λ_min(B Bᵀ). Forming G = B Bᵀ and the rotations perturb its eigenvalues by a few ε λ_max
  // (Weyl), i.e. λ_min by a few ε κ² relative and σ_min by half that (κ = σ_max/σ_min). Used only
  // where λ_min ≥ 1e-4 λ_max (relative error of σ_min ≲ 1e-12); closer to singularity (gimbal lock,
  // passthrough), where the squaring loses what matters, the SVD of B itself (absolute error ~ε σ_max).
  double G[3][3];
  for (int r = 0; r < 3; ++r)
    for (int c = r; c < 3; ++c) G[r][c] = G[c][r] = B.row(r).dot(B.row(c));
  double lambda_min = 0, lambda_max = 0;
  if (extreme_eigenvalues3(G, lambda_min, lambda_max) && lambda_max > 0 && lambda_min >= 1e-4 * lambda_max)
    return std::sqrt(lambda_min);
  return min_singular_value_svd(B);
}

double min_singular_value_svd(const Mat34& B) {
  const Eigen::JacobiSVD<Mat34> svd(B);
  return svd.singularValues().minCoeff();
}

}  // namespace rcac::fast::sgcmg
