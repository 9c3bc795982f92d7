#pragma once
// One collision of two aggregates, end to end (PHYSICS.md 7, 8.1, 8.5, 8.6): placement, the run to
// t_end with energetics sampled along the way, phase detection, per-monomer dissipation maps,
// outcome, and every output in the run directory, written atomically. Checkpoints periodically
// and when asked to stop, and resumes bit for bit.
#include <atomic>
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "dustagg/engine/stepper.hpp"
#include "dustagg/io/aggregate_file.hpp"

namespace dustagg {

// Off: run to t_end. On: stop at the first sample where a settle rule fires (collide/settle_rules).
// Shadow: run to t_end and record when and with what outcome each rule would have stopped.
enum class EarlyEnd { Off, On, Shadow };
const char* to_string(EarlyEnd e);
EarlyEnd early_end_from_string(const std::string& s);  // throws std::invalid_argument

struct CollisionConfig {
  double v_imp_m_s = 1.0;
  uint64_t seed = 1;
  double dt = 0.1;                 // t_c
  double end_coefficient = 6.4e3;  // C_end of t_end = C_end (R/r1) (v / 1 m/s)^-1 t_c (A2)
  double footnote_factor = 3.85;   // the outcome is also recorded at t_end / this factor (A2)
  double impact_parameter_r1 = 0;  // offset collisions
  double gap_r1 = 1.0;             // initial surface gap (A7)
  double radius_r1 = 0;            // nominal R_agg; 0: from the file, or measured
  int64_t sample_every = 0;        // steps between energetics samples; 0: ~2000 samples per run
  int64_t snapshot_every = 0;      // steps between extra .vtp snapshots; 0: none
  double checkpoint_every_s = 600; // wall seconds between checkpoints
  EarlyEnd early_end = EarlyEnd::Off;  // settled-outcome early ends (docs/collisions.md)
  bool progress = true;
};

enum class RunStatus { Finished, Interrupted };

struct CollisionInputs {
  AggregateFile a, b;
  std::string path_a, path_b;
};

// Runs (or resumes, when DIR holds a matching checkpoint) and writes DIR/summary.json etc.
RunStatus run_collision(const CollisionConfig& cfg, const CollisionInputs& in, const std::string& dir,
                        const std::atomic<bool>& stop_requested, const StepperFactory& backend = {});
// `backend`: what steps the collision (engine/stepper.hpp); the driver measures, samples and
// checkpoints the run through the Stepper views only, so any backend runs it and a checkpoint
// written on one continues on another. `collide --device gpu` passes the CUDA backend, the tests
// the reference stepper.

// The identity of a run: what must match for a checkpoint or an existing directory to be reused.
nlohmann::json collision_identity(const CollisionConfig& cfg, const CollisionInputs& in);

}  // namespace dustagg
