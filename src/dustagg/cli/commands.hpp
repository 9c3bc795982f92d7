#pragma once
// One registration function per subcommand; main.cpp only dispatches.
#include <CLI/CLI.hpp>

namespace dustagg::cli {

void add_material_command(CLI::App& app);
void add_pair_command(CLI::App& app);
void add_bench_command(CLI::App& app);
// Aggregate preparation (issue 3): cmd_bcca.cpp, cmd_cpe.cpp, cmd_compress.cpp, cmd_sphere.cpp,
// cmd_relax.cpp, cmd_info.cpp, cmd_export.cpp.
void add_bcca_command(CLI::App& app);
void add_cpe_command(CLI::App& app);
void add_compress_command(CLI::App& app);
void add_sphere_command(CLI::App& app);
void add_relax_command(CLI::App& app);
void add_info_command(CLI::App& app);
void add_export_command(CLI::App& app);
void add_collide_command(CLI::App& app);
void add_study_command(CLI::App& app);
void add_report_command(CLI::App& app);
void add_disk_command(CLI::App& app);
void add_render_command(CLI::App& app);  // cmd_render.cpp (issue 18)
void add_help_command(CLI::App& app);    // cmd_help.cpp: the reference pages of docs/reference/

}  // namespace dustagg::cli
