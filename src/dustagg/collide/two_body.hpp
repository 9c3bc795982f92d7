#pragma once
// Places two aggregates for a head-on (or offset) collision along x (docs/physics.md 7): body 1 at
// x < 0 moving +v/2, body 2 at x > 0 moving -v/2, surfaces g0 apart along the approach line.
#include "dustagg/engine/aggregate.hpp"

namespace dustagg {

struct TwoBodyOptions {
  double v_rel = 1.0;            // code units
  double gap = 118.73;           // minimum surface gap along x, code units (A7: 1 r1)
  double impact_parameter = 0;   // offset of body 2 along y, code units
};

// Both bodies must already be rotated as wished. Labels bodies 1 and 2; returns the union.
Aggregate place_two_bodies(Aggregate a, Aggregate b, const TwoBodyOptions& opt, double r1);

}  // namespace dustagg
