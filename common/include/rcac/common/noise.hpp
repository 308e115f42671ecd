// Measurement noise: a documented, portable generator, identical on every platform.
//
// Uniforms: xoshiro256** (Blackman & Vigna, 2018), state seeded by four outputs of splitmix64(seed).
// u = ((x >> 11) + 1) · 2⁻⁵³ ∈ (0, 1]. Gaussians: Box–Muller, in long double, both outputs used
// (cos first, then sin), each rounded to double. The rounded double is the noise sample: every
// path (double, long double, multiprecision) adds the same binary number to the same ω.
#pragma once

#include <cmath>
#include <cstdint>

namespace rcac {

class NoiseStream {
 public:
  explicit NoiseStream(std::uint64_t seed) {
    std::uint64_t z = seed;
    for (auto& s : state_) s = splitmix64(z);
  }
  static const char* algorithm() {
    return "xoshiro256** seeded by splitmix64; Box-Muller in long double (cos then sin), rounded to double";
  }

  std::uint64_t next_u64() {
    const std::uint64_t result = rotl(state_[1] * 5, 7) * 9;
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 45);
    return result;
  }
  /// Uniform on (0, 1], exact in double.
  double next_uniform() { return static_cast<double>((next_u64() >> 11) + 1) * 0x1.0p-53; }
  /// Standard normal.
  double next_gaussian() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const long double u1 = next_uniform(), u2 = next_uniform();
    const long double radius = std::sqrt(-2.0L * std::log(u1));
    const long double angle = 2.0L * 3.141592653589793238462643383279502884L * u2;
    spare_ = static_cast<double>(radius * std::sin(angle));
    has_spare_ = true;
    return static_cast<double>(radius * std::cos(angle));
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  static std::uint64_t splitmix64(std::uint64_t& z) {
    std::uint64_t r = (z += 0x9e3779b97f4a7c15ULL);
    r = (r ^ (r >> 30)) * 0xbf58476d1ce4e5b9ULL;
    r = (r ^ (r >> 27)) * 0x94d049bb133111ebULL;
    return r ^ (r >> 31);
  }
  std::uint64_t state_[4];
  double spare_ = 0;
  bool has_spare_ = false;
};

}  // namespace rcac
