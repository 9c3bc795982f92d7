#pragma once
// Which ready task a study runs first, and how the threads of idle cores are shared out among the
// running ones (study/runner.cpp; docs/studies.md, "Scheduling"). Pure: tested on synthetic plans.
#include <cstddef>
#include <vector>

#include "dustagg/study/tasks.hpp"

namespace dustagg {

// A task's work in particle-steps, estimated before it runs: only to order tasks, so a factor of a
// few off is fine. A collision to its t_end (its early end is not known in advance), a sphere's
// relaxation to its minimum time plus the stable time its criterion asks for, a compression from
// a filling factor of 0.005 (where a BCCA's box first touches its images, roughly) to its last
// target, a BCCA by its monomers.
double estimated_work(const StudyTask& task, const std::vector<StudyTask>& tasks);

// For each task, its work plus that of the most expensive chain of tasks that wait for it: the
// longest path from it to the end of the plan, where a search's collision also has the rest of
// its column's ladder ahead of it (StudyTask::search_rungs_after, one collision per rung; the
// bisection that may follow is not counted). The runner starts the ready task with the most
// first, so that the chain that decides when the study ends is never the one left waiting.
std::vector<double> critical_path_work(const std::vector<StudyTask>& tasks);

// The threads each running task should have: `base` each (its share), and when no task is waiting
// for a slot, the rest of the `pool` shared out evenly, the remainder to the tasks with the most
// work ahead (`work`, one entry per running task). Teams of idle cores are worth more on a task
// than nowhere: the engine's results do not depend on its team.
std::vector<int> granted_teams(int pool, int base, const std::vector<double>& work, bool task_waiting);

// ---- The study's ETA (the one of the [study] progress line, study/runner.cpp) -----------------

// Where a task stands for the ETA. Other: no time ahead and no pace to learn from (done before
// this run, failed, or waiting behind a failure).
enum class EtaState { Waiting, Running, Finished, Other };

struct EtaTask {
  Stage stage = Stage::Collide;
  double work = 0;  // estimated_work
  EtaState state = EtaState::Waiting;
  double seconds = 0;  // Running: since it started; Finished: how long it ran (start to end)
  std::vector<std::size_t> deps;  // indices of the tasks it waits for (listed before it)
};

// Seconds until every task is done: each task left takes its estimated work at its stage's pace,
// the seconds its stage's tasks finished in this run took per unit of estimated work (the
// estimates are only good to a factor of a few: the pace measured puts them in seconds, and a
// collision's early end or a sphere's longer relaxation into it). A stage with no finished task
// yet takes the pace of every finished task whose work is counted in particle-steps (all but the
// BCCAs, whose estimate is their monomers). A running task has the time it has run already
// behind it. The study then needs its slots' share of the seconds left, and never less than the
// longest chain of tasks left (a chain runs one task after another). NaN ("not known yet")
// until a task this pace can be taken from has finished.
double study_eta_s(const std::vector<EtaTask>& tasks, int slots);

}  // namespace dustagg
