#pragma once
// Seeded random numbers that are the same on every platform: std::mt19937_64's output sequence
// is fixed by the standard, the conversions to doubles below are ours (std distributions are not
// portable across standard libraries).
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

#include "dustagg/physics/vec3.hpp"

namespace dustagg {

class Rng {
 public:
  explicit Rng(uint64_t seed) : engine_(seed) {}
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }  // [0, 1)
  double normal() {
    // Box-Muller; 1 - u keeps the logarithm finite.
    const double u = 1.0 - uniform(), v = uniform();
    return std::sqrt(-2.0 * std::log(u)) * std::cos(2 * std::numbers::pi * v);
  }
  uint64_t below(uint64_t n) { return static_cast<uint64_t>(uniform() * static_cast<double>(n)); }
  Vec3 unit_vector() {
    Vec3 v;
    do { v = {normal(), normal(), normal()}; } while (norm2(v) < 1e-20);
    return normalized(v);
  }
  uint64_t raw() { return engine_(); }

 private:
  std::mt19937_64 engine_;
};

// A uniformly random rotation, as a rotation vector (axis * angle) from a random unit quaternion.
inline Vec3 random_rotation(Rng& rng) {
  double q[4];
  double n2 = 0;
  do {
    n2 = 0;
    for (double& c : q) { c = rng.normal(); n2 += c * c; }
  } while (n2 < 1e-20);
  const double n = std::sqrt(n2);
  for (double& c : q) c /= n;
  if (q[0] < 0) for (double& c : q) c = -c;
  const double angle = 2 * std::acos(std::fmin(1.0, q[0]));
  const Vec3 axis{q[1], q[2], q[3]};
  const double s = norm(axis);
  if (s < 1e-300) return {};
  return (angle / s) * axis;
}

}  // namespace dustagg
