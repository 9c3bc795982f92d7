#pragma once
// What the long stages print on stderr: the note of an interruption, where a run's time went, and
// the collision's progress line and notes (the collision driver prints nothing itself).
#include <atomic>
#include <string>

#include "dustagg/collide/collision_run.hpp"
#include "dustagg/engine/timers.hpp"
#include "dustagg/io/progress_line.hpp"

namespace dustagg {

// "interrupted at ...: checkpoint written; rerun the same command to resume".
void report_interrupted(const std::string& where);
// "time: neighbour 1.2 s (3%), contacts ..." : where a run's time went (issue 6's breakdown).
std::string timing_breakdown(const StepTimers& t);

// Hooks a collision's console into `cb`: the note that a checkpoint is continued, the progress
// line on `line` (t, share of t_end, steps/s, ETA) and the note of an interruption. `line` must
// outlive the run; the caller finishes it when run_collision returns.
void show_collision_progress(CollisionCallbacks& cb, ProgressLine& line);
// A collision as the commands run it: stopped by `stop` (what a signal handler sets), stepped by
// `backend`, with its progress line and notes on stderr where cfg.progress asks for them.
RunStatus run_collision_on_console(const CollisionConfig& cfg, const CollisionInputs& in, const std::string& dir,
                                   const std::atomic<bool>& stop, const StepperFactory& backend = {});

}  // namespace dustagg
