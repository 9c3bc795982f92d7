#include "dustagg/engine/team_governor.hpp"

#include <fcntl.h>
#include <omp.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "dustagg/engine/thread_budget.hpp"

namespace dustagg {

namespace {

// The calling thread's total run-queue wait (ns) and its kernel thread id: the second field of
// /proc/thread-self/schedstat ("on-CPU ns, run-queue ns, time slices").
bool own_run_queue_wait(uint64_t& wait_ns, long& tid) {
  const int fd = ::open("/proc/thread-self/schedstat", O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  char buf[128];
  const ssize_t got = ::read(fd, buf, sizeof buf - 1);
  ::close(fd);
  if (got <= 0) return false;
  buf[got] = '\0';
  unsigned long long on_cpu = 0, waited = 0;
  if (std::sscanf(buf, "%llu %llu", &on_cpu, &waited) != 2) return false;
  wait_ns = waited;
  tid = static_cast<long>(::syscall(SYS_gettid));
  return true;
}

// Each team thread's wait and id, read on that thread (a parallel region of the team's size runs
// on the same pool threads as the engine's parts; the ids catch the rare case where it does not).
bool read_team(int team, std::vector<uint64_t>& wait_ns, std::vector<long>& tid) {
  wait_ns.assign(static_cast<std::size_t>(team), 0);
  tid.assign(static_cast<std::size_t>(team), -1);
  int failed = 0;
  if (team <= 1) {
    failed = own_run_queue_wait(wait_ns[0], tid[0]) ? 0 : 1;
  } else {
#pragma omp parallel num_threads(team) reduction(+ : failed)
    {
      const auto t = static_cast<std::size_t>(omp_get_thread_num());
      if (omp_get_num_threads() != team || !own_run_queue_wait(wait_ns[t], tid[t])) failed += 1;
    }
  }
  return failed == 0;
}

}  // namespace

int team_after_window(const TeamWindow& w) {
  if (w.team <= 1 || w.wall_s <= 0 || w.wait_s.empty()) return std::max(1, w.team);
  double lost = 0, worst = 0;  // threads' worth of wall time spent waiting; the worst thread's share
  for (const double s : w.wait_s) {
    lost += s / w.wall_s;
    worst = std::max(worst, s / w.wall_s);
  }
  if (!(worst > kSharedWaitFraction)) return w.team;
  const int give_up = std::max(1, static_cast<int>(std::lround(std::min(lost, static_cast<double>(w.team)))));
  return std::clamp(w.team - give_up, 1, w.team - 1);
}

TeamGovernor::TeamGovernor() {
  uint64_t w = 0;
  long tid = 0;
  adaptive_ = adaptive_team_allowed() && own_run_queue_wait(w, tid);
  const char* trace = std::getenv("DUSTAGG_TEAM_TRACE");
  trace_ = trace && *trace && std::string(trace) != "0";
}

bool TeamGovernor::open_window(double now) {
  window_start_ = now;
  window_work_ = 0;
  window_steps_ = 0;
  return read_team(team_, wait0_ns_, tid0_);
}

bool TeamGovernor::close_window(double now, TeamWindow& w) {
  std::vector<uint64_t> wait_ns;
  std::vector<long> tid;
  if (!read_team(team_, wait_ns, tid) || tid != tid0_ || wait_ns.size() != wait0_ns_.size()) return false;
  w.team = team_;
  w.wall_s = now - window_start_;
  w.wait_s.resize(wait_ns.size());
  for (std::size_t t = 0; t < wait_ns.size(); ++t)
    w.wait_s[t] = wait_ns[t] >= wait0_ns_[t] ? 1e-9 * static_cast<double>(wait_ns[t] - wait0_ns_[t]) : 0.0;
  return true;
}

void TeamGovernor::switch_to(Phase phase, int team, double now) {
  warming_ = phase != phase_ || team != team_;
  if (warming_) shared_windows_ = 0;
  phase_ = phase;
  team_ = team;
  if (!open_window(now)) adaptive_ = false;
}

int TeamGovernor::team_for(int64_t step, int full, double work, TeamStats& stats) {
  if (schedule_) return std::clamp(schedule_(step, full), 1, std::max(1, full));
  if (!adaptive_ || full <= 1) {
    full_ = team_ = std::max(1, full);
    return team_;
  }
  const double now = omp_get_wtime();
  if (full != full_ || team_ == 0) {  // a new run or a new budget: start from the full team
    full_ = full;
    probe_backoff_ = kFirstProbeSeconds;
    trial_backoff_ = kFirstTrialBackoffSeconds;
    trial_at_ = 0;
    last_call_ = now;
    switch_to(Phase::full, full, now);
    warming_ = true;
    return team_;
  }
  if (team_ < full_) stats.reduced_s += now - last_call_;
  last_call_ = now;
  window_work_ += work;
  ++window_steps_;
  // A trial and its recheck compare speeds, and the other job's threads take a while to settle
  // into their new share of the cores after a switch: longer windows there.
  const double window = (phase_ == Phase::trial || phase_ == Phase::recheck) && !warming_ ? kCompareSeconds : kWindowSeconds;
  if (now - window_start_ < window || window_steps_ < kWindowSteps) return team_;

  TeamWindow w;
  if (!close_window(now, w)) {  // the pool's threads changed under us: measure afresh
    switch_to(phase_, team_, now);
    return team_;
  }
  if (warming_) {  // the window after a start or a switch: threads still being placed on cores
    switch_to(phase_, team_, now);
    return team_;
  }
  const double rate = window_work_ / w.wall_s;
  double worst = 0;
  for (const double s : w.wait_s) worst = std::max(worst, s / w.wall_s);
  stats.last_wait = worst;
  if (trace_) {
    static const char* const kPhase[] = {"full", "trial", "recheck", "reduced", "probe"};
    std::fprintf(stderr, "dustagg team: %s window, %d thread(s), %.4g work/s, worst run-queue wait %.3f\n",
                 kPhase[static_cast<int>(phase_)], team_, rate, worst);
  }
  switch (phase_) {
    case Phase::full: {
      full_rate_ = rate;
      const int smaller = team_after_window(w);
      // Several windows in a row: a thread placed on its partner's CPU after a serial stretch
      // waits until the kernel's balancer moves it; a job beside us stays.
      shared_windows_ = smaller < team_ ? shared_windows_ + 1 : 0;
      if (shared_windows_ >= kSharedWindows && now >= trial_at_) {
        shared_windows_ = 0;
        reduced_team_ = smaller;
        ++stats.trials;
        switch_to(Phase::trial, smaller, now);
        return team_;
      }
      break;
    }
    case Phase::trial:
      reduced_rate_ = rate;
      switch_to(Phase::recheck, full_, now);
      return team_;
    case Phase::recheck:
      // Kept only if faster than the full team both before and after it: a slow window of the full
      // team (a burst of some other process, a migration) then does not shrink the team.
      if (runs_faster(reduced_rate_, std::max(full_rate_, rate))) {
        ++stats.reductions;
        probe_at_ = now + probe_backoff_;
        switch_to(Phase::reduced, reduced_team_, now);
      } else {
        full_rate_ = rate;
        trial_at_ = now + trial_backoff_;
        trial_backoff_ = std::min(2 * trial_backoff_, kMaxBackoffSeconds);
        switch_to(Phase::full, full_, now);
      }
      return team_;
    case Phase::reduced:
      reduced_rate_ = rate;
      if (now >= probe_at_) {
        ++stats.probes;
        switch_to(Phase::probe, full_, now);
        return team_;
      }
      break;
    case Phase::probe:
      if (runs_faster(rate, reduced_rate_)) {  // the other job has gone: the full team again
        full_rate_ = rate;
        probe_backoff_ = kFirstProbeSeconds;
    trial_backoff_ = kFirstTrialBackoffSeconds;
        trial_at_ = 0;
        switch_to(Phase::full, full_, now);
      } else {
        probe_backoff_ = std::min(2 * probe_backoff_, kMaxBackoffSeconds);
        probe_at_ = now + probe_backoff_;
        switch_to(Phase::reduced, reduced_team_, now);
      }
      return team_;
  }
  switch_to(phase_, team_, now);
  return team_;
}

}  // namespace dustagg
