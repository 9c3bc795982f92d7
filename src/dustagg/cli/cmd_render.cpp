// `dustagg render RUN_DIR|FILE.agg -o fig.png`: one picture of a collision run (snapshots,
// rendered spheres, where the energy went) or of an aggregate (coordination), drawn by the
// dustagg Python package (python/dustagg/render.py). The input is checked here, so that bad
// input gets the one-line error before Python starts and nothing is written.
#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <memory>

#include "dustagg/cli/commands.hpp"
#include "dustagg/cli/python_run.hpp"
#include "dustagg/io/aggregate_file.hpp"
#include "dustagg/io/input_error.hpp"

namespace fs = std::filesystem;

namespace dustagg::cli {

namespace {
void check_run_dir(const fs::path& dir) {
  const fs::path summary = dir / "summary.json";
  if (!fs::exists(summary)) throw InputError(dir.string(), "is not a finished collision run (no summary.json)");
  std::ifstream in(summary);
  if (nlohmann::json::parse(in, nullptr, false).is_discarded()) throw InputError(summary.string(), "is not valid JSON");
  for (const char* f : {"collision.pvd", "snapshots/initial.vtp", "snapshots/final.vtp"})
    if (!fs::exists(dir / f)) throw InputError(dir.string(), fmt::format("has no {} (not a complete collision run)", f));
}

void check_output(const std::string& out) {
  if (fs::path(out).extension() != ".png") throw InputError(out, "the picture is written as PNG: name it *.png");
  const fs::path parent = fs::absolute(out).parent_path();
  if (!fs::is_directory(parent)) throw InputError(out, "its directory does not exist");
  if (fs::is_directory(out)) throw InputError(out, "is a directory");
}
}  // namespace

void add_render_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("render", "a picture (PNG) of a collision run directory or an aggregate file");
  struct Args { std::string input, out; };
  auto a = std::make_shared<Args>();
  cmd->add_option("INPUT", a->input, "collision run directory (dustagg collide -o) or aggregate file (.agg)")->required();
  cmd->add_option("-o,--output", a->out, "PNG file to write")->required();
  cmd->callback([a] {
    if (!fs::exists(a->input)) throw InputError(a->input, "does not exist");
    if (fs::is_directory(a->input)) {
      check_run_dir(a->input);
    } else {
      (void)read_aggregate_file(a->input);  // throws InputError on anything that is not a valid .agg
    }
    check_output(a->out);
    const int rc = run_python({"-m", "dustagg.render", a->input, "-o", a->out});
    // render.py prints its own one-line error (exit 2); anything else is a failure of Python.
    if (rc == 2) std::exit(2);
    if (rc != 0) throw InputError("render", fmt::format("python3 -m dustagg.render failed (exit {}); are python3-matplotlib, python3-vtk9 and xvfb installed?", rc));
  });
}

}  // namespace dustagg::cli
