// Proof check: the structured RCAC update of the fast path equals the dense update (A.30–A.31).
//
// Claim (fast/include/rcac/fast/systems/sgcmg/structured_rls.hpp). With G_f = H/q (A.34), R_z = η_z I,
// R_u = η_u I (filtered control term, A-2 default), R_Θ = η_Θ I and Θ₀ = 0:
//  1. Θ = vec M, so Φ_{f,k} Θ = H M φ_{k−1}; with c_k = z_k − H u_{k−1},
//     η_z |c + HMφ|² + η_u |HMφ|² = (η_z+η_u) |HMφ − y|² + const, y = −η_z/(η_z+η_u) c   (exact:
//     complete the square; this is the (R_z+R_u)⁻¹ R_z of (A.30)).
//  2. H = U Σ Vᵀ, M' = Vᵀ M: |HMφ − y|² = Σ_j (σ_j m'_jᵀφ − (Uᵀy)_j)² + Σ_{j > rank} (Uᵀy)_j², and
//     |Θ|² = Σ_j |m'_j|². The batch cost (A.29) is a sum of one problem per row m'_j:
//     weight (η_z+η_u) σ_j², regressor φ_{k−1}, target (Uᵀy)_j / σ_j; rows with σ_j = 0 keep m'_j = 0.
//  3. Each is solved exactly by scalar RLS from m'_j = 0, P_j = I/η_Θ, and the dense covariance is
//     P = Σ_j P_j ⊗ v_j v_jᵀ (the inverse Hessian Σ_j (η_Θ I + w_j Σ φφᵀ)⁻¹ ⊗ v_j v_jᵀ).
// So the structured recursion and (A.30–A.31) produce the same Θ_k, P_k for every k in exact
// arithmetic. This program checks it on 300 steps of data shaped like the closed loop's.
//
// What is compared, per case:
//  * dense: rcac::reference::sgcmg::rcac_update<long double> (A.30–A.31, the symmetric A-1 form) — the truth;
//  * structured<long double>: the same code as the fast path, in long double — tests the algebra
//    (residual must be at the long-double rounding level);
//  * structured<double>: the fast path itself — tests its arithmetic (residual at the double level).
// Inputs are generated as doubles and cast exactly to long double, so all runs see the same numbers.
//
// Bound (how chosen): a backward-stable RLS step perturbs P_k by O(p ε ‖P_k‖); in relative terms
// the error of Θ_k and P_k is amplified at most by the condition number κ(P_k) = λ_max/λ_min of the
// covariance (the information matrix P_k⁻¹ is what the data determine). Errors of earlier steps are
// not amplified by later ones (the RLS recursion is contractive in the P⁻¹-norm). So the residual
// relative to ‖Θ_k‖∞ or ‖P_k‖max must stay below C ε κ_max with κ_max = max_k κ(P_k) of the dense
// long-double covariance; C = 1000 covers p = 22…33 term inner products and accumulation over the
// steps with margin. A failure of the identity itself would show as an O(1) residual, far above it.
#include "rcac/fast/systems/sgcmg/structured_rls.hpp"

#include "rcac/common/noise.hpp"
#include "rcac/reference/systems/sgcmg/rcac.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using LD = long double;
using VecL = Eigen::Matrix<LD, Eigen::Dynamic, 1>;
using MatL = Eigen::Matrix<LD, Eigen::Dynamic, Eigen::Dynamic>;
using VecD = Eigen::VectorXd;
using MatD = Eigen::MatrixXd;

struct Case {
  std::string name;
  MatD H;
  int n_c;
  double eta_z, eta_u, eta_Theta;
  rcac::CovarianceUpdate form;
};

struct Outcome {
  LD kappa_max = 0;
  LD Theta_res_d = 0, P_res_d = 0;    // structured<double> vs dense<long double>, relative
  LD Theta_res_ld = 0, P_res_ld = 0;  // structured<long double> vs dense<long double>, relative
  LD null_rows_dense = 0;             // |v_jᵀ M| for σ_j = 0 in the dense run (should be rounding)
  int rank = 0;
  std::vector<double> sigma;
};

