#pragma once
// Any stepper's state as a CPU System (resumed, ready to step or to measure): the energy books,
// outcomes, samples and checkpoints of the CPU code then serve every backend, and a GPU run
// continues on the CPU from where it stands.
#include "dustagg/engine/stepper.hpp"
#include "dustagg/engine/system.hpp"

namespace dustagg {

System to_system(const Stepper& s);

}  // namespace dustagg
