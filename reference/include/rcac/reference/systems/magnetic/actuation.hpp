// System B's non-RCAC controllers (none, pd) and the coils' saturation (docs/MODEL.md §8.1a). The
// paper's RCAC controllers are in rcac.hpp and system.hpp (rcac_torque_Nm).
//
// A controller gives the desired torque u (N·m); the allocation (B.53) turns it into the coil
// dipole d with the measured field; the saturation then keeps each coil within its limit.
#pragma once

#include "rcac/reference/performance.hpp"
#include "rcac/reference/systems/magnetic/allocation.hpp"
#include "rcac/scenario/systems/magnetic.hpp"

#include <optional>

namespace rcac::reference::magnetic {

/// The desired torque of the scenario's controller from the attitude error of the sample:
/// none: u = 0; pd: u = −k_S S − k_ω ω̃ (a test controller; it is not the paper's).
template <class T> Vec3<T> desired_torque_Nm(const rcac::magnetic::Parameters& p, const Performance<T>& e) {
  switch (p.controller) {
    case rcac::magnetic::Controller::None: return Vec3<T>::Zero();
    case rcac::magnetic::Controller::Pd: return Vec3<T>(-T(p.pd_k_S_Nm) * e.S - T(p.pd_k_omega_Nms) * e.omega_tilde);
  }
  return Vec3<T>::Zero();
}

/// Keeps every coil within ±limit (A·m²): per coil (clamp each), or by scaling the whole vector
/// so that its largest coil is at the limit (the torque keeps its direction). No limit: d itself.
template <class T>
Vec3<T> saturate_dipole(const Vec3<T>& d, const std::optional<double>& limit_Am2, rcac::magnetic::DipoleClip clip) {
  using std::abs;
  if (!limit_Am2) return d;
  const T m = T(*limit_Am2);
  const auto clamp = [&](const Vec3<T>& v) {
    Vec3<T> out;
    for (int i = 0; i < 3; ++i) out(i) = v(i) > m ? m : v(i) < -m ? T(-m) : v(i);
    return out;
  };
  if (clip == rcac::magnetic::DipoleClip::PerCoil) return clamp(d);
  const T largest = d.cwiseAbs().maxCoeff();
  if (!(largest > m)) return d;
  // d · (m / largest) can round one ulp above m in its largest coil; clamp that ulp away so the
  // limit holds exactly (the direction changes by at most an ulp).
  return clamp(Vec3<T>(d * (m / largest)));
}

/// The coils' dipole for the desired torque u in the field b (T): the allocation (B.53), then the
/// saturation of the scenario. InputError(field_name) for a zero field.
template <class T>
Vec3<T> coil_dipole_Am2(const rcac::magnetic::Parameters& p, const Vec3<T>& u, const Vec3<T>& b_T, const std::string& field_name) {
  return saturate_dipole<T>(dipole_for_torque<T>(u, b_T, field_name), p.dipole_limit_Am2, p.dipole_clip);
}

}  // namespace rcac::reference::magnetic