MatD pyramid_H() {  // (A.35)
  Eigen::Matrix<double, 3, 4> M;
  M << 0, -1, 0, 1, 1, 0, -1, 0, -1, -1, -1, -1;
  MatD H = MatD::Zero(7, 4);
  H.topRows(3) = -M;
  H.middleRows(3, 3) = -M;
  return H;
}

LD max_abs(const MatL& m) { return m.cwiseAbs().maxCoeff(); }

Outcome run_case(const Case& cs, int steps) {
  const int l_u = static_cast<int>(cs.H.cols()), l_z = static_cast<int>(cs.H.rows());
  const int p = cs.n_c * (l_u + l_z);
  rcac::reference::sgcmg::RcacConfig<LD> cfg;
  cfg.l_u = l_u;
  cfg.l_z = l_z;
  cfg.n_c = cs.n_c;
  cfg.eta_z = cs.eta_z;
  cfg.eta_u = cs.eta_u;
  cfg.eta_Theta = cs.eta_Theta;
  cfg.H = cs.H.cast<LD>();
  cfg.options.covariance_update = rcac::CovarianceUpdate::Symmetric;  // the dense truth
  VecL Theta = VecL::Zero(cfg.Theta_dim());
  MatL P = MatL::Identity(cfg.Theta_dim(), cfg.Theta_dim()) / LD(cs.eta_Theta);

  rcac::fast::sgcmg::StructuredRls<double> sd(cs.H, p, cs.eta_z, cs.eta_u, cs.eta_Theta, cs.form);
  rcac::fast::sgcmg::StructuredRls<LD> sl(cfg.H, p, cfg.eta_z, cfg.eta_u, cfg.eta_Theta, cs.form);

  Outcome out;
  out.rank = sl.rank();
  {
    Eigen::JacobiSVD<MatL> svd(cfg.H);
    for (int j = 0; j < svd.singularValues().size(); ++j) out.sigma.push_back(double(svd.singularValues()(j)));
  }
  rcac::NoiseStream rng(20190);  // portable, seeded
  // History shaped like the closed loop: z = [ω̃ ~ 0.1; S ~ 1; s ~ 1], u = the dense controller's
  // own output plus excitation, so φ is persistently but realistically excited.
  std::vector<VecD> us(cs.n_c, VecD::Zero(l_u)), zs(cs.n_c, VecD::Zero(l_z));
  VecD phi_prev = VecD::Zero(p);
  const VecD z_scale = (VecD(7) << 0.1, 0.1, 0.1, 1, 1, 1, 1).finished().head(l_z);
  for (int k = 0; k < steps; ++k) {
    VecD phi(p);
    for (int i = 0; i < cs.n_c; ++i) phi.segment(i * l_u, l_u) = us[i];
    for (int i = 0; i < cs.n_c; ++i) phi.segment(cs.n_c * l_u + i * l_z, l_z) = zs[i];
    VecD z(l_z);
    for (int i = 0; i < l_z; ++i) z(i) = z_scale(i) * rng.next_gaussian() * std::exp(-k / 200.0);
    const VecD u_prev = us[0];

    rcac::reference::sgcmg::rcac_update<LD>(cfg, Theta, P, phi_prev.cast<LD>(), u_prev.cast<LD>(), z.cast<LD>(),
                                     phi.cast<LD>());
    sd.update(phi_prev, u_prev, z);
    sl.update(phi_prev.cast<LD>(), u_prev.cast<LD>(), z.cast<LD>());

    const VecL th_d = sd.Theta_dense().cast<LD>(), th_l = sl.Theta_dense();
    const MatL P_d = sd.P_dense().cast<LD>(), P_l = sl.P_dense();
    const LD th_scale = std::max(max_abs(Theta), LD(1e-300)), P_scale = max_abs(P);
    out.Theta_res_d = std::max(out.Theta_res_d, max_abs(th_d - Theta) / th_scale);
    out.Theta_res_ld = std::max(out.Theta_res_ld, max_abs(th_l - Theta) / th_scale);
    out.P_res_d = std::max(out.P_res_d, max_abs(P_d - P) / P_scale);
    out.P_res_ld = std::max(out.P_res_ld, max_abs(P_l - P) / P_scale);
    Eigen::SelfAdjointEigenSolver<MatL> es(P, Eigen::EigenvaluesOnly);
    out.kappa_max = std::max(out.kappa_max, es.eigenvalues().maxCoeff() / es.eigenvalues().minCoeff());
    const MatL M = Eigen::Map<const MatL>(Theta.data(), l_u, p);
    for (int j = sl.rank(); j < l_u; ++j)
      out.null_rows_dense = std::max(out.null_rows_dense, max_abs(sl.V().col(j).transpose() * M) / th_scale);

    // u_k from the dense gains (rounded to double: the inputs of every run are the same doubles).
    VecD u = (M.cast<double>() * phi).eval();
    for (int i = 0; i < l_u; ++i) u(i) += 0.1 * rng.next_gaussian();
    us.insert(us.begin(), u);
    us.pop_back();
    zs.insert(zs.begin(), z);
    zs.pop_back();
    phi_prev = phi;
  }
  return out;
}

}  // namespace

