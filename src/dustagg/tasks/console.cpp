#include "dustagg/tasks/console.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "dustagg/engine/thread_budget.hpp"
#include "dustagg/io/checkpoint_file.hpp"

namespace dustagg {

namespace {
std::string interrupted_note(const std::string& where) {
  return fmt::format("interrupted at {}: checkpoint written; rerun the same command to resume", where);
}
}  // namespace

void report_interrupted(const std::string& where) { fmt::print(stderr, "\n{}\n", interrupted_note(where)); }

void show_collision_progress(CollisionCallbacks& cb, ProgressLine& line) {
  cb.resumed = [](const std::string& checkpoint, const CollisionProgress& p) {
    fmt::print(stderr, "{}\n", resuming_message("the collision", checkpoint, fmt::format("t = {:.4g} us (step {})", p.t_s * 1e6, p.step)));
  };
  cb.progress = [&line](const CollisionProgress& p) {
    const double rate = static_cast<double>(p.steps_this_call) / std::max(1e-9, p.wall_this_call_s);
    line.update(fmt::format("t = {:.4g} / {:.4g} us ({:.1f}%), {:.0f} steps/s, ETA {}", p.t_s * 1e6, p.t_end_s * 1e6,
                            100.0 * p.step / p.n_steps, rate, format_duration((p.n_steps - p.step) / rate)));
  };
  cb.checkpoint = [&line](const Stepper& sys, bool stopping) {
    if (!stopping) return;
    line.finish();
    fmt::print(stderr, "{}\n", interrupted_note(fmt::format("step {}", sys.step_count())));
  };
}

RunStatus run_collision_on_console(const CollisionConfig& cfg, const CollisionInputs& in, const std::string& dir,
                                   const std::atomic<bool>& stop, const StepperFactory& backend) {
  CollisionCallbacks cb;
  cb.stop = [&stop] { return stop.load(); };
  cb.backend = backend;
  ProgressLine line("collide");
  if (cfg.progress) show_collision_progress(cb, line);
  const RunStatus st = run_collision(cfg, in, dir, cb);
  line.finish();
  return st;
}

std::string timing_breakdown(const StepTimers& t) {
  const double total = t.total();
  auto part = [&](double v) { return fmt::format("{:.3g} s ({:.0f}%)", v, total > 0 ? 100 * v / total : 0.0); };
  const ThreadBudget& b = current_thread_budget();
  std::string team = team_policy_description();
  if (t.team.reductions > 0)
    team += fmt::format(": fewer threads for {:.3g} s on shared cores ({} time(s))", t.team.reduced_s, t.team.reductions);
  if (t.team.largest_team > b.threads)
    team += fmt::format("; up to {} threads, lent by the study runner from idle cores", t.team.largest_team);
  // The serial part is inside the three step phases: its share of them is the Amdahl fraction a
  // larger team of this run would be bound by (docs/performance.md, "Many cores").
  const double step = t.neighbor + t.contacts + t.integration;
  return fmt::format("time: neighbour {}, contacts {}, integration {}, analysis {}, output {}; serial part of the step {:.3g} s "
                     "({:.2f}%); {} thread(s) ({}), wait {}, team {}",
                     part(t.neighbor), part(t.contacts), part(t.integration), part(t.analysis), part(t.output), t.serial,
                     step > 0 ? 100 * t.serial / step : 0.0, b.threads, b.reason, wait_policy_description(), team);
}

}  // namespace dustagg
