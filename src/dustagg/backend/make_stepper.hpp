#pragma once
// The one place that picks a backend for a state: the CPU engine (System), the kernel stepper on
// the host (engine/host_kernel_stepper.hpp: the GPU path's kernels on the CPU, in every build), or
// the CUDA stepper (cuda/cuda_stepper.hpp) where this build has it. Drivers and the bench ask
// here, so that a command needs no #ifdef of its own.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "dustagg/engine/stepper.hpp"

namespace dustagg {

class System;

enum class Device { cpu, gpu, host_kernels };

// "cpu", "gpu" or "host-kernels": the names of --device.
std::string_view to_string(Device d);
// Every device's name, in the order above; and the device of a name (one of them).
std::vector<std::string> device_names();
Device device_from_name(std::string_view name);
// Whether this build has the CUDA backend (configured with -DDUSTAGG_CUDA=ON).
bool build_has_cuda();

// The state of `sys` (initialized or resumed) behind the chosen backend: the System itself (moved)
// for the CPU, a kernel stepper holding a copy of it otherwise. Throws std::runtime_error with a
// one-line reason where the build has no CUDA backend or no GPU can be used.
std::unique_ptr<Stepper> make_stepper(System&& sys, Device device);

// Throws the one-line InputError of the `--device` option when `device` cannot run here (no
// CUDA in the build, or no GPU): commands check it before they touch any file.
void require_device(Device device);

// make_stepper(·, device) for a driver (engine/stepper.hpp), its std::runtime_error turned into
// the one-line InputError of the `--device` option.
StepperFactory stepper_factory(Device device);

// What runs a stepper's steps, for the outputs: "CPU (OpenMP)", "CPU (OpenMP, the GPU path's
// kernels)" or the GPU's name.
std::string device_description(const Stepper& s);

}  // namespace dustagg
