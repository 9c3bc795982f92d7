#pragma once
// One collision of two aggregates, end to end (docs/physics.md 7, 8.1, 8.5, 8.6): placement, the run to
// t_end with energetics sampled along the way, phase detection, per-monomer dissipation maps,
// outcome, and every output in the run directory, written atomically. Checkpoints periodically
// and when asked to stop, and resumes bit for bit. The caller steers and watches it through
// callbacks, as the compression's (prepare/compress.hpp).
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "dustagg/collide/phases.hpp"
#include "dustagg/collide/run_summary.hpp"
#include "dustagg/collide/settle_rules.hpp"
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
  int64_t snapshot_every = 0;      // steps between extra .vtp snapshots; 0: `snapshots` decides
  int64_t snapshots = 0;           // extra .vtp snapshots spread evenly over the run; 0: none
  double checkpoint_every_s = 600; // wall seconds between checkpoints
  EarlyEnd early_end = EarlyEnd::Off;  // settled-outcome early ends (docs/collisions.md)
  // The progress line and the resume/interruption notes, which the collide stage and the Python
  // bindings hook in (tasks/console.hpp show_collision_progress); the driver prints nothing.
  bool progress = true;
};

// The extra snapshots `dustagg collide` writes unless told otherwise: a movie's worth
// (docs/howto-paraview.md gives the sizes). Studies and the library default to none.
inline constexpr int64_t kCollideSnapshots = 50;

enum class RunStatus { Finished, Interrupted };

struct CollisionInputs {
  AggregateFile a, b;
  std::string path_a, path_b;
};

// Where a collision stands, for whoever watches it (times in seconds).
struct CollisionProgress {
  int64_t step = 0, n_steps = 0;  // steps done in all, and to t_end
  double t_s = 0, t_end_s = 0;
  int64_t steps_this_call = 0;     // stepped since this call began stepping (a resumed run: since its checkpoint)
  double wall_this_call_s = 0;     // wall seconds since then
};

// What happened at a sample besides the sample itself: a phase boundary of the tracker
// (collide/phases.hpp) and the settle rules that fired there (collide/settle_rules.hpp).
struct CollisionEvent {
  PhaseEvent phase = PhaseEvent::None;
  SettleRules::Fired fired;
  bool ends_run = false;  // --early-end on, and a rule fired: this sample is the run's last
};

// How the caller steers and watches a collision. Every member may be empty. The driver prints
// nothing itself: the commands' progress line and notes are these hooks (tasks/console.hpp
// show_collision_progress), and a test can watch a run or stop it at a chosen sample with them.
struct CollisionCallbacks {
  // Asked before each stretch of steps (the steps up to the next sample, snapshot or footnote
  // time); true: the driver writes a checkpoint and returns Interrupted.
  std::function<bool()> stop;
  // What steps the collision (engine/stepper.hpp; empty: the CPU engine). The driver measures,
  // samples and checkpoints the run through the Stepper views only, so any backend runs it and a
  // checkpoint written on one continues on another. `collide --device gpu` passes the CUDA
  // backend, the tests the reference stepper.
  StepperFactory backend;
  // A checkpoint of the directory is continued (its file, where it stands), before any step.
  std::function<void(const std::string& checkpoint, const CollisionProgress&)> resumed;
  // After each energetics sample is recorded: its series row (code units, the columns of
  // collide/run_summary.hpp) and the state it was measured on. Then `event`, if anything happened.
  std::function<void(const SeriesRow&, const Stepper&)> sample;
  std::function<void(const CollisionEvent&, const Stepper&)> event;
  // After each checkpoint is written: periodic ones (stopping = false) and the one of a stop
  // (stopping = true; the driver returns Interrupted next).
  std::function<void(const Stepper&, bool stopping)> checkpoint;
  // After each stretch of steps and what the driver did at its end (sample, snapshot, checkpoint),
  // but for the sample that ends a run early.
  std::function<void(const CollisionProgress&)> progress;
};

// Runs (or resumes, when DIR holds a matching checkpoint) and writes DIR/summary.json etc.
RunStatus run_collision(const CollisionConfig& cfg, const CollisionInputs& in, const std::string& dir,
                        const CollisionCallbacks& cb);
// The same, stopped by a flag (as the signal handler sets it) and stepped by `backend`, watched by
// nobody.
RunStatus run_collision(const CollisionConfig& cfg, const CollisionInputs& in, const std::string& dir,
                        const std::atomic<bool>& stop_requested, const StepperFactory& backend = {});

// The identity of a run: what must match for a checkpoint or an existing directory to be reused.
// Its snapshot_every is the interval the run uses (`snapshots` turned into steps).
nlohmann::json collision_identity(const CollisionConfig& cfg, const CollisionInputs& in);

}  // namespace dustagg
