// Dipole allocation of System B (Cruz, Bernstein 2013, (B.51–B.55); docs/MODEL.md §8), reference
// path, templated over the scalar T.
//
// The controller's u is a desired torque (N·m). Three coils can only produce torques orthogonal to
// the body-frame field b (T): τ = m × b = −b^× m for a dipole m (A·m²). The allocation
//   m = b^× u / (bᵀb)                                  (B.53)
// gives the applied torque
//   τ = −b^× m = −b^× b^× u / (bᵀb) = B_SC u,   B_SC = −b^× b^× / (bᵀb)   (B.54–B.55),
// the orthogonal projection of u onto the plane ⟂ b (B_SC is symmetric, idempotent, of rank 2,
// and B_SC b = 0): the component of u along b is lost. The fast path uses this code at double (it
// is a handful of flops; there is nothing to gain from a copy).
#pragma once

#include "rcac/common/errors.hpp"
#include "rcac/reference/rotation.hpp"

namespace rcac::reference::magnetic {

/// B_SC = −b^× b^× / (bᵀb) (B.55). InputError(field_name, …) if b is zero or not finite.
template <class T> Mat3<T> torque_projector(const Vec3<T>& b, const std::string& field_name = "b") {
  const T bb = b.squaredNorm();
  if (!all_finite(b)) throw InputError(field_name, "the magnetic field is not finite");
  if (!(bb > T(0))) throw InputError(field_name, "the magnetic field is zero: no torque can be allocated");
  const Mat3<T> bx = cross_matrix(b);
  return Mat3<T>(-(bx * bx) / bb);
}

/// The coil dipole m = b^× u / (bᵀb) (B.53), A·m² for u in N·m and b in T.
template <class T> Vec3<T> dipole_for_torque(const Vec3<T>& u, const Vec3<T>& b, const std::string& field_name = "b") {
  const T bb = b.squaredNorm();
  if (!all_finite(b)) throw InputError(field_name, "the magnetic field is not finite");
  if (!(bb > T(0))) throw InputError(field_name, "the magnetic field is zero: no torque can be allocated");
  return Vec3<T>(b.cross(u) / bb);
}

/// The torque of dipole m in field b: τ = m × b = −b^× m (B.51), N·m.
template <class T> Vec3<T> magnetic_torque(const Vec3<T>& m, const Vec3<T>& b) { return Vec3<T>(m.cross(b)); }

}  // namespace rcac::reference::magnetic
