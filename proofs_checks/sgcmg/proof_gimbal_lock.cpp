// Proof check of ERRATA A-13: the paper's gimbal-lock start lies in an invariant set of the exact
// closed loop, so an escape from it is made by rounding (or by a perturbation), not by RCAC.
//
// The set, with θ_lock = [−90°, 90°, −90°, 90°], R_C = R(−150°, e₃), R_B(0) = I, ω(0) = 0:
//   𝓜 = { R_B = I, ω = 0, θ − θ_lock ∈ span(1), u ∈ span(1) }   (1 = [1 1 1 1]ᵀ)
// The gimbals do move in 𝓜 (all four at the same rate, by radians), and σ_min(B_CMG) is not 0 there
// once they have moved: the motion is a null motion of the pyramid, not a stay at the singularity.
// Why 𝓜 is invariant, in three steps that the checks below verify one by one:
//  (1) plant: on θ(c) = θ_lock + c 1 with ω = 0, B_CMG(θ(c)) 1 = Σ α_i ν_i O_i e₃ = 0 for every c
//      (equal α_i ν_i and the pyramid (A.32)), so u ∈ span(1) gives ω̇ = 0, Ṙ_B = 0, θ̇ ∈ span(1) (A.11).
//  (2) measurement: R̃ = R_Cᵀ is a rotation about e₃, so z = [ω̃; S; s] = [0, 0, 0, 0, 0, S₃, s] (A.21–A.23),
//      fixed by Z = diag(R(90°, e₃), R(90°, e₃), 1).
//  (3) controller: the target model (A.35) satisfies H T = Z H, T the cyclic permutation of the wheels
//      (i → i+1). With data fixed by T and Z, the cost (A.29) is invariant under Θ ↦ GΘ
//      (P_i ↦ T P_i Tᵀ, Q_i ↦ T Q_i Zᵀ, an orthogonal map), and so are P₀ = η_Θ⁻¹ I and Θ₀ = 0; its
//      unique minimizer is G-fixed, hence u_k = Σ P_i u_{k−i} + Q_i z_{k−i} is T-fixed: u_k ∈ span(1).
// So the symmetry that keeps the loop in 𝓜 is the 90° symmetry of the pyramid and of H, which the
// plant needs only on 𝓜 (J_B and a = (1, 2, 3) are not symmetric, and need not be).
//
//   proof_gimbal_lock [--set KEY=VALUE ...] [--expect-violation] [--seconds S] [--growth]
// --set changes the scenario (gimbal-lock by default): a perturbed start
// (initial_gimbal_offset_rad=[1e-20,0,0,0]) or a broken symmetry (wheels[0].spin_rad_s=601) must make
// check (c) fail; with --expect-violation the program exits 0 only if it does (CTest runs both).
// --growth adds (d): the growth rate of a perturbation δ of θ₁(0), from δ = 1e-30 and 1e-25 rad.
#include "proof_report.hpp"
#include "rcac/reference/systems/sgcmg/system.hpp"
#include "rcac/scenario/scenario_json.hpp"

#include <cstring>
#include <vector>

