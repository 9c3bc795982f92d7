#pragma once
// What `dustagg info` reports about an aggregate or a periodic cell: size, radius, filling factor,
// radius of gyration, contacts, coordination and components. Code units unless a name says so.
#include <cstddef>
#include <vector>

#include "dustagg/engine/aggregate.hpp"

namespace dustagg {

struct AggregateStats {
  std::size_t monomers = 0, contacts = 0, components = 0, largest_component = 0;
  bool periodic = false;
  double cell_side = 0;  // periodic cells: L
  // Open aggregates (all about the centre of mass):
  double radius_outer = 0;     // max |x_i - x_cm| + r1
  double radius_gyration = 0;  // of the monomer centres
  double radius_characteristic = 0;  // sqrt(5/3) R_g: the radius of a homogeneous sphere with this R_g
  // Filling factor: cells N (4 pi/3) r1^3 / L^3 (docs/physics.md 6.4); open aggregates N (r1/R_c)^3 with
  // R_c the characteristic radius (Mukai et al. 1992; Kataoka et al. 2013), which for a cut sphere
  // equals its cut radius. The outer-radius variant N (r1/R_outer)^3 is reported beside it.
  double filling_factor = 0;
  double filling_factor_outer = 0;
  double mean_coordination = 0;                // 2 N_c / N
  std::vector<std::size_t> coordination_histogram;  // [z] = number of monomers with z contacts
};

AggregateStats compute_stats(const Aggregate& agg, double r1);

// Filling factor of a periodic cell of side L holding n monomers of radius r1.
double cell_filling_factor(std::size_t n, double L, double r1);
// The side L of the cell with filling factor phi.
double cell_side_for(std::size_t n, double phi, double r1);

}  // namespace dustagg
