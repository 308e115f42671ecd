// What System B's spacecraft sees along its orbit, fast path: the same quantities as the reference
// environment (reference/.../systems/magnetic/environment.hpp), from independent code: the field
// by Cunningham's recursion (field.hpp; GeographicLib's summation is kept as its check), the Earth
// rotation angle from ERFA's eraEra00, the orbit in double (orbit.hpp).
#pragma once

#include "rcac/fast/systems/magnetic/field.hpp"
#include "rcac/fast/systems/magnetic/orbit.hpp"
#include "rcac/reference/systems/magnetic/environment.hpp"
#include "rcac/scenario/systems/magnetic.hpp"

#include <limits>

namespace rcac::fast::magnetic {

class Environment {
 public:
  explicit Environment(const rcac::magnetic::Parameters& p);

  reference::magnetic::OrbitPoint<double> at(double t_s) const;
  /// B_I(t) is a function of time alone (the orbit is prescribed), and the loop asks for the same
  /// instants twice: the sample and the integrator's first stage, the last stage and the next
  /// sample. The two newest values are remembered, so a run's environment is not shared between
  /// threads.
  Eigen::Vector3d field_inertial_nT(double t_s) const;

  const CircularOrbit& orbit() const { return orbit_; }
  static const char* method() { return "fast: Cunningham recursion (IGRF-14), ERFA eraEra00, circular orbit"; }

 private:
  double era_rad(double t_s) const;
  Eigen::Vector3d evaluate_field_inertial_nT(double t_s) const;
  CircularOrbit orbit_;
  double jd_a_ = 0, jd_b_ = 0;  ///< epoch of t = 0, two-part Julian date (UTC = UT1)
  IgrfField field_;
  struct Remembered {
    double t_s = std::numeric_limits<double>::quiet_NaN();  // NaN: empty (never equal)
    Eigen::Vector3d B_I_nT;
  };
  mutable Remembered remembered_[2];
  mutable int newest_ = 0;
};

}  // namespace rcac::fast::magnetic
