#pragma once
// The GPU path's kernels on the host (backend "host-kernels", `--device host-kernels`): the kernel
// stepper of engine/kernel_step.hpp on the host's execution space (engine/host_space.hpp), so
// that the CUDA backend's orchestration and stages run, and are tested against the reference
// stepper bit for bit, in every build and on every machine.
#include <cstdint>
#include <memory>
#include <string_view>

#include "dustagg/engine/kernel_stepper.hpp"

namespace dustagg {

class HostKernelStepper final : public KernelStepper {
 public:
  static constexpr int kInitialAdjacencyWidth = 16;
  // A copy of the state of `source` (initialized or resumed: forces at the current level).
  // adjacency_width: the rows' starting width (tests start it small to exercise growth).
  explicit HostKernelStepper(const Stepper& source, int adjacency_width = kInitialAdjacencyWidth);
  ~HostKernelStepper() override;

  std::string_view backend() const override { return "host-kernels"; }
  int adjacency_width() const;
  int64_t adjacency_regrowths() const;
  // Loops over fewer than n indices run on the calling thread (HostSpace::parallel_min); 0: all
  // on the team (the tests, to run every loop parallel).
  void set_parallel_min(int n);

  struct Impl;

 private:
  void step_once(const ContactParams& p, double dt, const Box& box) override;
  void bring_back(StepState& s) override;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dustagg
