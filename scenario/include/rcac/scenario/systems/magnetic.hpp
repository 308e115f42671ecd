// System B's part of a scenario: a rigid spacecraft on the circular orbit of Table 1, actuated by
// three magnetic torque coils in the IGRF-14 field (docs/MODEL.md §8; Cruz & Bernstein 2013).
//
// The common part of the scenario holds what both systems share: the initial attitude R(0) and
// rate ω(0), the command (R_d(0) = command_attitude, ω_d = command_rate), a of (B.39), the sample
// time h, the run length and the divergence bound.
#pragma once

#include "rcac/scenario/inputs.hpp"
#include "rcac/scenario/schema.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace rcac {
struct Scenario;
}

namespace rcac::magnetic {

/// Which controller computes the desired torque u: none, a test controller, or one of the paper's
/// two RCAC controllers.
enum class Controller {
  None,               ///< u = 0: the uncontrolled plant (d = 0, τ = 0)
  Pd,                 ///< u = −k_S S − k_ω ω̃ (N·m): a textbook test controller, not the paper's
  RcacAveraged,       ///< the paper's RCAC with the averaged Markov parameter H̃ (B.56–B.60)
  RcacDecentralized,  ///< the paper's three single-output RCAC controllers with H_i′ (B.61–B.67)
};

/// B-1: the normalization of the RLS step (B.32–B.33).
enum class RlsNormalization {
  UnitTerm,  ///< g = 1 + φᵀPφ: the standard RLS step toward û (default)
  Printed,   ///< g = φᵀPφ as printed (sign corrected): a projection; P becomes singular along φ
};

/// B-3: which retrospective controls the RLS fits at each sample.
enum class RetrospectiveFit {
  Newest,    ///< the newest û only, by the recursive step (B.31–B.33) (default: the per-step problems decouple)
  RefitAll,  ///< all û of the last horizon_samples samples, recomputed with the current H and fitted by a
             ///< batch regularized least-squares solve (no recursion; P unused)
};

/// How a dipole beyond the per-coil limit m_max is brought within it.
enum class DipoleClip {
  PerCoil,      ///< d_i ← clamp(d_i, −m_max, m_max) per coil: what saturating coil drivers do. Default.
  ScaleVector,  ///< d ← d · m_max / max_i |d_i|: keeps the torque's direction, shrinks its size.
};

/// What is held over a sample interval (ERRATA.md, System B "sampled-data actuation").
enum class ActuationHold {
  Dipole,  ///< d_k from the field at the sample, held; the torque d_k × b(t) follows the field. Default.
  Torque,  ///< (B.54) read in continuous time: u_k held, re-allocated to the field at every instant,
           ///< so the torque is B_SC(t) u_k (the coils are assumed to know the true field).
};

/// The epoch of t = 0, a UTC date and time ("YYYY-MM-DDTHH:MM:SS[.fff][Z]"), split so that every
/// precision converts the same decimals: JD(UTC) = julian_day_number − ½ + seconds_of_day / 86400.
struct Epoch {
  long long julian_day_number = 0;  ///< JDN of the civil date (noon-based)
  std::string seconds_of_day;       ///< decimal text, e.g. "43200.25"
  int year = 0;
};
/// Parses the epoch text; InputError(field, …) names what is wrong with it.
Epoch parse_epoch_utc(const std::string& text, const std::string& field);
/// The decimal year (Y + days since 1 January 0h / days in Y) at t seconds after the epoch, in double.
double decimal_year_after(const Epoch& e, double t_s);

struct Parameters {
  // ---- Plant (B.1–B.2) ----
  /// Inertia, kg·m². Default: the paper's "arbitrary" inertia (section VI).
  Eigen::Matrix3d J_kgm2 = (Eigen::Matrix3d() << 5, -0.1, -0.5, -0.1, 2, 1, -0.5, 1, 3.5).finished();

  // ---- Orbit (Table 1): circular, elements referred to the Earth's equator ----
  double inclination_deg = 87;
  double raan_deg = 0;
  double argument_of_perigee_deg = 0;
  double mean_anomaly_at_epoch_deg = 0;
  double orbit_period_s = 5615;  ///< the semi-major axis follows from μ_Earth (Kepler's third law)

