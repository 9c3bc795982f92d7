#pragma once
// One registration function per subcommand; main.cpp only dispatches.
#include <CLI/CLI.hpp>

namespace dustagg::cli {

void add_material_command(CLI::App& app);
void add_pair_command(CLI::App& app);
void add_bench_command(CLI::App& app);

}  // namespace dustagg::cli
