// `dustagg sphere`: tile a compressed cell, cut a sphere (docs/physics.md 6.5) and relax it (6.6); the
// work is the sphere stage (tasks/sphere_stage.cpp).
#include <fmt/core.h>

#include <cstdlib>
#include <memory>

#include "dustagg/prepare/sphere_cut.hpp"
#include "dustagg/cli/commands.hpp"
#include "dustagg/cli/common.hpp"
#include "dustagg/cli/device_option.hpp"
#include "dustagg/cli/prepare_common.hpp"
#include "dustagg/io/input_error.hpp"
#include "dustagg/tasks/run_stage.hpp"

namespace dustagg::cli {

void add_sphere_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("sphere", "cut a sphere out of a tiled periodic cell and relax it");
  struct Args { SphereRequest req; RelaxArgs relax; int threads = 0; };
  auto a = std::make_shared<Args>();
  cmd->add_option("cell", a->req.cell, "periodic cell file written by `dustagg compress`")->required();
  cmd->add_option("--radius", a->req.radius_r1, "sphere radius in monomer radii")->required();
  cmd->add_option("--seed", a->req.seed, "random seed (the centre of the cut)")->capture_default_str();
  cmd->add_option("--max-radius-cells", a->req.max_radius_cells, "largest radius allowed, in cell sides")->capture_default_str();
  cmd->add_flag("--no-relax", a->req.no_relax, "write the cut sphere without relaxing it");
  cmd->add_flag("--force", a->req.force, "start over, discarding a checkpoint (OUTPUT.checkpoint) of this or another run");
  cmd->add_option("--threads", a->threads, "OpenMP threads");
  auto device = add_device_option(cmd);
  cmd->add_option("-o,--output", a->req.output, "output aggregate file (.agg)")->required();
  a->relax.add_to(*cmd);
  cmd->callback([a, device] {
    require_positive(a->req.radius_r1, "--radius");
    require_positive(a->req.max_radius_cells, "--max-radius-cells");
    set_threads(a->threads);
    a->req.relax = a->relax.choice;
    a->req.device = device->name;
    require_device(device->device());
    if (run_sphere(a->req, stop_on_signals(), stepper_factory(device->device())) == RunStatus::Interrupted)
      std::exit(kInterruptedExit);
  });
}

}  // namespace dustagg::cli
