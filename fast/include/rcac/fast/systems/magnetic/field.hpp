// IGRF-14 field, orbit time and Earth rotation in the fast path (double), System B (docs/MODEL.md §8).
//
// The same model as reference/include/rcac/reference/systems/magnetic/igrf.hpp (see the
// formulas there), by a different algorithm: the coefficients are interpolated to one date once
// (set_decimal_year), and each evaluation is Cunningham's recursion of V_nm, W_nm in Earth-fixed
// Cartesian coordinates with the gradient of Montenbruck & Gill (Satellite Orbits, §3.2.4), which
// needs no angle and has no pole singularity. GeographicLib's Clenshaw summation
// (SphericalHarmonic, Schmidt normalization) of the same coefficients is kept beside it as an
// independent check (earth_fixed_clenshaw_nT; it is 3× slower, docs/SPEED.md). Geodetic input
// goes through GeographicLib::Geocentric (WGS84); the Earth rotation angle is ERFA's eraEra00.
#pragma once

#include <Eigen/Core>

#include <memory>

namespace rcac::fast::magnetic {

class IgrfField {
 public:
  /// IGRF-14 at a decimal year in [1900, 2030]; throws rcac::InputError("decimal_year") otherwise.
  explicit IgrfField(double decimal_year);
  IgrfField(const IgrfField&);
  IgrfField& operator=(const IgrfField&);
  IgrfField(IgrfField&&) noexcept;
  IgrfField& operator=(IgrfField&&) noexcept;
  ~IgrfField();

  /// Re-interpolates the coefficients (in place, no allocation; about a tenth of an evaluation).
  void set_decimal_year(double decimal_year);
  double decimal_year() const;

  /// Field (nT) in Earth-fixed Cartesian components at an Earth-fixed position (m).
  /// Throws rcac::InputError("position_m") for a non-finite position or radius 0.
  Eigen::Vector3d earth_fixed_nT(const Eigen::Vector3d& position_earth_fixed_m) const;
  /// The same by GeographicLib's Clenshaw summation (an independent check of the recursion).
  Eigen::Vector3d earth_fixed_clenshaw_nT(const Eigen::Vector3d& position_earth_fixed_m) const;

  /// (X north, Y east, Z down) in nT at geocentric radius (km), colatitude [0, π], east longitude.
  Eigen::Vector3d xyz_geocentric_nT(double radius_km, double colatitude_rad, double longitude_rad) const;

  /// (X north, Y east, Z down) in nT in the geodetic (WGS84) local frame.
  Eigen::Vector3d xyz_geodetic_nT(double latitude_rad, double longitude_rad, double height_km) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// ERFA eraEra00: Earth rotation angle (rad, [0, 2π)) at a two-part Julian date in UT1.
double earth_rotation_angle_rad(double jd_ut1_a, double jd_ut1_b);

/// Decimal year of a two-part Julian date (ERFA's calendar: Y + days since 1 January 0h / days in Y).
double decimal_year(double jd_a, double jd_b);

/// r_E = R₃(ERA) r_I (inertial → Earth-fixed); the transpose maps back.
Eigen::Matrix3d inertial_to_earth_fixed(double era_rad);

}  // namespace rcac::fast::magnetic
