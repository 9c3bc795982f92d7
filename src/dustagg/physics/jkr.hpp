#pragma once
// JKR normal interaction in code units (F_c = delta_c = 1), PHYSICS.md 2.1-2.3.
// In these units the JKR relations are universal: delta0/delta_c = (16/9)^(1/3) for any material.
#include <cmath>

namespace dustagg::jkr {

inline const double kDelta0 = std::cbrt(16.0 / 9.0);       // equilibrium overlap / delta_c
inline const double kAlphaBreak = std::pow(6.0, -2.0 / 3.0);  // alpha at delta = -delta_c
inline const double kCbrt6 = std::cbrt(6.0);
// U_n^W at delta = 0 (alpha = (2/3)^(2/3)); the paper's zero point of the normal energy (2.3).
inline const double kUWAtTouch = [] {
  const double a = std::pow(2.0 / 3.0, 2.0 / 3.0);
  return 4 * std::cbrt(6.0) * (0.8 * std::pow(a, 5) - 4.0 / 3.0 * std::pow(a, 3.5) + a * a / 3.0);
}();

// Contact radius alpha = a/a0 from the overlap delta (delta_c units), closed form of PHYSICS.md 2.1.
// Valid on the physical branch delta >= -delta_c; round-off at the break point is clamped.
inline double alpha_of_delta(double delta) {
  const double y = delta / kDelta0;
  double disc = 1.0 / 1296.0 + y * y * y / 729.0;
  disc = disc > 0 ? disc : 0;
  const double sq = std::sqrt(disc);
  // m = u + v with u v = -y/9 and u^3 + v^3 = 1/18. For y >= 0, v <= 0 and u + v cancels, so it
  // is computed as (u^3 + v^3)/(u^2 - u v + v^2) instead: full precision near touching (y = 0).
  const double u = std::cbrt(1.0 / 36.0 + sq);
  const double v = -y / (9.0 * u);
  const double m = y >= 0 ? (1.0 / 18.0) / (u * u - u * v + v * v) : u + v;
  const double s2m = std::sqrt(2 * m);
  double inner = 4.0 / (3.0 * s2m) - 2 * m;
  inner = inner > 0 ? inner : 0;
  const double x = 0.5 * (s2m + std::sqrt(inner));
  return x * x;
}

// Newton inversion of 3x^4 - 2x - y = 0 (x = sqrt(alpha)), started right of the root so that it
// converges monotonically. The reference for the closed form.
inline double alpha_of_delta_newton(double delta) {
  const double y = delta / kDelta0;
  double x = 1.0 + std::pow((std::abs(y) + 2.0) / 3.0, 0.25);
  for (int it = 0; it < 100; ++it) {
    const double g = 3 * x * x * x * x - 2 * x - y;
    const double dx = g / (12 * x * x * x - 2);
    x -= dx;
    if (std::abs(dx) < 1e-15 * x) break;
  }
  return x * x;
}

// delta(alpha) in delta_c units: 6^(1/3) (2 alpha^2 - 4/3 alpha^(1/2)).
inline double delta_of_alpha(double alpha) {
  return kCbrt6 * (2 * alpha * alpha - 4.0 / 3.0 * std::sqrt(alpha));
}

// Normal force F_n/F_c = 4 (alpha^3 - alpha^(3/2)); positive is repulsive.
inline double force_of_alpha(double alpha) { return 4 * (alpha * alpha * alpha - alpha * std::sqrt(alpha)); }
inline double force(double delta) { return force_of_alpha(alpha_of_delta(delta)); }

// Wada et al. (2007) eq. 6 form, zero at alpha = 0.
inline double energy_wada_of_alpha(double alpha) {
  const double a2 = alpha * alpha;
  return 4 * kCbrt6 * (0.8 * a2 * a2 * alpha - 4.0 / 3.0 * a2 * alpha * std::sqrt(alpha) + a2 / 3.0);
}

// Normal elastic energy in the paper's convention, U_n(delta = 0) = 0 (PHYSICS.md 2.3).
inline double energy_of_alpha(double alpha) { return energy_wada_of_alpha(alpha) - kUWAtTouch; }
inline double energy(double delta) { return energy_of_alpha(alpha_of_delta(delta)); }

}  // namespace dustagg::jkr
