// sin x and cos x together for the fast path's gimbal angles (System A's right-hand side: four pairs
// per evaluation, ~25 000 pairs in a 50 s run).
//
// Why not std::sin / std::cos: glibc's sincos was 17 % of the fast nominal run's instructions, and
// as a call it clobbers every xmm register of the loop around it. This one is inline, has no table,
// and gives the same bits on every machine and C library (glibc picks an FMA or a non-FMA variant
// at run time, and its versions have differed in the last bit).
//
// Method: the one of FreeBSD's msun (k_sin.c, k_cos.c, e_rem_pio2.c; fdlibm, Sun Microsystems
// 1993), rewritten here; the polynomial coefficients and the split of π/2 are that library's:
//  1. x = n π/2 + (y₀ + y₁), |y₀ + y₁| ≤ π/4 (a little more at the rounding of n), with π/2 in
//     three 33-bit parts so that n·part is exact for |n| < 2²⁰; the second and third parts are used
//     only when the first subtraction cancelled more than 16 (49) bits.
//  2. sin and cos of y₀ + y₁ by the degree-13 and degree-14 minimax polynomials of msun, whose
//     approximation error is below 2⁻⁵⁸ relative; the tail y₁ enters to first order.
//  3. The quadrant n mod 4 picks ±sin or ±cos.
// Error: below 1 ulp (msun's bound); tests/sgcmg/test_fast_path.cpp (FastSincos.*) measures it against
// long double over 2·10⁶ arguments. |x| ≥ 2²⁰ π/2 (1.6·10⁶ rad) and non-finite x go to std::sin and
// std::cos, whose reduction handles any size.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

namespace rcac::fast {

namespace sincos_detail {
inline int biased_exponent(double x) {
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  return static_cast<int>((bits >> 52) & 0x7ff);
}

// msun's coefficients (k_sin.c S1–S6, k_cos.c C1–C6).
constexpr double S1 = -1.66666666666666324348e-01, S2 = 8.33333333332248946124e-03,
                 S3 = -1.98412698298579493134e-04, S4 = 2.75573137070700676789e-06,
                 S5 = -2.50507602534068634195e-08, S6 = 1.58969099521155010221e-10;
constexpr double C1 = 4.16666666666666019037e-02, C2 = -1.38888888888741095749e-03,
                 C3 = 2.48015872894767294178e-05, C4 = -2.75573143513906633035e-07,
                 C5 = 2.08757232129817482790e-09, C6 = -1.13596475577881948265e-11;
// 2/π to 53 bits, π/2 = pio2_1 + pio2_2 + pio2_3 + pio2_3t in 33-bit parts, pio2_kt = the rest after part k.
constexpr double inv_pio2 = 6.36619772367581382433e-01;
constexpr double pio2_1 = 1.57079632673412561417e+00, pio2_1t = 6.07710050650619224932e-11;
constexpr double pio2_2 = 6.07710050630396597660e-11, pio2_2t = 2.02226624879595063154e-21;
constexpr double pio2_3 = 2.02226624871116645580e-21, pio2_3t = 8.47842766036889956997e-32;
constexpr double medium_limit = 1647099.3291652855;  // 2²⁰ π/2: n·pio2_k exact below it
constexpr double round_shift = 6755399441055744.0;    // 1.5·2⁵²: (t + shift) − shift rounds t to an integer

/// sin(y₀ + y₁), |y₀ + y₁| ≲ π/4, |y₁| ≤ ulp(y₀)/2.
inline double kernel_sin(double y0, double y1) {
  const double z = y0 * y0, w = z * z, v = z * y0;
  const double r = S2 + z * (S3 + z * S4) + z * w * (S5 + z * S6);
  return y0 - ((z * (0.5 * y1 - v * r) - y1) - v * S1);
}
/// cos(y₀ + y₁), as kernel_sin. 1 − z/2 is formed with its rounding error carried (h + ((1 − h) − z/2)).
inline double kernel_cos(double y0, double y1) {
  const double z = y0 * y0, w = z * z;
  const double r = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
  const double hz = 0.5 * z, h = 1.0 - hz;
  return h + (((1.0 - h) - hz) + (z * r - y0 * y1));
}
}  // namespace sincos_detail

/// s = sin x, c = cos x (x in rad), each within 1 ulp.
inline void sincos_rad(double x, double& s, double& c) {
  using namespace sincos_detail;
  if (!(std::abs(x) < medium_limit)) {  // also NaN and ±Inf
    s = std::sin(x);
    c = std::cos(x);
    return;
  }
  // Step 1: n = round(x 2/π), y = x − n π/2 in up to three rounds of 33 bits of π/2 each.
  const double fn = (x * inv_pio2 + round_shift) - round_shift;
  const long n = static_cast<long>(fn);
  double r = x - fn * pio2_1;  // exact (Sterbenz and the 33-bit part)
  double w = fn * pio2_1t;
  double y0 = r - w;
  const int ex = biased_exponent(x);
  if (ex - biased_exponent(y0) > 16) {  // cancellation: a second round with 33 more bits
    const double t = r;
    w = fn * pio2_2;
    r = t - w;
    w = fn * pio2_2t - ((t - r) - w);
    y0 = r - w;
    if (ex - biased_exponent(y0) > 49) {  // and a third (x within 2⁻⁴⁹ of a multiple of π/2)
      const double t2 = r;
      w = fn * pio2_3;
      r = t2 - w;
      w = fn * pio2_3t - ((t2 - r) - w);
      y0 = r - w;
    }
  }
  const double y1 = (r - y0) - w;
  // Steps 2 and 3.
  const double sy = kernel_sin(y0, y1), cy = kernel_cos(y0, y1);
  switch (n & 3) {
    case 0: s = sy; c = cy; break;
    case 1: s = cy; c = -sy; break;
    case 2: s = -sy; c = -cy; break;
    default: s = -cy; c = sy; break;
  }
}

}  // namespace rcac::fast
