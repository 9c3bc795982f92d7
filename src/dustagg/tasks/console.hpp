#pragma once
// What the long stages print on stderr besides their progress line: the note of an interruption
// and where a run's time went.
#include <string>

#include "dustagg/engine/timers.hpp"

namespace dustagg {

// "interrupted at ...: checkpoint written; rerun the same command to resume".
void report_interrupted(const std::string& where);
// "time: neighbour 1.2 s (3%), contacts ..." : where a run's time went (issue 6's breakdown).
std::string timing_breakdown(const StepTimers& t);

}  // namespace dustagg
