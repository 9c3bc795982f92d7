#include "dustagg/backend/make_stepper.hpp"

#include <stdexcept>
#include <utility>

#include "dustagg/engine/host_kernel_stepper.hpp"
#include "dustagg/engine/system.hpp"
#include "dustagg/io/input_error.hpp"
#if defined(DUSTAGG_HAVE_CUDA)
#include "dustagg/cuda/cuda_stepper.hpp"
#endif

namespace dustagg {

std::string_view to_string(Device d) {
  switch (d) {
    case Device::gpu: return "gpu";
    case Device::host_kernels: return "host-kernels";
    case Device::cpu: break;
  }
  return "cpu";
}

std::vector<std::string> device_names() {
  std::vector<std::string> out;
  for (const Device d : {Device::cpu, Device::gpu, Device::host_kernels}) out.emplace_back(to_string(d));
  return out;
}

Device device_from_name(std::string_view name) {
  for (const Device d : {Device::cpu, Device::gpu, Device::host_kernels})
    if (to_string(d) == name) return d;
  throw std::invalid_argument("no device named " + std::string(name));
}

bool build_has_cuda() {
#if defined(DUSTAGG_HAVE_CUDA)
  return true;
#else
  return false;
#endif
}

std::unique_ptr<Stepper> make_stepper(System&& sys, Device device) {
  if (device == Device::cpu) return std::make_unique<System>(std::move(sys));
  if (device == Device::host_kernels) return std::make_unique<HostKernelStepper>(sys);
#if defined(DUSTAGG_HAVE_CUDA)
  return std::make_unique<CudaStepper>(sys);
#else
  throw std::runtime_error("this build has no CUDA backend (configure with -DDUSTAGG_CUDA=ON)");
#endif
}

void require_device(Device device) {
  if (device != Device::gpu) return;
#if defined(DUSTAGG_HAVE_CUDA)
  if (const std::string problem = cuda_device_problem(); !problem.empty()) throw InputError("--device gpu", problem);
#else
  throw InputError("--device gpu", "this build has no CUDA backend (configure with -DDUSTAGG_CUDA=ON)");
#endif
}

StepperFactory stepper_factory(Device device) {
  return [device](System&& sys) {
    try {
      return make_stepper(std::move(sys), device);
    } catch (const std::runtime_error& e) {
      throw InputError("--device " + std::string(to_string(device)), e.what());
    }
  };
}

std::string device_description(const Stepper& s) {
#if defined(DUSTAGG_HAVE_CUDA)
  if (const auto* gpu = dynamic_cast<const CudaStepper*>(&s)) return gpu->device_name();
#endif
  if (s.backend() == "cpu") return "CPU (OpenMP)";
  if (s.backend() == "host-kernels") return "CPU (OpenMP, the GPU path's kernels)";
  return std::string(s.backend());
}

}  // namespace dustagg
