#pragma once
// How `study run` lends the threads of idle cores to the tasks it is running, and takes them back
// before it starts another (docs/studies.md, "Scheduling"): a queued real-time signal to the
// task's process whose value is the task's whole grant (its share plus what is lent). The task
// starts with the signal blocked (the runner spawns it so) and unblocks it once its handler is in
// place, so a grant sent early waits instead of killing it. The engine applies a grant between
// steps (engine/thread_budget.hpp, engine_threads); results do not depend on the team.
#include <sys/types.h>

#include <csignal>

namespace dustagg {

int thread_grant_signal();
// The signal set the runner blocks in a task it spawns.
sigset_t thread_grant_mask();
// In the task: grants received from now on set the engine's threads (set_granted_threads).
void accept_thread_grants();
// In the runner: grants `threads` to the task process `pid`; false if it could not be sent.
bool send_thread_grant(pid_t pid, int threads);

}  // namespace dustagg
