#pragma once
// A collision's checkpoint: the engine state (io/checkpoint_file.hpp) with the run's own fields
// and arrays, and the collision checkpoints of dustagg before named fields (d9820ef or earlier,
// io/legacy_checkpoint.hpp), which continue the same run.
#include <string>

#include <nlohmann/json.hpp>

#include "dustagg/collide/run_state.hpp"
#include "dustagg/engine/stepper.hpp"
#include "dustagg/engine/system.hpp"

namespace dustagg {

// Writes PATH atomically (the previous checkpoint kept as PATH.prev).
void write_run_checkpoint(const std::string& path, const nlohmann::json& identity, const RunState& st, const Stepper& sys);

// The checkpoint at PATH of the run with this identity into st and sys: false when there is none
// to use (a damaged one is stepped over with a warning); another run's is an InputError.
bool read_run_checkpoint(const std::string& path, const nlohmann::json& identity, RunState& st, System& sys);

}  // namespace dustagg
