// The CUDA backend: the kernel stepper (engine/kernel_step.hpp) instantiated on the device's
// execution space. This file holds only what is the device's own: finding it, and its copy of
// the JKR constants (physics/jkr.hpp).
#include "dustagg/cuda/cuda_stepper.hpp"

#include <stdexcept>
#include <string>

#include "dustagg/cuda/device_space.cuh"
#include "dustagg/engine/kernel_step.hpp"

namespace dustagg {

struct CudaStepper::Impl {
  Impl(const StepState& s, int adjacency_width) : step(s, adjacency_width) {}
  KernelStep<DeviceSpace> step;
};

std::string cuda_device_problem() {
  int devices = 0;
  const cudaError_t e = cudaGetDeviceCount(&devices);
  if (e == cudaSuccess && devices > 0) return {};
  return std::string("no CUDA device can be used (") + (e != cudaSuccess ? cudaGetErrorString(e) : "none found") + ")";
}

namespace {
// The device, named; the JKR constants copied to it (before any kernel reads them).
std::string prepare_device() {
  if (const std::string problem = cuda_device_problem(); !problem.empty()) throw std::runtime_error(problem);
  const DeviceSpace space;
  int current = 0;
  space.check(cudaGetDevice(&current), "device");
  cudaDeviceProp prop{};
  space.check(cudaGetDeviceProperties(&prop, current), "device properties");
  jkr::upload_device_constants();
  return prop.name;
}
}  // namespace

CudaStepper::CudaStepper(const Stepper& source, int adjacency_width)
    : KernelStepper(StepState::of(source)), device_name_(prepare_device()),
      impl_(std::make_unique<Impl>(view(), adjacency_width)) {}

CudaStepper::~CudaStepper() = default;

void CudaStepper::step_once(const ContactParams& p, double dt, const Box& box) { impl_->step.step(p, dt, box); }
void CudaStepper::bring_back(StepState& s) { impl_->step.download(s); }
int CudaStepper::adjacency_width() const { return impl_->step.adjacency_width(); }
int64_t CudaStepper::adjacency_regrowths() const { return impl_->step.adjacency_regrowths(); }

}  // namespace dustagg
