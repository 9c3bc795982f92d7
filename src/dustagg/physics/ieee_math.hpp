#pragma once
// The step's transcendental functions written with IEEE-exact operations only (+, -, *, / and
// sqrt, correctly rounded everywhere; nearbyint, frexp and ldexp, exact), in a fixed order and
// with no fused multiply-add (the build forbids contraction on the host, -fmad=false on the
// device). So every backend, on the host or on a GPU, gets the same bits from them, where the
// C library's and the device's sin, cos and cbrt may differ in the last place. They are accurate
// to a few ulps (sin, cos: 2; cbrt: 3; tests/kernels/test_ieee_math.cpp), not correctly rounded: what they buy is that
// the result is a property of the program, not of the machine. docs/physics-choices.md says why.
#include <cmath>
#include <cstdint>

#include "dustagg/physics/host_device.hpp"

namespace dustagg::ieee {

// sin a and cos a for |a| < 2^20 (the angle a particle turns in one step is far below 1): the
// argument reduced by a multiple k of pi/2 split into three parts (k pi/2 exact with |k| < 2^21),
// then Taylor polynomials on |r| <= pi/4 (truncation below 1e-19 relative).
DUSTAGG_HD inline void sin_cos(double a, double& s, double& c) {
  constexpr double kTwoOverPi = 0.6366197723675814;
  constexpr double kPio2Hi = 1.5707963267341256;         // pi/2 to 33 bits
  constexpr double kPio2Mid = 6.077100506303966e-11;     // the next 33 bits
  constexpr double kPio2Lo = 2.0222662487959506e-21;     // the rest, to 53 bits
  const double k = std::nearbyint(a * kTwoOverPi);
  const double r = ((a - k * kPio2Hi) - k * kPio2Mid) - k * kPio2Lo;
  const double r2 = r * r;
  // sin r = r + r^3 (-1/3! + r^2 (1/5! - ...)), to r^17; cos r = 1 - r^2/2 + r^4 (1/4! - ...), to r^18.
  const double ps =
      -1.0 / 6 +
      r2 * (1.0 / 120 +
            r2 * (-1.0 / 5040 +
                  r2 * (1.0 / 362880 +
                        r2 * (-1.0 / 39916800 +
                              r2 * (1.0 / 6227020800 + r2 * (-1.0 / 1307674368000 + r2 * (1.0 / 355687428096000)))))));
  const double pc =
      1.0 / 24 +
      r2 * (-1.0 / 720 +
            r2 * (1.0 / 40320 +
                  r2 * (-1.0 / 3628800 +
                        r2 * (1.0 / 479001600 +
                              r2 * (-1.0 / 87178291200 + r2 * (1.0 / 20922789888000 + r2 * (-1.0 / 6402373705728000)))))));
  const double sr = r + r * (r2 * ps);
  const double cr = (1 - 0.5 * r2) + (r2 * r2) * pc;
  switch (static_cast<int>(static_cast<int64_t>(k) & 3)) {
    case 0: s = sr; c = cr; break;
    case 1: s = cr; c = -sr; break;
    case 2: s = -sr; c = -cr; break;
    default: s = -cr; c = sr; break;
  }
}

// The cube root: x = m 2^(3q) with m in [1/2, 4) (frexp and ldexp, exact), four of Halley's
// steps y <- y (y^3 + 2m) / (2 y^3 + m) from a line through the ends of [1/2, 4) (cubic
// convergence: 11% off at worst, then 4e-4, 2e-11, round-off) and
// one of Newton's as a correction, then 2^q. Zero, infinities and
// NaN are returned as they are.
DUSTAGG_HD inline double cbrt(double x) {
  if (x == 0 || !(x - x == 0)) return x;  // 0, +-inf, NaN
  const double ax = x < 0 ? -x : x;
  int e = 0;
  const double f = std::frexp(ax, &e);  // ax = f 2^e, f in [1/2, 1)
  int q = e / 3, rem = e - 3 * q;
  if (rem < 0) { rem += 3; --q; }
  const double m = std::ldexp(f, rem);  // [1/2, 4)
  double y = 0.7937005259840998 + 0.22677157885259994 * (m - 0.5);
  for (int it = 0; it < 4; ++it) {
    const double y3 = y * y * y;
    y = y * ((y3 + 2 * m) / (2 * y3 + m));
  }
  // A last Newton step as a small correction of y: its own round-off is a fraction of an ulp.
  y = y - (y - m / (y * y)) * (1.0 / 3);
  const double r = std::ldexp(y, q);
  return x < 0 ? -r : r;
}

}  // namespace dustagg::ieee
