// The collide stage: read the two bodies, refuse what cannot be collided, run run_collision.
#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

#include "dustagg/io/checkpoint_file.hpp"
#include "dustagg/io/input_error.hpp"
#include "dustagg/io/team_record.hpp"
#include "dustagg/tasks/console.hpp"
#include "dustagg/tasks/run_stage.hpp"

namespace fs = std::filesystem;

namespace dustagg {

namespace {
// The timing breakdown of the run (summary.json's timing_s), on stderr beside the progress line.
void print_timing_breakdown(const std::string& summary_path) {
  std::ifstream in(summary_path);
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.contains("timing_s")) return;
  const auto& t = j["timing_s"];
  StepTimers tm;
  tm.neighbor = t.value("neighbor", 0.0);
  tm.contacts = t.value("contacts", 0.0);
  tm.integration = t.value("integration", 0.0);
  tm.analysis = t.value("analysis", 0.0);
  tm.output = t.value("output", 0.0);
  tm.serial = t.value("serial", 0.0);
  if (j.contains("team")) tm.team = team_from_json(j["team"]);
  if (tm.total() > 0) fmt::print(stderr, "{}\n", timing_breakdown(tm));
}
}  // namespace

RunStatus run_collide(const CollideRequest& req, const std::atomic<bool>& stop, const StepperFactory& backend) {
  CollisionInputs in;
  in.path_a = req.a;
  in.path_b = req.b.empty() ? req.a : req.b;
  in.a = read_aggregate_file(in.path_a);
  in.b = req.b.empty() ? in.a : read_aggregate_file(in.path_b);
  if (in.a.agg.box.periodic || in.b.agg.box.periodic)
    throw InputError(in.a.agg.box.periodic ? in.path_a : in.path_b, "is a periodic cell; cut a sphere first (dustagg sphere)");
  if (in.a.agg.size() == 0 || in.b.agg.size() == 0) throw InputError(in.path_a, "holds no monomers");
  if (fs::exists(req.output) && !fs::is_directory(req.output)) throw InputError(req.output, "exists and is not a directory");
  const fs::path summary = fs::path(req.output) / "summary.json";
  if (fs::exists(summary)) {
    if (!req.force) throw InputError(req.output, "holds a finished run (summary.json); use --force to overwrite or pick another directory");
    fs::remove(summary);
  }
  if (req.force) remove_checkpoint((fs::path(req.output) / "checkpoint.bin").string());
  const RunStatus st = run_collision_on_console(req.cfg, in, req.output, stop, backend);
  if (st == RunStatus::Interrupted) return st;
  print_timing_breakdown(summary.string());
  fmt::print("{}\n", summary.string());
  return st;
}

}  // namespace dustagg
