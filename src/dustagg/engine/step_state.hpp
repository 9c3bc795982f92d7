#pragma once
// The state a stepper advances, as one value: coefficients, time step, box, particles (forces at
// the current level), contact table, clock and books. Backends that keep their working copy
// elsewhere (the kernel steppers: device memory, their own buffers) hold one of these as the view
// they show through the Stepper seam.
#include <cstdint>
#include <vector>

#include "dustagg/engine/box.hpp"
#include "dustagg/engine/contact_table.hpp"
#include "dustagg/engine/particles.hpp"
#include "dustagg/physics/contact_law.hpp"

namespace dustagg {

class Stepper;

struct StepState {
  ContactParams params;
  double dt = 0;
  Box box;
  Particles particles;
  ContactTable contacts;
  double time = 0;
  int64_t step = 0;
  ChannelEnergy broken;  // books of contacts already broken
  double created = 0;    // E_create (docs/physics.md 2.9)
  std::vector<ChannelEnergy> particle_books;  // each monomer's share, one per particle

  // The state a stepper shows (initialized or resumed: forces at the current level).
  static StepState of(const Stepper& s);
};

}  // namespace dustagg
