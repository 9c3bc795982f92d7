#pragma once
// Where a collision run stands beyond its engine state: the series so far, the phase tracker,
// the settle rules and where they fired, the snapshots written, the per-monomer books at the
// phase boundaries. What its checkpoint carries (collide/run_checkpoint) and its outputs are made
// from (collide/run_outputs). Code units.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dustagg/collide/phases.hpp"
#include "dustagg/collide/run_summary.hpp"
#include "dustagg/collide/settle_rules.hpp"
#include "dustagg/io/vtk.hpp"
#include "dustagg/physics/contact_law.hpp"
#include "dustagg/physics/vec3.hpp"

namespace dustagg {

// What a settle rule concluded where it fired: the outcome measured at that sample.
struct SettleRecord {
  double t = 0, f_gro = 0;
  int64_t step = 0;
  std::string outcome;
};

struct RunState {
  double t_end = 0, t_footnote = 0;
  int64_t n_steps = 0, sample_every = 1;
  double K_ini = 0, U0 = 0, E0 = 0;
  std::vector<SeriesRow> rows;
  PhaseTracker tracker;
  bool footnote_done = false;
  double f_gro_footnote = 0;
  int64_t n_largest_footnote = 0;
  SettleRules rules;
  // Where each rule fired, if it did: turned_back_joined, apart_receding, bound_joined.
  std::optional<SettleRecord> stick_at, bounce_at, bound_at;
  bool ended_early = false;
  std::vector<PvdEntry> snapshots;
  double wall_s = 0;
  std::vector<Vec3> x0;
  std::vector<ChannelEnergy> at_contact, at_mc, at_K;
};

}  // namespace dustagg
