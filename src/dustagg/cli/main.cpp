// dustagg: collisions of dust aggregates (JKR + Dominik & Tielens / Wada et al. 2007 contact model).
#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <exception>

#include "dustagg/cli/commands.hpp"
#include "dustagg/io/manifest.hpp"
#include "dustagg/version.hpp"

int main(int argc, char** argv) {
  dustagg::set_command_line(argc, argv);
  CLI::App app{"dustagg: simulator of collisions between dust aggregates"};
  app.set_version_flag("--version", std::string(dustagg::kVersion) + " (" + dustagg::kGitRevision + ")");
  app.require_subcommand(1);
  dustagg::cli::add_material_command(app);
  dustagg::cli::add_pair_command(app);
  dustagg::cli::add_bench_command(app);
  dustagg::cli::add_bcca_command(app);
  dustagg::cli::add_cpe_command(app);
  dustagg::cli::add_compress_command(app);
  dustagg::cli::add_sphere_command(app);
  dustagg::cli::add_relax_command(app);
  dustagg::cli::add_info_command(app);
  dustagg::cli::add_export_command(app);
  dustagg::cli::add_collide_command(app);
  dustagg::cli::add_study_command(app);
  dustagg::cli::add_report_command(app);
  dustagg::cli::add_disk_command(app);
  dustagg::cli::add_render_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    fmt::print(stderr, "dustagg: error: {}\n", e.what());
    return 2;
  }
  return 0;
}
