// `dustagg report DIR`: the study's figures (matplotlib) and an index.html with its tables.
#include <fmt/core.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>

#include "dustagg/cli/commands.hpp"
#include "dustagg/cli/python_run.hpp"
#include "dustagg/io/input_error.hpp"
#include "dustagg/study/collect.hpp"
#include "dustagg/study/runner.hpp"

namespace fs = std::filesystem;

namespace dustagg::cli {

namespace {
int run_shell(const std::string& cmd) {
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : 1;
}

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
}  // namespace

void add_report_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("report", "figures and index.html for a study directory");
  auto dir = std::make_shared<std::string>();
  cmd->add_option("DIR", *dir, "study directory")->required();
  cmd->callback([dir] {
    const fs::path d(*dir);
    if (!fs::is_directory(d)) throw InputError(*dir, fs::exists(d) ? "is not a directory" : "no such directory");
    if (!fs::exists(d / "study.toml")) throw InputError(*dir, "is not a study directory (no study.toml)");
    const StudySpec spec = read_study_file((d / "study.toml").string());
    const CollectReport rep = collect_study(spec, *dir);
    fs::create_directories(d / "report");
    // The disk application with the study's own m_v1, when it found any.
    const fs::path disk_json = d / "report" / "disk.json";
    fs::remove(disk_json);
    // Without any, with the lower bounds that the all-sticking grid puts on m_v1 (the figure and
    // the page say that the curves and sizes are then lower bounds).
    const bool fitted = rep.results.contains("m_v1_g") && !rep.results["m_v1_g"].empty();
    const bool bounded = rep.results.contains("m_v1_lower_g") && !rep.results["m_v1_lower_g"].empty();
    if (fitted || bounded) {
      std::string c = quote(self_executable()) + " disk";
      if (fitted) {
        c += " --results " + quote((d / "results.json").string());
      } else {
        for (const auto& [phi, m] : rep.results["m_v1_lower_g"].items()) c += fmt::format(" --m-v1 {}={:.17g}", phi, m.get<double>());
      }
      c += " --json";
      if (!spec.disk_file.empty()) c += " --disk " + quote(spec.disk_file);
      c += " > " + quote(disk_json.string() + ".tmp") + " && mv " + quote(disk_json.string() + ".tmp") + " " + quote(disk_json.string());
      if (run_shell(c) != 0) fmt::print(stderr, "dustagg: warning: the disk application failed; its figure will say so\n");
    }
    const int rc = run_python({(fs::path(python_dir()) / "report.py").string(), *dir});
    if (rc != 0) throw InputError("report.py", fmt::format("failed (exit {}); is python3-matplotlib installed?", rc));
  });
}

}  // namespace dustagg::cli
