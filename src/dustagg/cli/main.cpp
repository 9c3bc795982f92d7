// dustagg: collisions of dust aggregates (JKR + Dominik & Tielens / Wada et al. 2007 contact model).
#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <csignal>
#include <exception>
#include <new>
#include <string>

#include "dustagg/cli/commands.hpp"
#include "dustagg/engine/thread_budget.hpp"
#include "dustagg/io/manifest.hpp"
#include "dustagg/version.hpp"

namespace {

// Every failure ends the same way (README, docs/reliability.md): one line on stderr,
// `dustagg: error: <what>: <why>`, and exit status 2. Help and --version exit 0 as CLI11 prints them.
constexpr int kBadInput = 2;

int fail(const std::string& what) {
  std::string line = what;
  for (char& ch : line)
    if (ch == '\n' || ch == '\r') ch = ' ';
  fmt::print(stderr, "dustagg: error: {}\n", line);
  return kBadInput;
}

}  // namespace

int main(int argc, char** argv) {
  dustagg::ensure_wait_policy(argv);  // may re-execute the program once (engine/thread_budget.hpp)
  // A file-size limit (ulimit -f) then fails the write, which the writers report (exit 2, the
  // earlier file intact), instead of killing the process with SIGXFSZ.
  std::signal(SIGXFSZ, SIG_IGN);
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
  dustagg::cli::add_help_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    return fail("command line: " + std::string(e.what()) + " (see dustagg --help)");
  } catch (const std::bad_alloc&) {
    return fail("out of memory");
  } catch (const std::exception& e) {
    return fail(e.what());
  } catch (...) {
    return fail("internal error (unknown exception)");
  }
  return 0;
}
