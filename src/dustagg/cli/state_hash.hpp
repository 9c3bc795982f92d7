#pragma once
// FNV-1a over a stepper's dynamic state (positions, velocities, spins, forces, torques, contact
// pairs and states): equal hashes for runs that agree bit for bit (thread counts, backends).
#include <string>

#include "dustagg/engine/stepper.hpp"

namespace dustagg::cli {

std::string state_hash(const Stepper& s);

}  // namespace dustagg::cli
