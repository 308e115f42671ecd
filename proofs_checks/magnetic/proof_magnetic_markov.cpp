// Proof checks of System B's linearization and Markov parameters (B.34–B.60;
// reference/include/rcac/reference/systems/magnetic/markov.hpp), in 50 digits, each against an
// independent computation:
// - M_a R_a M_aᵀ = tr(A) I − A, and S = −M_a R_a r̃ (B.36) against the sum (A.21) at random rotations;
// - (B.43–B.45) against the Jacobian of the nonlinear error dynamics (B.40), (B.42) and of
//   z = [ω̃; S], by fourth-order central differences at ω̃ = 0, R̃ = I (ω_d = 0);
// - (B.46–B.47) against e^{M h} of the augmented matrix M = [A_c B_c; 0 0] (Van Loan), summed as a
//   Taylor series until its terms vanish;
// - (B.49) 𝓗 = E₁ B, the product of the discrete matrices, against its printed closed form, and
//   (B.50) as α 𝓗 with J = I;
// - the averaged input matrix (B.57) of the IGRF field along the orbit: an average of rank-2
//   orthogonal projectors, so symmetric with trace 2 and eigenvalues in [0, 1]; positive definite
//   at 87°; and its smallest eigenvalue and condition number against the inclination (long double).
#include "proof_report.hpp"
#include "rcac/reference/performance.hpp"
#include "rcac/reference/systems/magnetic/environment.hpp"
#include "rcac/reference/systems/magnetic/markov.hpp"

#include <cstdio>

