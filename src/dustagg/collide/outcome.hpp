#pragma once
// Outcome of a collision (docs/physics.md 8.1, A28): clusters by union-find over the current contacts,
// growth efficiency, and the mass distribution of all fragments.
#include <cstdint>
#include <string>
#include <vector>

#include "dustagg/engine/stepper.hpp"

namespace dustagg {

struct Outcome {
  std::size_t n_largest = 0, n_second = 0, n_clusters = 0;
  double f_gro = 0;
  std::string kind;  // "stick", "bounce" or "fragment" (see docs/collisions.md)
  std::vector<std::pair<std::size_t, std::size_t>> size_histogram;  // (cluster size, how many), ascending
};

Outcome measure_outcome(const Stepper& sys, std::size_t n_body1, std::size_t n_body2);

}  // namespace dustagg
