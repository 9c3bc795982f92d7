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

}  // namespace dustagg
