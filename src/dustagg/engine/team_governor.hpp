#pragma once
// The team that steps a run on cores another job may share. A team whose threads wait at every
// barrier for a partner the kernel has given to another job's thread loses most of its speed
// (docs/performance.md, "Shared cores"): there, fewer threads run faster. Between steps the
// governor measures how long the team's threads sat runnable but not running (Linux's per-thread
// schedstat) and shrinks the team when that is a sizable part of the wall time; it tries the full
// team again after a back-off that doubles while the cores stay shared. The engine's results do
// not depend on the team (any partition of the parts gives the same bits), so this moves only speed.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "dustagg/engine/timers.hpp"

namespace dustagg {

// One measurement window of a team: each thread's run-queue wait over the window's wall time.
struct TeamWindow {
  int team = 1;
  double wall_s = 0;
  std::vector<double> wait_s;  // per thread of the team
};

// Run-queue wait (fraction of the window) of a team's most delayed thread above which the cores
// count as shared: on an idle node a fraction of a percent; two jobs each with a thread per core
// give ~0.3-0.5. One such thread slows the whole team, which waits for it at every barrier.
inline constexpr double kSharedWaitFraction = 0.15;

// The decision, pure (tested on synthetic windows): the team for the next window after `w`, at
// least 1. When a thread waited more than kSharedWaitFraction, the team gives up as many threads
// as the waits add up to (rounded; at least one), leaving the cores the other job holds; it never
// grows here (growing is the governor's probe).
int team_after_window(const TeamWindow& w);

// Whether a team that stepped at `candidate` work per second should replace one that stepped at
// `incumbent`: by more than the margin, so that the noise of one window does not flip the team.
inline constexpr double kSwitchGain = 1.05;
inline bool runs_faster(double candidate, double incumbent) { return candidate > kSwitchGain * incumbent; }

// Run-queue waits say that the cores are shared, not that a smaller team would be faster: beside
// niced jobs the threads wait a little at every wake-up yet the full team keeps most of its speed.
// So the waits only start a trial: a window on the smaller team between two of the full team,
// kept if it stepped faster than both; kSharedWindows windows in a row must show the waits to start one. A
// reduced team tries the full team again (a probe) after a
// back-off, and a rejected trial delays the next one; both back-offs double while they fail.
// Each phase's first window is a warm-up and decides nothing.
class TeamGovernor {
 public:
  static constexpr double kWindowSeconds = 0.05;
  static constexpr double kCompareSeconds = 0.15;
  // Full-team windows in a row that must show the waits before a trial (after a serial stretch
  // the kernel may keep both threads on one CPU for up to ~0.2 s: see docs/performance.md).
  static constexpr int kSharedWindows = 3;
  static constexpr int kWindowSteps = 2;
  // The first probe of a reduced team after 2 s; a rejected trial is tried again sooner (the
  // other job's threads may not have settled into their share yet), both doubling up to 64 s.
  static constexpr double kFirstProbeSeconds = 2.0;
  static constexpr double kFirstTrialBackoffSeconds = 0.5;
  static constexpr double kMaxBackoffSeconds = 64.0;

  // Adaptive unless the user's OMP_DYNAMIC=false says otherwise (team_policy, thread_budget.hpp)
  // or this system offers no per-thread schedstat.
  TeamGovernor();
  // For tests: the team as a function of the step instead of measurements (clamped to [1, full]).
  void force(std::function<int(int64_t step, int full)> schedule) { schedule_ = std::move(schedule); }
  // The team for the step about to start, at most `full`; `work` measures the step before it
  // (particles + contacts: what a step's cost grows with), for comparing the teams' speeds. What
  // the governor did goes into `stats`. Between windows: one clock read.
  int team_for(int64_t step, int full, double work, TeamStats& stats);

 private:
  enum class Phase { full, trial, recheck, reduced, probe };
  bool open_window(double now);
  bool close_window(double now, TeamWindow& w);
  void switch_to(Phase phase, int team, double now);
  bool adaptive_ = false;
  bool trace_ = false;  // DUSTAGG_TEAM_TRACE=1: each window on stderr (diagnosis of a shared node)
  std::function<int(int64_t, int)> schedule_;
  Phase phase_ = Phase::full;
  // The first window after a start or a switch is not used: its threads are still being placed on
  // cores (after a serial stretch both may wake on one CPU, and the waits of those few
  // milliseconds would start a trial on an idle node).
  bool warming_ = true;
  int shared_windows_ = 0;  // consecutive full-team windows whose waits said the cores are shared
  int full_ = 0, team_ = 0, reduced_team_ = 1;
  double window_start_ = 0, window_work_ = 0, last_call_ = 0;
  int window_steps_ = 0;
  double full_rate_ = 0, reduced_rate_ = 0;  // work per second of each team's last window
  double probe_at_ = 0, probe_backoff_ = kFirstProbeSeconds;
  double trial_at_ = 0, trial_backoff_ = kFirstTrialBackoffSeconds;
  std::vector<uint64_t> wait0_ns_;
  std::vector<long> tid0_;
};

}  // namespace dustagg