namespace rcac {
namespace {

using namespace rcac::reference;
using namespace rcac::reference::magnetic;
using T = mp50;

T max_abs(const MatX<T>& m) { return m.cwiseAbs().maxCoeff(); }

Mat3<T> random_rotation(proofs::ExactUniform<T>& u) {
  return rodrigues(T(u(-3.1, 3.1)), Vec3<T>(u(-1, 1), u(-1, 1), u(0.1, 1)));
}

void matrices_of_the_performance_variable(proofs::Report& rep) {
  proofs::ExactUniform<T> u(20261216);
  T m_res = 0, s_res = 0;
  for (int n = 0; n < 50; ++n) {
    const Vec3<T> a(u(0.1, 5), u(0.1, 5), u(0.1, 5));
    const Mat3<T> A = a.asDiagonal();
    m_res = std::max(m_res, max_abs(M_matrix(a) - (A.trace() * Mat3<T>::Identity() - A)));
    const Mat3<T> R_tilde = random_rotation(u);
    const Vec3<T> S_sum = attitude_error_S(R_tilde, a);
    s_res = std::max(s_res, max_abs(Vec3<T>(S_sum + M_a<T>() * R_a<T>(a) * stacked_rows(R_tilde))));
  }
  rep.check("M_a R_a M_a^T = tr(A) I - A (R_a block diagonal, B-7)", m_res, T(1), T(1e-45));
  rep.check("(B.36) S = -M_a R_a r_tilde (rows of R_tilde stacked, B.35) against (A.21)", s_res, T(1), T(1e-45));
}

/// The nonlinear error dynamics for ω_d = 0, x = [ω̃; r̃]: (B.40) ω̃̇ = J⁻¹((Jω̃) × ω̃ + B_SC u),
/// (B.42) r̃̇_i = −ω̃^× r̃_i (each row of R̃ as a column); and z = [ω̃; S(R̃)] with S by (A.21).
struct ErrorDynamics {
  Mat3<T> J, B_SC;
  Vec3<T> a;
  Eigen::Matrix<T, 12, 1> f(const Eigen::Matrix<T, 12, 1>& x, const Vec3<T>& u) const {
    const Vec3<T> w = x.head<3>();
    Eigen::Matrix<T, 12, 1> d;
    d.head<3>() = J.inverse() * (Vec3<T>((J * w).cross(w)) + B_SC * u);
    for (int i = 0; i < 3; ++i) d.segment<3>(3 + 3 * i) = -cross_matrix(w) * Vec3<T>(x.segment<3>(3 + 3 * i));
    return d;
  }
  Eigen::Matrix<T, 6, 1> z(const Eigen::Matrix<T, 12, 1>& x) const {
    Mat3<T> R_tilde;
    for (int i = 0; i < 3; ++i) R_tilde.row(i) = x.segment<3>(3 + 3 * i).transpose();
    Eigen::Matrix<T, 6, 1> out;
    out << x.head<3>(), attitude_error_S(R_tilde, a);
    return out;
  }
};

void linearization(proofs::Report& rep) {
  proofs::ExactUniform<T> u(20261217);
  T a_res = 0, b_res = 0, c_res = 0;
  const T h = T(1) / T(1000000000);  // fourth-order differences: error ~ h⁴ ≈ 1e-36
  for (int n = 0; n < 5; ++n) {
    ErrorDynamics e;
    const Mat3<T> Q = random_rotation(u);
    e.J = Q.transpose() * Vec3<T>(u(2, 4), u(2, 4), u(3, 5)).asDiagonal() * Q;
    e.B_SC = torque_projector(Vec3<T>(u(-1, 1), u(-1, 1), u(0.2, 1)));
    e.a = Vec3<T>(u(0.5, 1), u(1.5, 2), u(2.5, 3));
    const ContinuousModel<T> m = linearized_model(e.J, e.B_SC, e.a);
    Eigen::Matrix<T, 12, 1> x0 = Eigen::Matrix<T, 12, 1>::Zero();
    x0.tail<9>() = stacked_rows(Mat3<T>(Mat3<T>::Identity()));
    const auto diff = [&](auto&& g, const auto& dir) {
      return ((g(-2 * h, dir) - 8 * g(-h, dir) + 8 * g(h, dir) - g(2 * h, dir)) / (12 * h)).eval();
    };
    for (int j = 0; j < 12; ++j) {
      const Eigen::Matrix<T, 12, 1> ej = Eigen::Matrix<T, 12, 1>::Unit(j);
      const auto fx = [&](const T& s, const Eigen::Matrix<T, 12, 1>& d) { return e.f(x0 + s * d, Vec3<T>::Zero()); };
      const auto zx = [&](const T& s, const Eigen::Matrix<T, 12, 1>& d) { return e.z(x0 + s * d); };
      a_res = std::max(a_res, max_abs(diff(fx, ej) - m.A_c.col(j)));
      c_res = std::max(c_res, max_abs(diff(zx, ej) - m.C_c.col(j)));
    }
    for (int j = 0; j < 3; ++j) {
      const auto fu = [&](const T& s, const Vec3<T>& d) { return e.f(x0, Vec3<T>(s * d)); };
      b_res = std::max(b_res, max_abs(diff(fu, Vec3<T>(Vec3<T>::Unit(j))) - m.B_c.col(j)));
    }
  }
  rep.check("(B.43) A_c = d f / d[omega_tilde; r_tilde] of (B.40), (B.42) at the equilibrium", a_res, T(1), T(1e-30));
  rep.check("(B.44) B_c = d f / d u", b_res, T(1), T(1e-30));
  rep.check("(B.45) C_c = d [omega_tilde; S] / d[omega_tilde; r_tilde]", c_res, T(1), T(1e-30));
}

/// e^{M} by its Taylor series, summed until a term is below 1e-70 of the sum.
MatX<T> expm_series(const MatX<T>& M) {
  MatX<T> sum = MatX<T>::Identity(M.rows(), M.cols()), term = sum;
  for (int k = 1; k < 400; ++k) {
    term = (term * M / T(k)).eval();
    sum += term;
    if (max_abs(term) <= T(1e-70) * max_abs(sum)) break;
  }
  return sum;
}

void discretization(proofs::Report& rep) {
  proofs::ExactUniform<T> u(20261218);
  T A_res = 0, B_res = 0, H_res = 0, H50_res = 0, Hi_res = 0;
  for (int n = 0; n < 5; ++n) {
    const Mat3<T> Q = random_rotation(u);
    const Mat3<T> J = Q.transpose() * Vec3<T>(u(2, 4), u(2, 4), u(3, 5)).asDiagonal() * Q;
    const Mat3<T> B_SC = torque_projector(Vec3<T>(u(-1, 1), u(-1, 1), u(0.2, 1)));
    const Vec3<T> a(u(0.5, 1), u(1.5, 2), u(2.5, 3));
    const T h = u(1, 20), alpha = u(0.05, 2);
    const ContinuousModel<T> c = linearized_model(J, B_SC, a);
    MatX<T> M = MatX<T>::Zero(15, 15);  // Van Loan: e^{[A_c B_c; 0 0] h} = [e^{A_c h}, ∫₀ʰ e^{A_c τ} dτ B_c; 0, I]
    M.topLeftCorner(12, 12) = c.A_c * h;
    M.topRightCorner(12, 3) = c.B_c * h;
    const MatX<T> E = expm_series(M);
    const DiscreteModel<T> d = discretized_model(J, B_SC, a, h);
    A_res = std::max(A_res, max_abs(E.topLeftCorner(12, 12) - d.A));
    B_res = std::max(B_res, T(max_abs(E.topRightCorner(12, 3) - d.B) / max_abs(d.B)));
    const Mat63<T> H = d.E1 * d.B;
    H_res = std::max(H_res, T(max_abs(H - markov_with_inertia(J, B_SC, a, h)) / max_abs(H)));
    const Mat63<T> H_I = discretized_model(Mat3<T>(Mat3<T>::Identity()), B_SC, a, h).E1 *
                         discretized_model(Mat3<T>(Mat3<T>::Identity()), B_SC, a, h).B;
    H50_res = std::max(H50_res, T(max_abs(alpha * H_I - markov_parameter(B_SC, M_matrix(a), h, alpha)) / max_abs(H_I)));
    // (B.65–B.67): H_i′ = C_i′ E₁ B e_i with J = I, i.e. rows i and 3 + i of column i.
    for (int i = 0; i < 3; ++i) {
      const Eigen::Matrix<T, 2, 1> Hi = decentralized_markov_parameter(B_SC, M_matrix(a), h, i);
      Hi_res = std::max(Hi_res, T(std::max(abs(Hi(0) - H_I(i, i)), abs(Hi(1) - H_I(3 + i, i))) / max_abs(H_I)));
    }
  }
  rep.check("(B.46) A = e^{A_c h} (series of the Van Loan matrix)", A_res, T(1), T(1e-45));
  rep.check("(B.47) B = (int_0^h e^{A_c tau} d tau) B_c, relative", B_res, T(1), T(1e-45));
  rep.check("(B.49) H = E_1 B equals its printed closed form, relative", H_res, T(1), T(1e-45));
  rep.check("(B.50) H = alpha E_1 B with J = I (inertia removed), relative", H50_res, T(1), T(1e-45));
  rep.check("(B.65-B.67) H_i' = C_i' E_1 B e_i with J = I, relative", Hi_res, T(1), T(1e-45));
}

void averaged_input_matrix_along_the_orbit(proofs::Report& rep) {
  using LD = long double;
  const AveragingWindow window;  // 15 orbits, 10 s
  rep.note("averaged input matrix (B.57) of IGRF-14 along the circular orbit, epoch 2010-01-01T00:00Z, window 15 orbits "
           "(84 225 s) sampled every 10 s (trapezoid), long double:");
  rep.note("  inclination   smallest eigenvalue   largest eigenvalue   condition number");
  LD sym = 0, trace = 0, range = 0, lambda_87 = 0, converged = 0;
  for (double inclination_deg : {0.0, 10.0, 20.0, 30.0, 40.0, 50.0, 60.0, 70.0, 80.0, 87.0, 90.0}) {
    {
      rcac::magnetic::Parameters p;
      p.inclination_deg = inclination_deg;
      const Environment<LD> env(p);
      const Mat3<LD> B = averaged_input_matrix<LD>(env, window);
      sym = std::max(sym, LD((B - B.transpose()).cwiseAbs().maxCoeff()));
      trace = std::max(trace, LD(std::abs(B.trace() - 2)));
      const Eigen::SelfAdjointEigenSolver<Mat3<LD>> es(B);
      const Vec3<LD> lam = es.eigenvalues();
      range = std::max({range, LD(-lam(0)), LD(lam(2) - 1)});
      char line[160];
      std::snprintf(line, sizeof line, "  %5.1f deg    %.6Le         %.6Le         %.4Le", double(p.inclination_deg), lam(0), lam(2),
                    lam(2) / lam(0));
      rep.note(line);
      if (p.inclination_deg == 87) {
        lambda_87 = lam(0);
        AveragingWindow fine = window;
        fine.step_s = 5;
        converged = (averaged_input_matrix<LD>(env, fine) - B).cwiseAbs().maxCoeff();
      }
    }
  }
  rep.check("(B.57) average of projectors: symmetric, max |B - B^T|", sym, LD(1), LD(1e-15));
  rep.check("(B.57) average of rank-2 projectors: tr = 2, max |tr - 2|", trace, LD(2), LD(1e-15));
  rep.check("(B.57) eigenvalues in [0, 1]: max(-lambda_min, lambda_max - 1), 0 if within", std::max(range, LD(0)), LD(1), LD(1e-15));
  // The window is not a period of the field along the orbit (the Earth turns underneath), so the
  // trapezoid is of order step²: halving the step changes the average by ~2e-8, i.e. the 10 s
  // sampling is good to about 2e-8, far below the eigenvalues (~0.5) it is used for.
  rep.check("(B.57) at 87 deg the 10 s sampling has converged: max |avg(5 s) - avg(10 s)|", converged, LD(1), LD(1e-6));
  char line[120];
  std::snprintf(line, sizeof line, "at 87 deg: lambda_min = %.6Le > 0, so H_tilde (B.60) has full column rank", lambda_87);
  rep.note(line);
  rep.check("(B.57) positive definite at 87 deg: max(0, 0.05 - lambda_min)", std::max(LD(0), LD(0.05L - lambda_87)), LD(1), LD(0));
}

}  // namespace
}  // namespace rcac

int main() {
  rcac::proofs::Report rep;
  rcac::matrices_of_the_performance_variable(rep);
  rcac::linearization(rep);
  rcac::discretization(rep);
  rcac::averaged_input_matrix_along_the_orbit(rep);
  return rep.exit_code();
}
