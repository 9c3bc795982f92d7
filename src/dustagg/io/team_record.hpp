#pragma once
// The record of how a run's team was sized on shared cores (TeamStats), as every output that
// carries timings writes and reads it.
#include <nlohmann/json.hpp>

#include "dustagg/engine/timers.hpp"

namespace dustagg {

nlohmann::json team_json(const TeamStats& t);
// Missing keys (outputs from before the record) read as zero.
TeamStats team_from_json(const nlohmann::json& j);

}  // namespace dustagg
