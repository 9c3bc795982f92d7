#pragma once
// The two-monomer experiment (docs/physics.md 10 item 7): two monomers approach at a given relative
// speed, optionally off-centre; did they stick, and how fast do they leave?
#include "dustagg/engine/system.hpp"
#include "dustagg/physics/material.hpp"

namespace dustagg {

struct PairOptions {
  double v_in = 1.0;            // relative approach speed, code units (delta_c / t_c)
  double impact_parameter = 0;  // offset perpendicular to the approach, in monomer radii (< 2)
  double dt = 0.001;            // t_c
  double gap = 0.5;             // initial surface gap, delta_c
  double stick_time = 200;      // still in contact this long after first contact: stuck (t_c)
  bool friction = true;
};

struct PairResult {
  bool stuck = false;
  double v_out = 0;           // relative speed after separation (code units), 0 if stuck
  double contact_time = 0;    // t_c from first contact to separation (or to the stop)
  int64_t steps = 0;
  EnergyBooks initial, final;
  double energy_error_rel = 0;  // |E_tot(end) - E_tot(0)| / K_in
};

PairResult run_pair_collision(const PairOptions& opt, const ContactParams& params);

}  // namespace dustagg
