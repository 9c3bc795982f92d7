#pragma once
// A backend wrapped for the collision driver's tests: it steps with the stepper it holds and,
// after a given number of run() calls, asks the driver to stop (as SIGINT would), so that a run
// can be cut at a chosen place on any backend.
#include <atomic>
#include <memory>
#include <utility>

#include "dustagg/engine/stepper.hpp"

namespace dustagg::tsupport {

class StoppingStepper final : public Stepper {
 public:
  // stop: nullptr never stops.
  StoppingStepper(std::unique_ptr<Stepper> inner, std::atomic<bool>* stop, int runs_before_stop)
      : inner_(std::move(inner)), stop_(stop), left_(runs_before_stop) {}
  std::string_view backend() const override { return inner_->backend(); }
  void run(int64_t n) override {
    inner_->run(n);
    if (stop_ && --left_ == 0) stop_->store(true);
  }
  void set_box(double L, double Ldot) override { inner_->set_box(L, Ldot); }
  const ContactParams& params() const override { return inner_->params(); }
  double dt() const override { return inner_->dt(); }
  const Box& box() const override { return inner_->box(); }
  const Particles& particles() const override { return inner_->particles(); }
  const ContactTable& contacts() const override { return inner_->contacts(); }
  double time() const override { return inner_->time(); }
  int64_t step_count() const override { return inner_->step_count(); }
  const ChannelEnergy& broken_books() const override { return inner_->broken_books(); }
  double created_energy() const override { return inner_->created_energy(); }
  const std::vector<ChannelEnergy>& particle_books() const override { return inner_->particle_books(); }

 private:
  std::unique_ptr<Stepper> inner_;
  std::atomic<bool>* stop_;
  int left_;
};

// `make` (a StepperFactory) wrapped so that the driver is asked to stop after `runs` run() calls.
template <class Factory>
StepperFactory stopping_after(Factory make, std::atomic<bool>* stop, int runs) {
  return [make, stop, runs](System&& s) { return std::make_unique<StoppingStepper>(make(std::move(s)), stop, runs); };
}

}  // namespace dustagg::tsupport