int main() {
  const int steps = 300;
  std::vector<Case> cases;
  cases.push_back({"pyramid H (A.35), nominal weights, symmetric", pyramid_H(), 2, 1, 1, 0.01, rcac::CovarianceUpdate::Symmetric});
  cases.push_back({"pyramid H (A.35), nominal weights, joseph", pyramid_H(), 2, 1, 1, 0.01, rcac::CovarianceUpdate::Joseph});
  {
    MatD H = MatD::Zero(7, 3);
    H.topRows(3) = Eigen::Matrix3d::Identity();
    H.middleRows(3, 3) = Eigen::Matrix3d::Identity();
    cases.push_back({"thruster H (A-7 corrected), nominal weights", H, 2, 1, 1, 0.01, rcac::CovarianceUpdate::Symmetric});
  }
  {
    rcac::NoiseStream g(7);
    MatD H(7, 4);
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 7; ++i) H(i, j) = g.next_gaussian();
    cases.push_back({"random full-rank H, eta = (2, 0.5, 0.05), n_c = 3", H, 3, 2, 0.5, 0.05, rcac::CovarianceUpdate::Symmetric});
  }
  const LD eps_d = std::numeric_limits<double>::epsilon(), eps_ld = std::numeric_limits<LD>::epsilon();
  const LD C = 1000;
  bool ok = true;
  std::printf("proof_structured_rls: %d steps per case; truth = reference::sgcmg::rcac_update<long double> (symmetric)\n", steps);
  for (const Case& cs : cases) {
    const Outcome o = run_case(cs, steps);
    const LD bound_d = C * eps_d * o.kappa_max, bound_ld = C * eps_ld * o.kappa_max;
    const bool pass = o.Theta_res_d <= bound_d && o.P_res_d <= bound_d && o.Theta_res_ld <= bound_ld &&
                      o.P_res_ld <= bound_ld && o.null_rows_dense <= bound_ld;
    ok = ok && pass;
    std::printf("\n[%s] %s\n  singular values:", pass ? "PASS" : "FAIL", cs.name.c_str());
    for (double s : o.sigma) std::printf(" %.17g", s);
    std::printf("  (rank %d)\n  kappa_max(P_k) = %.3Le\n", o.rank, o.kappa_max);
    std::printf("  structured<double>      vs dense<long double>: Theta %.3Le, P %.3Le (bound %.3Le): %.1Lf digits certified\n",
                o.Theta_res_d, o.P_res_d, bound_d, -std::log10(std::max({o.Theta_res_d, o.P_res_d, LD(1e-30)})));
    std::printf("  structured<long double> vs dense<long double>: Theta %.3Le, P %.3Le (bound %.3Le): %.1Lf digits certified\n",
                o.Theta_res_ld, o.P_res_ld, bound_ld, -std::log10(std::max({o.Theta_res_ld, o.P_res_ld, LD(1e-30)})));
    std::printf("  dense Theta along null directions of H (relative): %.3Le (structured: exactly 0)\n", o.null_rows_dense);
  }
  std::printf("\n%s\n", ok ? "structured update == dense (A.30-A.31) within the bounds" : "FAILED");
  return ok ? 0 : 1;
}
