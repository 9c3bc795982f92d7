#pragma once
// The files of a collision run made from its state (collide/run_state.hpp): timeseries.csv, the
// per-monomer dissipation maps (monomer_dissipation.csv and the phase arrays of final.vtp), the
// snapshots' content, and summary.json's early_end block. Written atomically (io/atomic_file).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "dustagg/collide/collision_run.hpp"
#include "dustagg/collide/outcome.hpp"
#include "dustagg/collide/run_state.hpp"
#include "dustagg/engine/particles.hpp"
#include "dustagg/io/view_frame.hpp"
#include "dustagg/io/vtk.hpp"
#include "dustagg/physics/material.hpp"

namespace dustagg {

// a - b per monomer (b may be shorter: the missing rows count as zero).
std::vector<ChannelEnergy> difference(const std::vector<ChannelEnergy>& a, const std::vector<ChannelEnergy>& b);

// Per-monomer arrays of a phase map: the three friction channels and the dominant one (1 slide,
// 2 roll, 3 twist; 0 where nothing was dissipated).
void add_phase_arrays(std::vector<ScalarArray>& out, const std::string& phase, const std::vector<ChannelEnergy>& d,
                      double unit);

// Per-monomer arrays of the dissipation so far (monomer_dissipation): dis_<channel>_J for the
// normal, sliding, rolling and twisting channels, and dis_total_J (all channels).
void add_dissipation_arrays(std::vector<ScalarArray>& out, const std::vector<ChannelEnergy>& d, double unit);

// One snapshot of the run (docs/howto-paraview.md): the view of `state` (io/view_frame.hpp) at
// time t_s after `step` steps, with each monomer's dissipation so far (`dissipated`, code units)
// and `extra`; the contacts not among `initial` are new (null: none is marked).
void write_snapshot(const std::string& path, const Aggregate& state, double t_s, int64_t step,
                    const std::vector<ChannelEnergy>& dissipated, const MaterialConstants& mc, const ContactPairs* initial,
                    const std::vector<ScalarArray>& extra = {});

// The run's contacts at its start: those of `start` for a new run; for a resumed one, those of its
// initial snapshot in DIR (nullopt where that cannot be read: then no contact is marked new).
std::optional<ContactPairs> initial_contacts(const std::string& dir, bool resumed, const Aggregate& start);

void write_timeseries(const std::string& path, const RunState& st, const MaterialConstants& c);

// monomer_dissipation.csv: each monomer's initial position and its dissipation per channel in the
// compression and the stretching phase (docs/physics.md 8.6).
void write_monomer_dissipation(const std::string& path, const RunState& st, const Particles& p,
                               const std::vector<ChannelEnergy>& final_dis, const MaterialConstants& mc);

// summary.json's early_end block: the rule that stopped the run (on) or would have (shadow), where
// and with what outcome; in shadow mode also the outcome at t_end and each rule's own firing.
nlohmann::json early_end_json(EarlyEnd mode, const RunState& st, const Outcome& at_end, int64_t steps, std::size_t n,
                              double t_c_s);

}  // namespace dustagg
