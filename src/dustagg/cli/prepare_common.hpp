#pragma once
// Pieces shared by the preparation subcommands (bcca, cpe, compress, sphere, relax, info, export):
// relaxation options, a throttled progress line on stderr, and the aggregate summary as JSON.
#include <CLI/CLI.hpp>
#include <chrono>
#include <string>

#include <nlohmann/json.hpp>

#include "dustagg/prepare/aggregate_stats.hpp"
#include "dustagg/prepare/relax.hpp"
#include "dustagg/io/aggregate_file.hpp"
#include "dustagg/io/progress_line.hpp"
#include "dustagg/tasks/relax_run.hpp"
#include "dustagg/tasks/requests.hpp"

namespace dustagg::cli {

// --relax-* options of docs/physics.md 6.6 (A19) and --relax-fast for tests.
struct RelaxArgs {
  RelaxChoice choice;
  void add_to(CLI::App& cmd);
  RelaxOptions resolve() const { return choice.resolve(); }
};

// The progress line (ProgressLine, format_duration) is dustagg/io/progress_line.hpp, shared with collide.

// The `info` summary: sizes in r1 and metres, filling factor, coordination histogram.
nlohmann::json stats_json(const AggregateStats& s, const MaterialConstants& c);

// Reads an aggregate file (InputError on any problem) and returns it.
AggregateFile read_input(const std::string& path);

}  // namespace dustagg::cli
