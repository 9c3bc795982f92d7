#pragma once
// Closest-packing-and-particle-extraction spheres (Arakawa et al. 2023; docs/physics.md 5.3): an fcc
// lattice at the equilibrium contact distance, cut to a sphere, thinned at random to the target
// filling factor, largest component kept. Not relaxed here (see relax.hpp).
#include <cstdint>

#include "dustagg/engine/aggregate.hpp"
#include "dustagg/physics/material.hpp"

namespace dustagg {

struct CpeOptions {
  double radius_r1 = 10;  // sphere radius in monomer radii
  double phi = 0.4;       // target filling factor, in (0, 0.74)
  uint64_t seed = 1;
};

Aggregate build_cpe(const CpeOptions& opt, const MaterialConstants& mc);

}  // namespace dustagg