namespace rcac {
namespace {
using T = mp50;
using namespace rcac::reference;
using namespace rcac::reference::sgcmg;
using std::abs;
using std::sqrt;

T norm(const MatX<T>& m) { return sqrt(m.squaredNorm()); }

VecX<T> theta_lock() {
  VecX<T> th(4);
  for (int i = 0; i < 4; ++i) th(i) = deg_to_rad(T(i % 2 == 0 ? -90 : 90));
  return th;
}

/// The part of v (size 4) off span(1): v − mean(v) 1.
VecX<T> off_span_of_ones(const VecX<T>& v) { return (v.array() - v.mean()).matrix(); }

// (1): B_CMG 1 = 0 along the whole family θ_lock + c 1 at ω = 0, and σ_min there.
void null_motion_of_the_pyramid(proofs::Report& rep, const Scenario& sc) {
  const CmgPlant<T> p = make_cmg_plant<T>(sc.sgcmg());
  proofs::ExactUniform<T> c_of(13);
  const VecX<T> ones = VecX<T>::Ones(4);
  T worst = 0, scale = 0, min_sv_lo = 1e9, min_sv_hi = 0;
  for (int n = 0; n < 200; ++n) {
    const T c = c_of(-3.2, 3.2);
    const CmgMatrices<T> m = cmg_matrices(p, VecX<T>(theta_lock() + c * ones), Vec3<T>(Vec3<T>::Zero()));
    worst = std::max(worst, norm(m.B_cmg * ones));
    scale = std::max(scale, norm(m.B_cmg));
    const T sv = min_singular_value(m.B_cmg);
    if (abs(c) > T(0.1)) min_sv_lo = std::min(min_sv_lo, sv), min_sv_hi = std::max(min_sv_hi, sv);
  }
  auto sv_at = [&](const T& c) {
    return min_singular_value(cmg_matrices(p, VecX<T>(theta_lock() + c * ones), Vec3<T>(Vec3<T>::Zero())).B_cmg);
  };
  rep.note("sigma_min(B_CMG) on the family at |c| > 0.1 rad: " + min_sv_lo.str(3) + " ... " + min_sv_hi.str(3) +
           " N m s/rad; at c = 0: " + sv_at(T(0)).str(3) + ", c = pi/2: " + sv_at(pi<T>() / 2).str(3) +
           ", c = pi: " + sv_at(pi<T>()).str(3));
  rep.check("(1) B_CMG(theta_lock + c 1, omega = 0) 1 = 0 at 200 values of c in [-3.2, 3.2] rad", worst, scale,
            T(1e-45) * scale);
}

// (3): H T = Z H with T the cyclic permutation of the wheels and Z = diag(R90, R90, 1).
void target_model_symmetry(proofs::Report& rep, const Scenario& sc) {
  const MatX<T> H = target_model_H(sc.sgcmg()).cast<T>();
  MatX<T> Tperm = MatX<T>::Zero(4, 4);
  for (int i = 0; i < 4; ++i) Tperm((i + 1) % 4, i) = 1;  // wheel i → wheel i+1
  Mat3<T> R90;
  R90 << 0, -1, 0, 1, 0, 0, 0, 0, 1;  // R(90°, e₃), exact
  MatX<T> Z = MatX<T>::Zero(7, 7);
  Z.block(0, 0, 3, 3) = R90;
  Z.block(3, 3, 3, 3) = R90;
  Z(6, 6) = 1;
  rep.check("(3) H T = Z H for the target model (A.35): the 90 deg symmetry of the pyramid", norm(H * Tperm - Z * H),
            norm(H), T(0));
}

struct Departure {
  T worst = 0;        ///< largest distance from the set over the run
  T first_time = -1;  ///< first sample time at which the distance exceeded the bound (−1: never)
  T gimbal_travel = 0;  ///< largest |mean(θ − θ_lock)|, rad: how far the gimbals moved along the family
  T sv_lo = 1e9, sv_hi = 0;
  std::vector<std::pair<T, T>> distance;  ///< (t, distance) at every sample
};

/// Distance of a sample from 𝓜: the largest of ‖R_B − I‖, ‖ω‖ · 1 s, ‖θ − θ_lock off span(1)‖,
/// ‖u off span(1)‖ · 1 s (rad; rates times 1 s, so all four are angles).
Departure distance_from_the_set(const RunResult<T>& r, const T& bound) {
  Departure d;
  const VecX<T> lock = theta_lock();
  for (const auto& s : r.samples) {
    const VecX<T> dtheta = VecX<T>(s.gimbal_angle_rad) - lock;
    T dist = norm(s.R_B - Mat3<T>::Identity());
    dist = std::max(dist, T(s.omega_rad_s.norm()));
    dist = std::max(dist, norm(off_span_of_ones(dtheta)));
    if (s.u.size() == 4) dist = std::max(dist, norm(off_span_of_ones(VecX<T>(s.u))));
    d.distance.emplace_back(s.t_s, dist);
    if (dist > d.worst) d.worst = dist;
    if (dist > bound && d.first_time < 0) d.first_time = s.t_s;
    d.gimbal_travel = std::max(d.gimbal_travel, T(abs(dtheta.mean())));
    if (s.k > 0) d.sv_lo = std::min(d.sv_lo, s.min_singular_value), d.sv_hi = std::max(d.sv_hi, s.min_singular_value);
  }
  return d;
}

// (c): the closed loop in 50 digits from the start stays in 𝓜.
bool closed_loop_stays_in_the_set(proofs::Report& rep, const Scenario& sc, double seconds) {
  RunSettings<T> st;
  st.max_intervals = static_cast<int>(seconds / sc.sample_time_s + 0.5);
  const RunResult<T> r = simulate<T>(sc, st);
  const T bound = T(1e-40);
  const Departure d = distance_from_the_set(r, bound);
  const T phi_end = r.samples.back().phi_eig_deg;
  rep.note("closed loop, 50 digits, " + std::to_string(r.samples.size() - 1) + " samples: the gimbals moved by " +
           d.gimbal_travel.str(4) + " rad along the family; sigma_min(B_CMG) over k >= 1: " + d.sv_lo.str(3) +
           " ... " + d.sv_hi.str(3) + " N m s/rad; phi_eig at the end " + phi_end.str(12) + " deg");
  if (d.first_time >= 0) rep.note("first sample off the set (distance > 1e-40): t = " + d.first_time.str(6) + " s");
  rep.check("(c) closed loop from the start: max distance from the set (R_B = I, omega = 0, theta - theta_lock and u "
            "in span 1)",
            d.worst, T(1), bound);
  return d.first_time < 0;
}

// (d): growth of a perturbation δ of θ₁(0): the distance from 𝓜 for δ = 1e-30 and 1e-25 rad. In the
// linear regime the two differ by the factor 1e5 exactly; the rate is fitted to log(distance).
void perturbation_growth(proofs::Report& rep, const Scenario& base, double seconds) {
  std::vector<Departure> runs;
  const std::vector<std::string> deltas = {"1e-30", "1e-25"};
  for (const std::string& delta : deltas) {
    Scenario sc = base;
    apply_overrides(sc, {"initial_gimbal_offset_rad=[" + delta + ",0,0,0]"});
    RunSettings<T> st;
    st.max_intervals = static_cast<int>(seconds / sc.sample_time_s + 0.5);
    runs.push_back(distance_from_the_set(simulate<T>(sc, st), T(1)));
  }
  // Linearity: distance(1e-25) / distance(1e-30) = 1e5 at every sample (after k = 0, where both are δ).
  T worst_ratio_error = 0;
  for (std::size_t i = 0; i < runs[0].distance.size(); ++i) {
    const T ratio = runs[1].distance[i].second / runs[0].distance[i].second;
    worst_ratio_error = std::max(worst_ratio_error, T(abs(ratio / T(1e5) - T(1))));
  }
  rep.check("(d) linear regime: distance(delta = 1e-25) / distance(delta = 1e-30) = 1e5 at every sample",
            worst_ratio_error, T(1), T(1e-3));
  // Rate by least squares on ln(distance) over windows of 10 s, and over the whole run after k_w.
  auto fit = [&](double t0, double t1) {
    T n = 0, st = 0, sy = 0, stt = 0, sty = 0;
    for (const auto& [t, dist] : runs[0].distance) {
      if (t < T(t0) || t > T(t1)) continue;
      const T y = log(dist);
      n += 1, st += t, sy += y, stt += t * t, sty += t * y;
    }
    return (n * sty - st * sy) / (n * stt - st * st);
  };
  const double t_start = (base.sgcmg().k_w + 1) * base.sample_time_s;
  std::string windows;
  for (double t0 = 0; t0 + 10 <= seconds + 1e-9; t0 += 10)
    windows += " [" + std::to_string(static_cast<int>(t0)) + ", " + std::to_string(static_cast<int>(t0 + 10)) +
               "] s: " + fit(std::max(t0, t_start), t0 + 10).str(3) + ";";
  const T rate = fit(t_start, seconds);
  rep.note("growth rate of the distance from the set, 1/s, by window:" + windows);
  rep.note("over [" + std::to_string(t_start).substr(0, 3) + ", " + std::to_string(static_cast<int>(seconds)) +
           "] s: " + rate.str(4) + " 1/s, e-folding time " + T(1 / rate).str(3) + " s; distance at the end / delta = " +
           T(runs[0].distance.back().second / T(1e-30)).str(3));
  rep.check("(d) a perturbation grows: fitted rate > 0", T(rate > 0 ? 0 : 1), T(1), T(0));
}

}  // namespace
}  // namespace rcac

