#pragma once
// Runs relax_aggregate with a progress line and optional checkpoints; shared by the sphere stage
// and the cpe and relax commands.
#include <atomic>
#include <string>

#include <nlohmann/json.hpp>

#include "dustagg/prepare/relax.hpp"

namespace dustagg {

// Checkpoints of a relaxation (sphere, relax): when `stop` is set (SIGINT/SIGTERM) and every
// `every_s` wall seconds to `path`; the same command run again (same identity) resumes from it
// bit for bit.
struct RelaxCheckpointing {
  std::string path;
  nlohmann::json identity;
  const std::atomic<bool>* stop = nullptr;
  double every_s = 1800;
  bool force = false;  // discard a checkpoint there (of this or another run)
};

// Without checkpointing (nullptr) nothing stops the relaxation early. Interrupted (the report's
// `interrupted`), the checkpoint is written and the note printed; the caller ends the process.
RelaxReport run_relaxation(Aggregate& agg, const MaterialConstants& c, const RelaxOptions& opt, const std::string& name,
                           const RelaxCheckpointing* checkpointing = nullptr, const StepperFactory& backend = {});

nlohmann::json relax_options_json(const RelaxOptions& o);
nlohmann::json relax_report_json(const RelaxReport& r);

}  // namespace dustagg
