#pragma once
// Twisting spring (Dominik & Tielens 1997; Wada et al. 2007), docs/physics.md 2.7, limited in both
// directions (A22: |phi|, not DustSimulation's one-sided test).
#include <cmath>

#include "dustagg/physics/vec3.hpp"

namespace dustagg::twisting {

DUSTAGG_HD inline double energy(double k_t, double phi) { return 0.5 * k_t * phi * phi; }

// Second-order update: trapezoid of (w1 - w2).n_c at t_n and at the predicted t_{n+1}.
DUSTAGG_HD inline double advance(double phi, double dt, const Vec3& dw_old, const Vec3& nc_old, const Vec3& dw_pred,
                      const Vec3& nc_new) {
  return phi + 0.5 * dt * (dot(dw_old, nc_old) + dot(dw_pred, nc_new));
}

// Clamps |phi| to phi_crit; returns the exact elastic energy released.
DUSTAGG_HD inline double clamp(double& phi, double k_t, double phi_crit) {
  if (std::abs(phi) <= phi_crit) return 0.0;
  const double released = 0.5 * k_t * (phi * phi - phi_crit * phi_crit);
  phi = std::copysign(phi_crit, phi);
  return released;
}

// Torque on 1; the torque on 2 is its negative.
DUSTAGG_HD inline Vec3 torque1(double k_t, double phi, const Vec3& nc) { return (-k_t * phi) * nc; }

}  // namespace dustagg::twisting