int main(int argc, char** argv) {
  std::vector<std::string> overrides;
  bool expect_violation = false, growth = false;
  double seconds = 20;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--set") && i + 1 < argc) overrides.push_back(argv[++i]);
    else if (!std::strcmp(argv[i], "--expect-violation")) expect_violation = true;
    else if (!std::strcmp(argv[i], "--growth")) growth = true;
    else if (!std::strcmp(argv[i], "--seconds") && i + 1 < argc) seconds = std::atof(argv[++i]);
    else {
      std::fprintf(stderr, "usage: proof_gimbal_lock [--set KEY=VALUE ...] [--expect-violation] [--seconds S] [--growth]\n");
      return 2;
    }
  }
  rcac::Scenario sc = rcac::builtin_scenario("gimbal-lock");
  rcac::apply_overrides(sc, overrides);
  rcac::proofs::Report rep;
  std::printf("Proof check of ERRATA A-13 in mp50: the gimbal-lock start lies in an invariant set\n");
  for (const auto& o : overrides) std::printf("     scenario override: %s\n", o.c_str());
  if (expect_violation) {
    // The check must be able to fail: with a perturbed start or a broken symmetry, (c) must see it.
    const bool stayed = rcac::closed_loop_stays_in_the_set(rep, sc, seconds);
    std::printf("%s: expected the closed loop to leave the set, and it %s\n", stayed ? "FAILED" : "ALL PASSED",
                stayed ? "did not" : "did");
    return stayed ? 1 : 0;
  }
  rcac::null_motion_of_the_pyramid(rep, sc);
  rcac::target_model_symmetry(rep, sc);
  // (c) over 20 s by default; the growth run does not repeat it (over 60 s the 1e-49 rounding of
  // mp50 has grown by e^16, near the bound 1e-40).
  if (growth) rcac::perturbation_growth(rep, sc, seconds);
  else rcac::closed_loop_stays_in_the_set(rep, sc, seconds);
  return rep.exit_code();
}
