// GCC 12's basic-block (SLP) vectoriser forms fused multiply-add-subtracts (vfmaddsub) from the
// stages' cross products despite -ffp-contract=off, which changes their last bits: off in every
// file that computes the step's stages (engine/step_stages.hpp), as in the engine's own passes.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC optimize("no-tree-slp-vectorize")
#endif
#include "dustagg/engine/host_kernel_stepper.hpp"

#include "dustagg/engine/host_space.hpp"
#include "dustagg/engine/kernel_step.hpp"

namespace dustagg {

struct HostKernelStepper::Impl {
  Impl(const StepState& s, int adjacency_width) : step(s, adjacency_width) {}
  KernelStep<HostSpace> step;
};

HostKernelStepper::HostKernelStepper(const Stepper& source, int adjacency_width)
    : KernelStepper(StepState::of(source)), impl_(std::make_unique<Impl>(view(), adjacency_width)) {}

HostKernelStepper::~HostKernelStepper() = default;

void HostKernelStepper::step_once(const ContactParams& p, double dt, const Box& box) { impl_->step.step(p, dt, box); }
void HostKernelStepper::bring_back(StepState& s) { impl_->step.download(s); }
int HostKernelStepper::adjacency_width() const { return impl_->step.adjacency_width(); }
int64_t HostKernelStepper::adjacency_regrowths() const { return impl_->step.adjacency_regrowths(); }
void HostKernelStepper::set_parallel_min(int n) { impl_->step.space().parallel_min = n; }

}  // namespace dustagg
