#pragma once
// Runs relax_aggregate with a progress line; shared by cpe, sphere and relax.
#include "dustagg/cli/prepare_common.hpp"

namespace dustagg::cli {

RelaxReport run_relaxation(Aggregate& agg, const MaterialConstants& c, const RelaxOptions& opt, const std::string& name);

}  // namespace dustagg::cli
