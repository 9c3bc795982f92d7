#pragma once
// What the kernel steppers (engine/kernel_step.hpp on an execution space: the GPU's in cuda/, the
// host's in engine/host_kernel_stepper.hpp) show through the Stepper seam: a view of the state
// (StepState), brought back from the space's memory after each run. A step that throws part way
// leaves the space's copy half-stepped: the stepper is then unusable (every later run throws),
// and its view stays the last whole state it brought back, with that state's clock.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "dustagg/engine/step_state.hpp"
#include "dustagg/engine/stepper.hpp"

namespace dustagg {

class KernelStepper : public Stepper {
 public:
  void run(int64_t nsteps) override;
  // The box changes between steps (each step's constants carry it); the state is brought back
  // only after the last step.
  void run_with_box(int64_t nsteps, const BoxSchedule& box_at) override;
  void set_box(double L, double Ldot) override { view_.box.L = L; view_.box.Ldot = Ldot; }

  const ContactParams& params() const override { return view_.params; }
  double dt() const override { return view_.dt; }
  const Box& box() const override { return view_.box; }
  const Particles& particles() const override { return view_.particles; }
  const ContactTable& contacts() const override { return view_.contacts; }
  double time() const override { return view_.time; }
  int64_t step_count() const override { return view_.step; }
  const ChannelEnergy& broken_books() const override { return view_.broken; }
  double created_energy() const override { return view_.created; }
  const std::vector<ChannelEnergy>& particle_books() const override { return view_.particle_books; }

  // Whether a step failed part way (the reason is the exception it threw).
  bool unusable() const { return unusable_; }

 protected:
  explicit KernelStepper(StepState view) : view_(std::move(view)) { view_.particle_books.resize(view_.particles.size()); }
  const StepState& view() const { return view_; }
  // One step of the space's copy with these coefficients, dt and box.
  virtual void step_once(const ContactParams& p, double dt, const Box& box) = 0;
  // The space's copy into s (particles, contacts, books, clock).
  virtual void bring_back(StepState& s) = 0;

 private:
  template <class BeforeStep>
  void steps(int64_t nsteps, BeforeStep&& before_step);
  StepState view_;
  bool unusable_ = false;
};

}  // namespace dustagg
