#pragma once
// Sliding spring with the inelastic pointer correction of Wada et al. (2007), docs/physics.md 2.5.
#include "dustagg/physics/vec3.hpp"

namespace dustagg::sliding {

// zeta = P w with w = r1 (n1 - n2): the sliding displacement in the contact plane.
DUSTAGG_HD inline Vec3 displacement(const Vec3& w, const Vec3& nc) { return w - dot(w, nc) * nc; }
DUSTAGG_HD inline Vec3 w_vector(const Vec3& n1, const Vec3& n2, double r1) { return r1 * (n1 - n2); }
DUSTAGG_HD inline double energy(double k_s, const Vec3& zeta) { return 0.5 * k_s * norm2(zeta); }

// Factor 1/(1 - (n.Dhat)^2) that compensates the shortening by renormalisation (Wada 2007 app.).
DUSTAGG_HD inline double shift_factor(const Vec3& n, const Vec3& dhat) {
  const double c = dot(n, dhat);
  return 1.0 / (1.0 - c * c);
}

// Moves the pointers so that |zeta| returns to zeta_crit; leaves n1 + n2 (rolling) unchanged to
// first order. Does nothing unless zeta_norm > zeta_crit: |zeta|^2 can exceed zeta_crit^2 by an ulp
// while sqrt rounds to zeta_crit (a contact just corrected, re-evaluated), and the excess would
// then be the zero vector, its direction 0/0.
DUSTAGG_HD inline void correct(Vec3& n1, Vec3& n2, const Vec3& zeta, double zeta_norm, double zeta_crit, double r1) {
  if (!(zeta_norm > zeta_crit)) return;
  const Vec3 excess = (1.0 - zeta_crit / zeta_norm) * zeta;
  const Vec3 dhat = excess / norm(excess);
  const double a1 = shift_factor(n1, dhat), a2 = shift_factor(n2, dhat);
  n1 = normalized(n1 - (a1 / (2 * r1)) * excess);
  n2 = normalized(n2 + (a2 / (2 * r1)) * excess);
}

// Force on 1 and torques on 1, 2: exact gradients of U_s = k_s |zeta|^2 / 2.
struct Load { Vec3 force1, torque1, torque2; };
DUSTAGG_HD inline Load load(double k_s, double r1, const Vec3& n1, const Vec3& n2, const Vec3& w, const Vec3& zeta,
                 const Vec3& nc, double d) {
  return {(k_s * dot(w, nc) / d) * zeta, (-k_s * r1) * cross(n1, zeta), (k_s * r1) * cross(n2, zeta)};
}

}  // namespace dustagg::sliding
