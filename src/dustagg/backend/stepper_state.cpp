#include "dustagg/backend/stepper_state.hpp"

namespace dustagg {

// The same restoration as a checkpoint's (engine/checkpoint.cpp): clock, books, particles with
// their forces at the current level, contact table, monomer books, then resume().
System to_system(const Stepper& s) {
  System sys(s.params(), s.dt(), s.box());
  sys.restore_clock(s.time(), s.step_count());
  sys.restore_books(s.broken_books(), s.created_energy());
  sys.particles() = s.particles();
  sys.contacts() = s.contacts();
  sys.particle_books() = s.particle_books();
  sys.resume();
  return sys;
}

}  // namespace dustagg
