#pragma once
// Where the time of a run went (STYLE 12): accumulated wall seconds per part of the step.
#include <chrono>

namespace dustagg {

// How the steps' team was sized on shared cores (engine/team_governor.hpp).
struct TeamStats {
  double reduced_s = 0;    // wall seconds stepped on fewer threads than the full team
  long trials = 0;         // windows on a smaller team, started by run-queue waits
  long reductions = 0;     // trials that stepped faster than the full team, which were kept
  long probes = 0;         // windows on the full team again, from a reduced one
  double last_wait = 0;    // run-queue wait (fraction of wall time) of the last window's worst thread
  int largest_team = 0;    // the most threads a step used (above the budget when `study run` lent idle cores)
  int last_team = 0;       // the threads of the last step (not recorded in outputs)
};

struct StepTimers {
  double neighbor = 0, contacts = 0, integration = 0, analysis = 0, output = 0;
  // Of neighbor + contacts + integration: the time the step spent on one thread while a team
  // would wait (event handling, balance, merges, the neighbour list's binning): the Amdahl
  // fraction of the step, reported by the bench (not part of total()).
  double serial = 0;
  TeamStats team;
  double total() const { return neighbor + contacts + integration + analysis + output; }
};

class ScopedTimer {
 public:
  explicit ScopedTimer(double& sink) : sink_(sink), t0_(std::chrono::steady_clock::now()) {}
  ~ScopedTimer() { sink_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count(); }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

 private:
  double& sink_;
  std::chrono::steady_clock::time_point t0_;
};

}  // namespace dustagg
