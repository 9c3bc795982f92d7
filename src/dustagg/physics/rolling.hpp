#pragma once
// Rolling spring with the inelastic pointer correction (Dominik & Tielens 1995; Wada et al. 2007),
// docs/physics.md 2.6. xi is the full 3-D vector R (n1 + n2) (A23).
#include "dustagg/physics/sliding.hpp"

namespace dustagg::rolling {

DUSTAGG_HD inline Vec3 displacement(const Vec3& n1, const Vec3& n2, double R) { return R * (n1 + n2); }
DUSTAGG_HD inline double energy(double k_r, const Vec3& xi) { return 0.5 * k_r * norm2(xi); }

// Shifts both pointers by Delta / (2R) = Delta / r1 so that |xi| returns to xi_crit; leaves
// n1 - n2 (sliding) unchanged to first order. Call only when |xi| > xi_crit.
DUSTAGG_HD inline void correct(Vec3& n1, Vec3& n2, const Vec3& xi, double xi_norm, double xi_crit, double r1) {
  if (!(xi_norm > xi_crit)) return;  // see sliding::correct: no 0/0 direction at the threshold
  const Vec3 excess = (1.0 - xi_crit / xi_norm) * xi;
  const Vec3 dhat = excess / norm(excess);
  const double a1 = sliding::shift_factor(n1, dhat), a2 = sliding::shift_factor(n2, dhat);
  n1 = normalized(n1 - (a1 / r1) * excess);
  n2 = normalized(n2 - (a2 / r1) * excess);
}

// Torque on 1; the torque on 2 is its negative. M1 = -k_r R^2 n1 x n2.
DUSTAGG_HD inline Vec3 torque1(double k_r, double R, const Vec3& n1, const Vec3& n2) { return (-k_r * R * R) * cross(n1, n2); }

}  // namespace dustagg::rolling
