#pragma once
// The CUDA backend (backend "cuda"): the kernel stepper of engine/kernel_step.hpp on the GPU's
// execution space (cuda/device_space.cuh). Its stages are the functions of engine/step_stages.hpp,
// which the reference stepper specifies; the very same orchestration runs on the host as the
// backend "host-kernels" (engine/host_kernel_stepper.hpp), which the tests check bit for bit in
// every build, with or without a GPU. docs/performance.md, "For the GPU backend", describes the
// kernels. A plain C++ header: no CUDA type leaks out of cuda/.
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "dustagg/engine/kernel_stepper.hpp"

namespace dustagg {

// Why no CUDA device can be used here, or "" when one can.
std::string cuda_device_problem();

class CudaStepper final : public KernelStepper {
 public:
  static constexpr int kInitialAdjacencyWidth = 16;

  // A copy of the state of `source` (initialized or resumed: forces at the current level) on the
  // current CUDA device. adjacency_width: the rows' starting width (tests start it small to
  // exercise growth). Throws std::runtime_error when no device can be used.
  explicit CudaStepper(const Stepper& source, int adjacency_width = kInitialAdjacencyWidth);
  ~CudaStepper() override;

  std::string_view backend() const override { return "cuda"; }

  // The device's name, for the outputs ("NVIDIA H100 80GB HBM3").
  const std::string& device_name() const { return device_name_; }
  // The adjacency rows' current width, and how often a full row made a step redo its sums.
  int adjacency_width() const;
  int64_t adjacency_regrowths() const;

  struct Impl;  // the device's copy (cuda_stepper.cu)

 private:
  void step_once(const ContactParams& p, double dt, const Box& box) override;
  void bring_back(StepState& s) override;
  std::string device_name_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dustagg
