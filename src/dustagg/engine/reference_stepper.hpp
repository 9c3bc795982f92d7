#pragma once
// The reference stepper: the step of docs/physics.md 3.1 written plainly, serial and scalar, for the
// tests to check every other backend against. Each contact goes through the full path of the
// contact law (ContactLaw::full); new contacts are found by a cell search over all particles at
// every step (no skins, no near list, no travel bounds); loads are summed per particle in contact
// order. Every stage is the one function of engine/step_stages.hpp that the kernel stepper (the
// GPU's and the host's) runs over its indices. It makes the same documented choices as the engine where those fix the bits (the order of
// the contact table after events, its periodic re-sort, the canonical order of new contacts), so
// the two agree bit for bit; everything the engine does for speed (blocks, lanes, the JKR table,
// threads, border sums, fused passes) it leaves out. Slow: tests only.
#include <string_view>
#include <vector>

#include "dustagg/engine/step_state.hpp"
#include "dustagg/engine/stepper.hpp"

namespace dustagg {

class System;

class ReferenceStepper final : public Stepper {
 public:
  // A copy of the state of `sys` (which has been initialized or resumed: its forces are at the
  // current time level).
  explicit ReferenceStepper(const System& sys);

  std::string_view backend() const override { return "reference"; }
  void run(int64_t nsteps) override;
  void step();

  const ContactParams& params() const override { return s_.params; }
  double dt() const override { return s_.dt; }
  const Box& box() const override { return s_.box; }
  const Particles& particles() const override { return s_.particles; }
  const ContactTable& contacts() const override { return s_.contacts; }
  double time() const override { return s_.time; }
  int64_t step_count() const override { return s_.step; }
  const ChannelEnergy& broken_books() const override { return s_.broken; }
  double created_energy() const override { return s_.created; }
  const std::vector<ChannelEnergy>& particle_books() const override { return s_.particle_books; }

  // The load of each contact in the last step, indexed as the table was during the contact pass
  // (live contacts first, then the ones created in that step, in creation order); contacts that
  // broke in it have NaN loads.
  const std::vector<ContactLoad>& last_loads() const { return last_loads_; }

  // Set box side and rate for the coming step (moving boundaries), as System::set_box.
  void set_box(double L, double Ldot) override { s_.box.L = L; s_.box.Ldot = Ldot; }

 private:
  // All pairs i < j that touch, in canonical order.
  std::vector<std::array<int32_t, 2>> touching_pairs() const;

  StepState s_;
  std::vector<ContactLoad> last_loads_;
};

}  // namespace dustagg
