#include "dustagg/engine/kernel_stepper.hpp"

#include <stdexcept>

namespace dustagg {

template <class BeforeStep>
void KernelStepper::steps(int64_t nsteps, BeforeStep&& before_step) {
  if (unusable_)
    throw std::logic_error(std::string(backend()) + " stepper: unusable, a step of it failed part way (its state stands at step " +
                           std::to_string(view_.step) + ")");
  try {
    for (int64_t k = 1; k <= nsteps; ++k) {
      before_step(k);
      step_once(view_.params, view_.dt, view_.box);
    }
    bring_back(view_);
  } catch (...) {
    unusable_ = true;
    throw;
  }
}

void KernelStepper::run(int64_t nsteps) {
  steps(nsteps, [](int64_t) {});
}

void KernelStepper::run_with_box(int64_t nsteps, const BoxSchedule& box_at) {
  steps(nsteps, [&](int64_t k) {
    const auto [L, Ldot] = box_at(k);
    set_box(L, Ldot);
  });
}

}  // namespace dustagg
