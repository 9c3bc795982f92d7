#pragma once
// --device cpu|gpu|host-kernels: the one definition of the option for every command that steps a state.
#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "dustagg/backend/make_stepper.hpp"

namespace dustagg::cli {

struct DeviceChoice {
  std::string name = "cpu";
  Device device() const { return device_from_name(name); }
};

// Adds --device to cmd; the choice is read in the command's callback.
std::shared_ptr<DeviceChoice> add_device_option(CLI::App* cmd);


}  // namespace dustagg::cli
