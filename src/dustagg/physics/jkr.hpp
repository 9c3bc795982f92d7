#pragma once
// JKR normal interaction in code units (F_c = delta_c = 1), docs/physics.md 2.1-2.3.
// In these units the JKR relations are universal: delta0/delta_c = (16/9)^(1/3) for any material.
#include <algorithm>
#include <cmath>

#include "dustagg/physics/host_device.hpp"

// The CUDA backend's kernels cannot read the host's dynamically initialised constants below: they
// read copies of the host values in device memory (so both backends compute with the same bits).
// DUSTAGG_JKR_CONSTANT(host, device) is the one the code being compiled can see.
#if defined(__CUDA_ARCH__)
#define DUSTAGG_JKR_CONSTANT(host_value, device_value) (device_value)
#else
#define DUSTAGG_JKR_CONSTANT(host_value, device_value) (host_value)
#endif

namespace dustagg::jkr {

struct ScalarConstants {
  double delta0, inv_delta0, cbrt6, uw_at_touch, x_break, y_break;
};
#if defined(__CUDACC__)
// One copy on the device for the whole program (defined in cuda/jkr_device.cu, the CUDA library
// built with separable compilation), so that every kernel of every CUDA file reads what
// upload_device_constants() put there.
extern __device__ ScalarConstants g_device_scalars;
#endif


inline const double kDelta0 = std::cbrt(16.0 / 9.0);       // equilibrium overlap / delta_c
inline const double kInvDelta0 = 1.0 / kDelta0;
inline const double kAlphaBreak = std::pow(6.0, -2.0 / 3.0);  // alpha at delta = -delta_c
inline const double kCbrt6 = std::cbrt(6.0);
// U_n^W at delta = 0 (alpha = (2/3)^(2/3)); the paper's zero point of the normal energy (2.3).
inline const double kUWAtTouch = [] {
  const double a = std::pow(2.0 / 3.0, 2.0 / 3.0);
  return 4 * std::cbrt(6.0) * (0.8 * std::pow(a, 5) - 4.0 / 3.0 * std::pow(a, 3.5) + a * a / 3.0);
}();

// Contact radius alpha = a/a0 from the overlap delta (delta_c units), closed form of docs/physics.md 2.1.
// Valid on the physical branch delta >= -delta_c; round-off at the break point is clamped. The
// reference for the fast inversion below and its fallback beyond the table.
DUSTAGG_HD inline double alpha_of_delta_closed(double delta) {
  const double y = delta / DUSTAGG_JKR_CONSTANT(kDelta0, ::dustagg::jkr::g_device_scalars.delta0);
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

namespace detail {
// Fast inversion (docs/physics.md 2.1: "closed form" or "Newton" are both allowed; this is neither
// iteration nor cube root, and as exact). With x = sqrt(alpha) = x_b + u, where x_b = 6^(-1/3) is
// the root at the break point and y_b = delta_b/delta0 = -1.5 x_b, 3x^4 - 2x = y becomes (using
// 12 x_b^3 = 2) the well-conditioned
//   q(u) = u^2 (3u^2 + 12 x_b u + 18 x_b^2) = Y,   Y = y - y_b >= 0,
// whose root divided by t = sqrt(Y) is smooth, with no square-root singularity at the break point.
// u/t is tabulated as degree-7 polynomials on 128 equal pieces of t in [0, 8] (y up to 63; beyond,
// the closed form): relative truncation error 6e-18, so the result is exact to round-off (tested
// against Newton in tests/unit/test_jkr.cpp). One root, no division, no iteration, no branch in
// range, and no state: the result depends on delta only, as restarts and thread counts need.
inline const double kXBreak = std::cbrt(1.0 / 6.0);
inline const double kYBreak = -1.5 * kXBreak;

struct InverseTable {
  static constexpr int kIntervals = 128;
  static constexpr int kDegree = 7;
  static constexpr double kTMax = 8.0;
  static constexpr double kInvWidth = kIntervals / kTMax;
  alignas(64) double c[kIntervals][kDegree + 1];  // u/t = sum_m c[k][m] s^m, s in [-1, 1] on piece k
};

// u(t)/t by bisection in long double (table construction only).
inline long double u_over_t_reference(long double t) {
  const long double xb = std::cbrt(1.0L / 6.0L);
  if (t == 0) return 1.0L / (std::sqrt(18.0L) * xb);
  const long double Y = t * t;
  long double lo = 0, hi = t / (std::sqrt(18.0L) * xb);  // q(u) >= 18 x_b^2 u^2
  for (int it = 0; it < 200; ++it) {
    const long double mid = 0.5L * (lo + hi);
    ((mid * mid * ((3 * mid + 12 * xb) * mid + 18 * xb * xb)) < Y ? lo : hi) = mid;
  }
  return 0.5L * (lo + hi) / t;
}

// Chebyshev interpolation on each piece, converted to monomials in s.
inline InverseTable make_inverse_table() {
  constexpr int n = InverseTable::kDegree + 1;
  constexpr long double pi = 3.141592653589793238462643383279502884L;
  InverseTable tab{};
  const long double w = InverseTable::kTMax / InverseTable::kIntervals;
  for (int k = 0; k < InverseTable::kIntervals; ++k) {
    long double f[n], cheb[n] = {}, mono[n] = {};
    for (int j = 0; j < n; ++j) f[j] = u_over_t_reference(w * (k + 0.5L + 0.5L * std::cos(pi * (j + 0.5L) / n)));
    for (int m = 0; m < n; ++m) {
      for (int j = 0; j < n; ++j) cheb[m] += f[j] * std::cos(pi * m * (j + 0.5L) / n);
      cheb[m] *= (m == 0 ? 1.0L : 2.0L) / n;
    }
    long double t_prev[n] = {1}, t_cur[n] = {0, 1};  // T_0, T_1 as monomial coefficients
    for (int q = 0; q < n; ++q) mono[q] += cheb[0] * t_prev[q] + cheb[1] * t_cur[q];
    for (int m = 2; m < n; ++m) {
      long double t_next[n] = {};
      for (int q = 0; q < n; ++q) t_next[q] = (q > 0 ? 2 * t_cur[q - 1] : 0) - t_prev[q];
      for (int q = 0; q < n; ++q) { t_prev[q] = t_cur[q]; t_cur[q] = t_next[q]; mono[q] += cheb[m] * t_next[q]; }
    }
    for (int q = 0; q < n; ++q) tab.c[k][q] = static_cast<double>(mono[q]);
  }
  return tab;
}
inline const InverseTable kInverse = make_inverse_table();
}  // namespace detail

#if defined(__CUDACC__)
// The device's copy of the table (cuda/jkr_device.cu).
extern __device__ detail::InverseTable g_device_inverse;
// Copies the host's constants and table to the device (before the first kernel that reads them).
void upload_device_constants();
#endif
inline ScalarConstants scalar_constants_from_host() {
  return {kDelta0, kInvDelta0, kCbrt6, kUWAtTouch, detail::kXBreak, detail::kYBreak};
}

namespace detail {
// Y = y - y_b >= 0 (clamped at the break point) from delta. The clamp as (Y + |Y|)/2, exact, so
// that loops over many contacts vectorise without a select.
DUSTAGG_HD inline double overlap_excess(double delta) {
  const double Y = delta * DUSTAGG_JKR_CONSTANT(kInvDelta0, ::dustagg::jkr::g_device_scalars.inv_delta0) -
                   DUSTAGG_JKR_CONSTANT(kYBreak, ::dustagg::jkr::g_device_scalars.y_break);
  return 0.5 * (Y + std::abs(Y));
}
// x = x_b + t g(s) on one piece of the table (Estrin's scheme: short dependency chains).
[[gnu::always_inline]] DUSTAGG_HD inline double sqrt_alpha_from_piece(double t, double s, double c0, double c1, double c2, double c3,
                                                           double c4, double c5, double c6, double c7) {
  const double s2 = s * s, s4 = s2 * s2;
  const double g = ((c0 + s * c1) + s2 * (c2 + s * c3)) + s4 * ((c4 + s * c5) + s2 * (c6 + s * c7));
  return DUSTAGG_JKR_CONSTANT(kXBreak, ::dustagg::jkr::g_device_scalars.x_break) + t * g;
}
}  // namespace detail

// x = sqrt(alpha) as a function of delta (delta_c units) on the physical branch: the form the
// contact kernel uses (F_n = 4 x^3 (x^3 - 1) needs no further root). Values below the break point
// are clamped to it, like the closed form.
DUSTAGG_HD inline double sqrt_alpha_of_delta(double delta) {
  using detail::InverseTable;
  const double t = std::sqrt(detail::overlap_excess(delta));
  if (!(t < InverseTable::kTMax)) [[unlikely]] return std::sqrt(alpha_of_delta_closed(delta));  // y > 63
  const double pos = t * InverseTable::kInvWidth;
  const int k = static_cast<int>(pos);
  const double* c = DUSTAGG_JKR_CONSTANT(detail::kInverse, ::dustagg::jkr::g_device_inverse).c[k];
  return detail::sqrt_alpha_from_piece(t, 2 * (pos - k) - 1, c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7]);
}

// alpha = a/a0 from delta (delta_c units); the fast inversion above.
DUSTAGG_HD inline double alpha_of_delta(double delta) {
  const double x = sqrt_alpha_of_delta(delta);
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
DUSTAGG_HD inline double delta_of_alpha(double alpha) {
  return DUSTAGG_JKR_CONSTANT(kCbrt6, ::dustagg::jkr::g_device_scalars.cbrt6) * (2 * alpha * alpha - 4.0 / 3.0 * std::sqrt(alpha));
}

// Normal force F_n/F_c = 4 (alpha^3 - alpha^(3/2)); positive is repulsive.
DUSTAGG_HD inline double force_of_alpha(double alpha) { return 4 * (alpha * alpha * alpha - alpha * std::sqrt(alpha)); }
// The same from x = sqrt(alpha): 4 x^3 (x^3 - 1), no root needed.
DUSTAGG_HD inline double force_of_sqrt_alpha(double x) {
  const double x3 = x * x * x;
  return 4 * x3 * (x3 - 1);
}
DUSTAGG_HD inline double force(double delta) { return force_of_sqrt_alpha(sqrt_alpha_of_delta(delta)); }

// Wada et al. (2007) eq. 6 form, zero at alpha = 0.
DUSTAGG_HD inline double energy_wada_of_alpha(double alpha) {
  const double a2 = alpha * alpha;
  return 4 * DUSTAGG_JKR_CONSTANT(kCbrt6, ::dustagg::jkr::g_device_scalars.cbrt6) *
         (0.8 * a2 * a2 * alpha - 4.0 / 3.0 * a2 * alpha * std::sqrt(alpha) + a2 / 3.0);
}

// Normal elastic energy in the paper's convention, U_n(delta = 0) = 0 (docs/physics.md 2.3).
DUSTAGG_HD inline double energy_of_alpha(double alpha) {
  return energy_wada_of_alpha(alpha) - DUSTAGG_JKR_CONSTANT(kUWAtTouch, ::dustagg::jkr::g_device_scalars.uw_at_touch);
}
DUSTAGG_HD inline double energy(double delta) { return energy_of_alpha(alpha_of_delta(delta)); }

}  // namespace dustagg::jkr
