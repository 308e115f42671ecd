// Recursive least squares: one exact step of the weighted problem, in the three covariance forms of
// A-1 (docs/ERRATA.md), for System A's RCAC (A.30–A.31, systems/sgcmg/rcac.hpp). System B's fit
// (B.32–B.33, with B-1) is rls_step in systems/magnetic/rcac.hpp.
#pragma once

#include "rcac/reference/instantiation.hpp"
#include "rcac/reference/scalar.hpp"
#include "rcac/scenario/inputs.hpp"

namespace rcac::reference {

/// One exact step of weighted recursive least squares for the cost
///   Σ_i (Ψ_i Θ − y_i)ᵀ W (Ψ_i Θ − y_i) + (Θ − Θ₀)ᵀ P₀⁻¹ (Θ − Θ₀):
///   Γ = W⁻¹ + Ψ P Ψᵀ,  Θ ← Θ − P Ψᵀ Γ⁻¹ (Ψ Θ − y),  P ← P − P Ψᵀ Γ⁻¹ Ψ P.
/// The covariance form is the A-1 option.
template <class T>
void weighted_rls_step(VecX<T>& Theta, MatX<T>& P, const MatX<T>& Psi, const MatX<T>& W_inv,
                       const VecX<T>& y, CovarianceUpdate form) {
  const MatX<T> Gamma = W_inv + Psi * P * Psi.transpose();
  const VecX<T> innovation = Psi * Theta - y;
  switch (form) {
    case CovarianceUpdate::Literal: {
      // As printed, evaluated left to right as MATLAB would (P*Phi'*inv(Gamma)*Phi*P): Γ⁻¹ is
      // formed explicitly and nothing keeps P symmetric.
      const MatX<T> Gamma_inv = inverse_spd(Gamma);
      const MatX<T> PPsiT_Ginv = (P * Psi.transpose()) * Gamma_inv;
      Theta = (Theta - PPsiT_Ginv * innovation).eval();
      P = (P - (PPsiT_Ginv * Psi) * P).eval();
      return;
    }
    case CovarianceUpdate::Symmetric: {
      const MatX<T> U = P * Psi.transpose();  // P Ψᵀ
      const SpdFactorization<MatX<T>> G(Gamma);
      Theta = (Theta - U * G.solve(innovation)).eval();
      P = (P - U * G.solve(MatX<T>(U.transpose()))).eval();
      P = ((P + P.transpose()) / T(2)).eval();
      return;
    }
    case CovarianceUpdate::Joseph: {
      const MatX<T> U = P * Psi.transpose();
      const SpdFactorization<MatX<T>> G(Gamma);
      const MatX<T> K = G.solve(MatX<T>(U.transpose())).transpose();  // K = U Γ⁻¹
      Theta = (Theta - K * innovation).eval();
      const MatX<T> A = MatX<T>::Identity(P.rows(), P.cols()) - K * Psi;
      P = (A * P * A.transpose() + K * W_inv * K.transpose()).eval();
      return;
    }
  }
}

// Compiled once per precision, in System A's closed loop (reference/src/systems/sgcmg/).
#define RCAC_REFERENCE_RLS_TEMPLATES(EXTERN, T) \
  EXTERN template void weighted_rls_step<T>(VecX<T>&, MatX<T>&, const MatX<T>&, const MatX<T>&, const VecX<T>&, \
                                            CovarianceUpdate);
#define RCAC_REFERENCE_RLS_EXTERN(T) RCAC_REFERENCE_RLS_TEMPLATES(extern, T)
RCAC_FOR_EACH_EXTERN_REFERENCE_SCALAR(RCAC_REFERENCE_RLS_EXTERN)

}  // namespace rcac::reference
