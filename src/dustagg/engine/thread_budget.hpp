#pragma once
// How many threads a run uses, why, and how its threads wait at barriers. Shared nodes (Slurm
// packing jobs, several MPI ranks or study tasks per node, a workstation) are the reason: a run
// takes the CPUs it is given, never the machine's total, and its threads stop spinning soon enough
// that a core shared with another job is not burnt waiting for a descheduled partner.
#include <string>

namespace dustagg {

struct ThreadBudget {
  int threads = 1;
  std::string reason;  // e.g. "affinity mask: 2 CPUs", "OMP_NUM_THREADS=4", "--threads 2"
};

// CPUs this process may run on (its affinity mask, which taskset, Slurm and MPI launchers set).
int usable_cpus();

// The default: OMP_NUM_THREADS when set; else SLURM_CPUS_PER_TASK when set (at most the usable
// CPUs); else DUSTAGG_THREADS (set by `study run` for its tasks: their share of the CPUs); else
// the usable CPUs.
ThreadBudget default_thread_budget();

// `requested` > 0 (a --threads option) wins over the default. Applies it (omp_set_num_threads) and
// keeps it for the outputs' records (current_thread_budget).
ThreadBudget apply_thread_budget(int requested);
const ThreadBudget& current_thread_budget();

// Threads granted to this process while it runs, replacing its budget's count (0: no grant, the
// budget holds). Only `study run` grants them, to its tasks (study/thread_grant.hpp): the threads of
// cores its other tasks have left idle, and taken back before it starts another task. Lock-free,
// so a signal handler may set it; the engine takes it between steps (System::govern_team).
void set_granted_threads(int threads);
int granted_threads();
// The threads the engine's teams may use now: the grant when there is one, else the budget
// (omp_get_max_threads). The results do not depend on it (any partition gives the same bits).
int engine_threads();

// The threads of each of `tasks` tasks run side by side from this process (study --jobs, MPI ranks
// of one node): an equal share of the usable CPUs, at least 1. Where a launcher has already bound
// this process to fewer CPUs than the machine has, that binding is the share. The tasks receive it
// as DUSTAGG_THREADS (a user's OMP_NUM_THREADS still wins, see default_thread_budget).
ThreadBudget task_share(int tasks, const std::string& who);

// Barrier waiting. libgomp reads its policy once, when it is loaded, so the program sets it by
// re-executing itself once with GOMP_SPINCOUNT=kDefaultSpinCount when the user has set neither
// OMP_WAIT_POLICY nor GOMP_SPINCOUNT (a user's setting is kept as it is). Call first in main().
// Not under an MPI launcher (a rank re-executing itself is not every launcher's business): ranks
// keep libgomp's default there.
inline constexpr long kDefaultSpinCount = 3000;
void ensure_wait_policy(char** argv);
// "GOMP_SPINCOUNT=3000 (dustagg default)", "OMP_WAIT_POLICY=passive (user)", ...
std::string wait_policy_description();

// Whether a run's team may shrink while its cores are shared (engine/team_governor.hpp): yes
// unless the user set OMP_DYNAMIC=false, OpenMP's own switch for whether the implementation may
// adjust team sizes. Results do not depend on it.
bool adaptive_team_allowed();
// "adaptive (dustagg default)", "fixed (OMP_DYNAMIC=false, user)", ...
std::string team_policy_description();

}  // namespace dustagg
