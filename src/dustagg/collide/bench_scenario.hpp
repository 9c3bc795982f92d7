#pragma once
// The fixed benchmark collision of `dustagg bench`: two CPE spheres at a filling factor of ~0.4,
// the second randomly rotated, approaching head-on. Fixed seeds, so every run measures the same.
// monomers_per_body is per body: the collision has about twice as many.
#include "dustagg/engine/aggregate.hpp"
#include "dustagg/physics/material.hpp"

namespace dustagg {

struct BenchScenario {
  std::size_t monomers_per_body = 10000;
  double phi = 0.4;
  double v_rel_m_s = 10.0;
  double gap_r1 = 0.5;
  // Sort each body for locality (engine/aggregate.hpp) as `dustagg collide` does. Off only to measure
  // what the sort buys (`dustagg bench --no-sort`).
  bool spatial_sort = true;
};

Aggregate make_bench_collision(const BenchScenario& sc, const MaterialConstants& mc);

}  // namespace dustagg
