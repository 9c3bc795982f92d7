#pragma once
// Ballistic cluster-cluster aggregation by hierarchical doubling (docs/physics.md 5.1, A6): two
// copies of A_k, each turned by an independent uniform random rotation, meet along an isotropic
// direction with an impact parameter uniform over the disc of radius R_A + R_B; they stick where
// they first touch (5.2) without restructuring. Pure geometry: no dynamics, no damping (4).
#include <cstdint>
#include <vector>

#include "dustagg/engine/aggregate.hpp"

namespace dustagg {

struct BccaOptions {
  std::size_t monomers = 16384;  // a power of two (the study: 2^14)
  uint64_t seed = 1;
};

struct BccaResult {
  Aggregate agg;                     // centred on its centre of mass, bonds as contacts at d = 2 r1
  std::vector<std::size_t> level_n;  // N = 2^k after each doubling, k = 0..K
  std::vector<double> level_rg;      // radius of gyration of the monomer centres at that level
  std::size_t misses = 0;            // redrawn approaches (no contact along the drawn line)
};

bool is_power_of_two(std::size_t n);
// Throws std::invalid_argument unless N is a power of two >= 1.
BccaResult build_bcca(const BccaOptions& opt, double r1);

// Least-squares slope of log N against log R_g over the levels with N >= n_min: the fractal
// dimension D_f of R_g ~ N^(1/D_f) (oracle 15 of docs/physics.md Section 10).
double fractal_dimension(const std::vector<std::size_t>& level_n, const std::vector<double>& level_rg,
                         std::size_t n_min = 16);

}  // namespace dustagg
