#pragma once
// The reference stepper: the step of docs/physics.md 3.1 written plainly, serial and scalar, for the
// tests to check every other backend against. Each contact goes through the full path of the
// contact law (ContactLaw::full); new contacts are found by a cell search over all particles at
// every step (no skins, no near list, no travel bounds); loads are summed per particle in contact
// order. It makes the same documented choices as the engine where those fix the bits (the order of
// the contact table after events, its periodic re-sort, the canonical order of new contacts), so
// the two agree bit for bit; everything the engine does for speed (blocks, lanes, the JKR table,
// threads, border sums, fused passes) it leaves out. Slow: tests only.
#include <string_view>
#include <vector>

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

  const ContactParams& params() const override { return params_; }
  double dt() const override { return dt_; }
  const Box& box() const override { return box_; }
  const Particles& particles() const override { return particles_; }
  const ContactTable& contacts() const override { return contacts_; }
  double time() const override { return time_; }
  int64_t step_count() const override { return step_; }
  const ChannelEnergy& broken_books() const override { return broken_; }
  double created_energy() const override { return created_; }
  const std::vector<ChannelEnergy>& particle_books() const override { return particle_books_; }

  // The load of each contact in the last step, indexed as the table was during the contact pass
  // (live contacts first, then the ones created in that step, in creation order); contacts that
  // broke in it have NaN loads.
  const std::vector<ContactLoad>& last_loads() const { return last_loads_; }

  // Set box side and rate for the coming step (moving boundaries), as System::set_box.
  void set_box(double L, double Ldot) override { box_.L = L; box_.Ldot = Ldot; }

 private:
  struct Touching {
    int32_t i, j;
    Vec3 r12;
    ImageShift s;
  };
  std::vector<Touching> touching_pairs() const;

  ContactParams params_;
  double dt_;
  Box box_;
  Particles particles_;
  ContactTable contacts_;
  double time_;
  int64_t step_;
  ChannelEnergy broken_;
  double created_;
  std::vector<ChannelEnergy> particle_books_;
  std::vector<ContactLoad> last_loads_;
};

}  // namespace dustagg
