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
  return fmt::format("time: neighbour {}, contacts {}, integration {}, analysis {}, output {}; {} thread(s) ({}), wait {}, team {}",
                     part(t.neighbor), part(t.contacts), part(t.integration), part(t.analysis), part(t.output), b.threads,
                     b.reason, wait_policy_description(), team);
}

}  // namespace dustagg
