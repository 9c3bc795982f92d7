#include "dustagg/engine/step_state.hpp"

#include "dustagg/engine/stepper.hpp"

namespace dustagg {

StepState StepState::of(const Stepper& s) {
  StepState st;
  st.params = s.params();
  st.dt = s.dt();
  st.box = s.box();
  st.particles = s.particles();
  st.contacts = s.contacts();
  st.time = s.time();
  st.step = s.step_count();
  st.broken = s.broken_books();
  st.created = s.created_energy();
  st.particle_books = s.particle_books();
  st.particle_books.resize(st.particles.size());
  return st;
}

}  // namespace dustagg
