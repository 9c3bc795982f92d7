#include "dustagg/tasks/console.hpp"

#include <fmt/format.h>

#include "dustagg/engine/thread_budget.hpp"

namespace dustagg {

void report_interrupted(const std::string& where) {
  fmt::print(stderr, "\ninterrupted at {}: checkpoint written; rerun the same command to resume\n", where);
}

std::string timing_breakdown(const StepTimers& t) {
  const double total = t.total();
  auto part = [&](double v) { return fmt::format("{:.3g} s ({:.0f}%)", v, total > 0 ? 100 * v / total : 0.0); };
  const ThreadBudget& b = current_thread_budget();
  std::string team = team_policy_description();
  if (t.team.reductions > 0)
    team += fmt::format(": fewer threads for {:.3g} s on shared cores ({} time(s))", t.team.reduced_s, t.team.reductions);
  // The serial part is inside the three step phases: its share of them is the Amdahl fraction a
  // larger team of this run would be bound by (docs/performance.md, "Many cores").
  const double step = t.neighbor + t.contacts + t.integration;
  return fmt::format("time: neighbour {}, contacts {}, integration {}, analysis {}, output {}; serial part of the step {:.3g} s "
                     "({:.2f}%); {} thread(s) ({}), wait {}, team {}",
                     part(t.neighbor), part(t.contacts), part(t.integration), part(t.analysis), part(t.output), t.serial,
                     step > 0 ? 100 * t.serial / step : 0.0, b.threads, b.reason, wait_policy_description(), team);
}

}  // namespace dustagg
