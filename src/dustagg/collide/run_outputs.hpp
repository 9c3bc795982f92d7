#pragma once
// The files of a collision run made from its state (collide/run_state.hpp): timeseries.csv, the
// per-monomer dissipation maps (monomer_dissipation.csv and the phase arrays of final.vtp), and
// summary.json's early_end block. Written atomically (io/atomic_file).
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "dustagg/collide/collision_run.hpp"
#include "dustagg/collide/outcome.hpp"
#include "dustagg/collide/run_state.hpp"
#include "dustagg/engine/particles.hpp"
#include "dustagg/io/vtk.hpp"
#include "dustagg/physics/material.hpp"

namespace dustagg {

// a - b per monomer (b may be shorter: the missing rows count as zero).
std::vector<ChannelEnergy> difference(const std::vector<ChannelEnergy>& a, const std::vector<ChannelEnergy>& b);

// Per-monomer arrays of a phase map: the three friction channels and the dominant one (1 slide,
// 2 roll, 3 twist; 0 where nothing was dissipated).
void add_phase_arrays(std::vector<ScalarArray>& out, const std::string& phase, const std::vector<ChannelEnergy>& d,
                      double unit);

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
