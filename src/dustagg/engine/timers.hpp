#pragma once
// Where the time of a run went (STYLE 12): accumulated wall seconds per part of the step.
#include <chrono>

namespace dustagg {

struct StepTimers {
  double neighbor = 0, contacts = 0, integration = 0, analysis = 0, output = 0;
  // Of neighbor + contacts + integration: the time the step spent on one thread while a team
  // would wait (event handling, balance, merges, the neighbour list's binning): the Amdahl
  // fraction of the step, reported by the bench (not part of total()).
  double serial = 0;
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
