#include <fmt/core.h>

#include <memory>

#include "dustagg/cli/commands.hpp"
#include "dustagg/cli/common.hpp"
#include "dustagg/cli/device_option.hpp"
#include "dustagg/io/input_error.hpp"
#include "dustagg/tasks/run_stage.hpp"

namespace dustagg::cli {

void add_collide_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("collide", "collide two aggregates head-on and analyse the outcome and energy flows");
  struct Args {
    std::string a, b, out;
    CollisionConfig cfg;
    bool force = false, quiet = false;
    std::string early_end = "off";
    int threads = 0;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("A", a->a, "aggregate file (.agg) of body 1")->required();
  cmd->add_option("B", a->b, "aggregate file of body 2 (default: a second copy of A, independently rotated)");
  cmd->add_option("--velocity", a->cfg.v_imp_m_s, "impact speed (m/s), relative")->required();
  cmd->add_option("--seed", a->cfg.seed, "seed of the random orientations")->capture_default_str();
  cmd->add_option("-o,--output", a->out, "run directory")->required();
  cmd->add_option("--dt", a->cfg.dt, "time step in t_c")->capture_default_str();
  cmd->add_option("--end-coefficient", a->cfg.end_coefficient,
                  "C_end in t_end = C_end (R/r1) (v / 1 m/s)^-1 t_c (paper eq. 8: 6.4e3)")->capture_default_str();
  cmd->add_option("--impact-parameter", a->cfg.impact_parameter_r1, "offset of body 2 along y, in r1")->capture_default_str();
  cmd->add_option("--gap", a->cfg.gap_r1, "initial surface gap in r1")->capture_default_str();
  cmd->add_option("--radius", a->cfg.radius_r1, "nominal R_agg in r1 (default: from the file)");
  cmd->add_option("--sample-every", a->cfg.sample_every, "steps between energetics samples (default: ~2000 per run)");
  a->cfg.snapshots = kCollideSnapshots;
  cmd->add_option("--snapshots", a->cfg.snapshots,
                  "extra .vtp snapshots spread evenly over the run, a movie for ParaView (docs/howto-paraview.md); 0: only "
                  "the initial, maximum-compression and final ones")
      ->capture_default_str();
  cmd->add_option("--snapshot-every", a->cfg.snapshot_every, "steps between extra .vtp snapshots (instead of --snapshots)");
  cmd->add_option("--checkpoint-every", a->cfg.checkpoint_every_s, "wall seconds between checkpoints")->capture_default_str();
  cmd->add_option("--early-end", a->early_end,
                  "off: run to t_end; on: stop once the outcome is settled (docs/collisions.md); shadow: run to t_end "
                  "and record when each rule would have stopped")
      ->capture_default_str();
  cmd->add_option("--threads", a->threads, "OpenMP threads");
  auto device = add_device_option(cmd);
  cmd->add_flag("--force", a->force, "overwrite a finished run or a checkpoint of another run in the directory");
  cmd->add_flag("-q,--quiet", a->quiet, "no progress line");
  cmd->callback([a, device] {
    require_positive(a->cfg.v_imp_m_s, "--velocity");
    require_time_step(a->cfg.dt, "--dt");
    require_positive(a->cfg.end_coefficient, "--end-coefficient");
    require_finite(a->cfg.impact_parameter_r1, "--impact-parameter");
    require_positive(a->cfg.gap_r1, "--gap");
    require_finite(a->cfg.radius_r1, "--radius");
    if (a->cfg.radius_r1 < 0) throw InputError("--radius", "must not be negative");
    if (a->cfg.sample_every < 0 || a->cfg.snapshot_every < 0) throw InputError("--sample-every/--snapshot-every", "must not be negative");
    if (a->cfg.snapshots < 0) throw InputError("--snapshots", "must not be negative");
    try {
      a->cfg.early_end = early_end_from_string(a->early_end);
    } catch (const std::invalid_argument& e) {
      throw InputError("--early-end", e.what());
    }
    set_threads(a->threads);
    a->cfg.progress = !a->quiet;
    // The work is the collide stage (tasks/collide_stage.cpp), which a study's task calls too.
    CollideRequest req{a->a, a->b, a->out, a->cfg, a->force};
    req.device = device->name;
    require_device(device->device());
    if (run_collide(req, stop_on_signals(), stepper_factory(device->device())) == RunStatus::Interrupted)
      std::exit(kInterruptedExit);
  });
}

}  // namespace dustagg::cli
