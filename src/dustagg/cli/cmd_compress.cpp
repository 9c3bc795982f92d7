// `dustagg compress`: squeeze an aggregate by its own periodic images (docs/physics.md 6); the work is
// the compress stage (tasks/compress_stage.cpp).
#include <fmt/core.h>

#include <cstdlib>
#include <memory>

#include "dustagg/cli/commands.hpp"
#include "dustagg/cli/common.hpp"
#include "dustagg/cli/device_option.hpp"
#include "dustagg/io/input_error.hpp"
#include "dustagg/tasks/run_stage.hpp"

namespace dustagg::cli {

void add_compress_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("compress", "compress an aggregate with moving periodic boundaries");
  struct Args { CompressRequest req; int threads = 0; };
  auto a = std::make_shared<Args>();
  cmd->add_option("input", a->req.input, "aggregate (.agg) to compress (the same command after an interruption resumes), or a cell to continue")->required();
  cmd->add_option("--phi", a->req.targets, "target filling factors, comma separated (e.g. 0.4,0.45,0.5)")->required()->delimiter(',');
  cmd->add_option("--strain-rate", a->req.strain_rate, "C_v in 1/t_c; see docs/preparation.md")->capture_default_str();
  cmd->add_option("--damping", a->req.damping, "k_n of the relaxation damping (docs/physics.md 4)")->capture_default_str();
  cmd->add_option("--dt", a->req.dt, "time step, t_c")->capture_default_str();
  cmd->add_option("--log-every", a->req.log_every, "t_c between CSV rows")->capture_default_str();
  cmd->add_option("--hold", a->req.hold, "t_c held at fixed L at each target before writing it")->capture_default_str();
  cmd->add_option("--checkpoint-every", a->req.checkpoint_min, "wall minutes between checkpoints (0: none)")->capture_default_str();
  cmd->add_flag("--no-fast-approach", a->req.no_fast_approach, "run the dynamics from L0 instead of jumping to the first image contact");
  cmd->add_flag("--force", a->req.force, "start over, discarding a checkpoint (PREFIX.checkpoint) of this or another run");
  cmd->add_option("--threads", a->threads, "OpenMP threads");
  auto device = add_device_option(cmd);
  cmd->add_option("-o,--output", a->req.output_prefix, "output prefix: PREFIX_phi<F>.agg per target and PREFIX.csv")->required();
  cmd->callback([a, device] {
    for (double p : a->req.targets) {
      require_finite(p, "--phi");
      if (!(p > 0 && p < 0.74)) throw InputError("--phi", fmt::format("filling factor {} outside (0, 0.74)", p));
    }
    require_positive(a->req.strain_rate, "--strain-rate");
    require_time_step(a->req.dt, "--dt");
    require_positive(a->req.log_every, "--log-every");
    require_finite(a->req.damping, "--damping");
    require_finite(a->req.hold, "--hold");
    if (a->req.damping < 0 || a->req.hold < 0) throw InputError("--damping/--hold", "must not be negative");
    set_threads(a->threads);
    a->req.device = device->name;
    require_device(device->device());
    if (run_compress(a->req, stop_on_signals(), stepper_factory(device->device())) == RunStatus::Interrupted)
      std::exit(kInterruptedExit);
  });
}

}  // namespace dustagg::cli