  // ---- Time and field ----
  /// Epoch of t = 0 (UTC, taken as UT1; docs/ERRATA.md "System B frames"). The default,
  /// 2010-01-01T00:00:00, is IGRF-11's main-field epoch (the paper used IGRF-11 and gives no date).
  std::string epoch_utc = "2010-01-01T00:00:00";

  // ---- Sensing and actuation ----
  double field_noise_std_nT = 0;           ///< Gaussian noise per axis on the measured body-frame field; 0 = none
  std::optional<double> dipole_limit_Am2;  ///< per-coil limit m_max (A·m²); null = no saturation
  DipoleClip dipole_clip = DipoleClip::PerCoil;
  ActuationHold actuation_hold = ActuationHold::Dipole;

  // ---- Controller ----
  Controller controller = Controller::None;
  double pd_k_S_Nm = 1e-6;           ///< k_S of the PD test controller, N·m per unit of S
  double pd_k_omega_Nms = 5e-3;      ///< k_ω of the PD test controller, N·m per rad/s of ω̃

  // ---- RCAC (B, Table 2; docs/MODEL.md §8.8–§8.10) ----
  int n_c = 10;                     ///< controller order (B.27)
  double P0 = 100;                  ///< P(0) = P0 I
  double R_U = 10;                  ///< R_U = R_U I₃ per step (B-4: the published value; a result to report)
  double epsilon = 1e-5;            ///< R_Z = diag(ε I₃, ε² I₃) (decentralized: diag(ε, ε²))
  double alpha = 0.1;               ///< α of (B.50), (B.60), 1/(kg·m²) (not in (B.67), as printed)
  bool alpha_in_decentralized = false;  ///< (B.67) as printed has no α; true: H_i′ scaled by α as (B.50), (B.60) are
  int q_g = 1;                      ///< B-2: û(k − q_g) is paired with φ(k − q_g − 1)
  RlsNormalization rls_normalization = RlsNormalization::UnitTerm;  ///< B-1
  double averaging_window_s = 84225;  ///< B-5: window of (B.57), 15 orbits (~ one sidereal day)
  double averaging_step_s = 10;       ///< B-5: its sampling step (trapezoid)
  RetrospectiveFit retrospective_fit = RetrospectiveFit::Newest;  ///< B-3
  int horizon_samples = 0;  ///< B-3: s of (B.15), samples; 0 = one orbit, floor(orbit_period_s / h) (Table 2)

  // ---- Report ----
  double settling_bound_deg = 3;  ///< the per-orbit report's settling bound on φ_eig, deg
};

/// s of (B.15): horizon_samples, or one orbit of samples when it is 0.
int horizon_of(const Parameters& p, double sample_time_s);

/// The epoch of this part, parsed (the text is checked by validate()).
Epoch epoch_of(const Parameters& p);

/// Throws InputError naming the first invalid field of this part (the common part is checked by
/// rcac::validate).
void validate(const Scenario& s, const Parameters& p);

/// Built-in scenarios of System B (the paper's M2R/M2S scenarios arrive with its controller).
std::vector<std::string> builtin_names(const Parameters&);
std::optional<Scenario> builtin(const Parameters&, const std::string& name);

/// The scenario-file schema of this part (scenario/src/systems/magnetic.cpp).
const std::vector<schema::Field<Parameters>>& fields(const Parameters&);

/// The errata block of a result's manifest: what this run neglects and how it reads the paper.
nlohmann::json errata_json(const Scenario& s, const Parameters& p, const std::string& integrator_tolerance);
/// The system's part of a manifest's noise block.
nlohmann::json noise_json(const Parameters& p);

std::string to_string(Controller);
std::string to_string(DipoleClip);
std::string to_string(ActuationHold);
std::string to_string(RlsNormalization);
std::string to_string(RetrospectiveFit);
/// True for the paper's controllers (the ones with an RLS state).
inline bool is_rcac(Controller c) { return c == Controller::RcacAveraged || c == Controller::RcacDecentralized; }

/// The name of System B in scenario files and manifests.
constexpr const char* system_name_of(const Parameters&) { return "magnetic"; }
/// The period of the orbit, s (the scenario's orbit_period_s; `--orbits`, rcac/scenario/systems.hpp).
inline double orbit_period_of(const Parameters& p) { return p.orbit_period_s; }

}  // namespace rcac::magnetic
