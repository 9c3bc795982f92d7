#include "dustagg/cli/device_option.hpp"

#include "dustagg/io/input_error.hpp"

namespace dustagg::cli {

namespace {
CLI::Option* register_option(CLI::App* cmd, std::string& target) {
  // One text for every build, so that docs/reference/commands.md is the same for all (a build
  // without the CUDA backend refuses gpu when it is asked for, below).
  return cmd->add_option("--device", target,
                         "where the steps run: cpu (OpenMP engine), gpu (CUDA backend, where built) or host-kernels "
                         "(the GPU path's kernels on the CPU, for checking them)")
      ->check(CLI::IsMember(device_names()))
      ->capture_default_str();
}
}  // namespace

std::shared_ptr<DeviceChoice> add_device_option(CLI::App* cmd) {
  auto choice = std::make_shared<DeviceChoice>();
  register_option(cmd, choice->name)->each([](const std::string& v) {
    if (v == "gpu" && !build_has_cuda())
      throw InputError("--device", "this build has no CUDA backend (configure with -DDUSTAGG_CUDA=ON)");
  });
  return choice;
}


}  // namespace dustagg::cli
