#pragma once
// Runs a study's missing tasks: a local pool of N workers, or an MPI task farm in which rank 0
// hands tasks to the other ranks. Each task is one process, `dustagg study task STUDY -o DIR --id
// ID`, with its own log file (crash isolation, its own checkpoints, its share of the threads); that
// process plans the same study and runs the task's request in-process (cmd_study.cpp). A finished
// task is never run again, an interrupted one resumes (its stage checkpoints).
#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "dustagg/study/tasks.hpp"

namespace dustagg {

struct RunnerOptions {
  int jobs = 1;
  std::string program;     // the dustagg executable
  std::string study_file;  // the study the tasks were planned from (DIR/study.toml)
  std::string study_dir;   // DIR, as the planner was given it (the tasks' paths start with it)
  std::string log_dir;
  bool progress = true;
  std::string device = "cpu";  // where the tasks' steps run (`study task --device`)
};

struct RunnerReport {
  std::size_t already_done = 0, ran = 0, failed = 0, skipped_after_failure = 0;
  std::vector<std::string> failed_ids;
  bool interrupted = false;
};

// The study's plan from the results so far (plan_study), for a plan that grows as tasks finish.
using Replanner = std::function<std::vector<StudyTask>()>;

// Ready tasks start longest chain of work first (study/schedule.hpp). While fewer tasks are ready
// than --jobs allows, the idle cores' threads are lent to the running tasks and taken back before
// another starts (study/thread_grant.hpp). `replan` (may be empty) is asked for the plan after
// each task that finishes, so that a threshold search starts a column's next cell as soon as the
// column's last sample is in instead of at the end of a round; the new plan holds every task of
// the old one (ids are stable).
RunnerReport run_tasks_locally(const std::vector<StudyTask>& tasks, const RunnerOptions& opt,
                               const std::atomic<bool>& stop, const Replanner& replan = {});
// The MPI task farm's collective steps (`study run --mpi`): start (MPI_Init; returns this rank),
// a barrier, rank 0's value to every rank, end (MPI_Finalize). MPI is optional
// (cmake/dependencies.cmake): where mpi_farm_built() is false, the command says so before any of
// these is called.
bool mpi_farm_built();
int mpi_farm_start();
void mpi_farm_barrier();
void mpi_farm_broadcast(int& value);
void mpi_farm_end();
// Call from every rank after mpi_farm_start; rank 0 schedules (as the local pool does, `replan` on rank
// 0 only), the others execute the tasks it sends them by id. Nothing is lent: the launcher fixes
// each rank's share of its node.
RunnerReport run_tasks_mpi(const std::vector<StudyTask>& tasks, const RunnerOptions& opt, const std::atomic<bool>& stop,
                           const Replanner& replan = {});

// Runs one task as the runner does, waiting for it (the Slurm array entry point); returns the exit status.
int run_task_now(const StudyTask& task, const RunnerOptions& opt);

// The path of the running executable (for launching tasks).
std::string self_executable();

}  // namespace dustagg
