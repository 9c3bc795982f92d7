#pragma once
// Runs relax_aggregate with a progress line; shared by cpe, sphere and relax.
#include <string>

#include <nlohmann/json.hpp>

#include "dustagg/cli/prepare_common.hpp"

namespace dustagg::cli {

// Checkpoints of a relaxation (sphere, relax): on SIGINT/SIGTERM and every `every_s` wall
// seconds to `path`; the same command run again (same identity) resumes from it bit for bit.
struct RelaxCheckpointing {
  std::string path;
  nlohmann::json identity;
  double every_s = 1800;
  bool force = false;  // discard a checkpoint there (of this or another run)
};

// Without checkpointing (nullptr) a stop signal ends the process as usual. Interrupted runs exit
// with kInterruptedExit after the checkpoint is written.
RelaxReport run_relaxation(Aggregate& agg, const MaterialConstants& c, const RelaxOptions& opt, const std::string& name,
                           const RelaxCheckpointing* checkpointing = nullptr);

}  // namespace dustagg::cli
