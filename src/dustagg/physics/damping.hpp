#pragma once
// Artificial pairwise normal damping for relaxation (Tatsuuma et al. 2019 eq. 5 as recalled,
// docs/physics.md 4 and A3): F1 = -k_n (m1/t_c) [(v1 - v2).n_c] n_c. In code units c = k_n.
#include "dustagg/physics/vec3.hpp"

namespace dustagg::damping {

struct Result { Vec3 force1; double power; };  // power = dissipation rate c v_n^2

DUSTAGG_HD inline Result normal(double coefficient, const Vec3& v_rel, const Vec3& nc) {
  const double vn = dot(v_rel, nc);
  return {(-coefficient * vn) * nc, coefficient * vn * vn};
}

}  // namespace dustagg::damping
