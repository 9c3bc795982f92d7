#pragma once
// "Connect identical compressed BCCAs and cut out a sphere" (docs/physics.md 6.5, A20, A26): tile the
// periodic cell, keep the copies whose centres lie within R of a random centre, carry every
// contact (pointers, twist angle, previous normal) to the matching pair of copies, keep the
// largest component, and zero the velocities. Relaxation (6.6) is a separate step (relax.hpp).
#include <cstdint>

#include "dustagg/engine/aggregate.hpp"

namespace dustagg {

// The largest cut radius allowed, in cell sides. A sphere spanning more than ~6 cells is mostly
// the cell's periodic pattern repeated; the study needs at most R = 120 r1 from L = 55.6 r1 (2.2).
inline constexpr double kMaxRadiusInCells = 3.0;

struct SphereCutOptions {
  double radius_r1 = 20;
  uint64_t seed = 1;                      // draws the centre uniformly in the cell
  double max_radius_cells = kMaxRadiusInCells;
  bool center_given = false;              // use `center` (cell coordinates) instead of drawing one
  Vec3 center;
};

struct SphereCutResult {
  Aggregate agg;                    // centred on the cut centre; open box; at rest
  Vec3 center;                      // the cut centre in cell coordinates
  std::size_t copies_in_sphere = 0; // monomer copies within R before keeping the largest component
  std::size_t images_per_axis = 0;  // 2 k_max + 1 cells tiled along each axis
};

// Throws std::invalid_argument when the cell is not periodic or R is out of range.
SphereCutResult cut_sphere(const Aggregate& cell, const SphereCutOptions& opt, double r1);

}  // namespace dustagg
