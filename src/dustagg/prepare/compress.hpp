#pragma once
// Compression of an aggregate in a cubic periodic box whose side shrinks at a constant strain
// rate (docs/physics.md 6; Kataoka et al. 2013, Tatsuuma et al. 2023): L(t) = L_s exp(-C_v (t - t_s)),
// particle coordinates are not rescaled, the aggregate is squeezed by its own images through the
// faces, and the relaxation damping of Section 4 is on (A4).
#include <cstdint>
#include <functional>
#include <vector>

#include "dustagg/engine/aggregate.hpp"

namespace dustagg {

// Default C_v in 1/t_c. The spec's 3e-7 (A4) costs ~7e7 steps for 16384 monomers; this value
// passed the quasi-static check of 6.2 (rate vs rate/3) as measured in docs/preparation.md.
inline constexpr double kDefaultStrainRate = 1e-5;

struct CompressOptions {
  std::vector<double> targets;           // filling factors to snapshot at, ascending, < 0.74
  double strain_rate = kDefaultStrainRate;  // C_v, 1/t_c
  double damping = 0.01;                 // k_n of Section 4
  double dt = 0.1;                       // t_c
  // 6.2 optimisation: until the aggregate first touches an image nothing physical happens, so the
  // box jumps (geometrically, no dynamics) to just above the side of that first touch.
  bool fast_approach = true;
  double log_every = 100;                // t_c between log rows
  double hold_time = 0;                  // optional (6.4): t_c held at fixed L before each snapshot
};

struct CompressRow {
  int64_t step;
  double time;               // t_c since the start of the compression (cumulative across resumes)
  double phi, L;             // filling factor, cell side (code units)
  double pressure;           // virial pressure of 6.4, F_c / delta_c^2 (kinetic + contacts)
  double pressure_contacts;  // its contact part alone
  double mean_coordination;  // 2 N_c / N
  std::size_t contacts;
  double kinetic, elastic, dissipated_damp, dissipated_total;  // F_c delta_c
};

struct CompressProgress {
  double time, phi, L;
  double remaining_time;     // t_c of dynamics left to the last target (holds included)
  double time_done;          // t_c of dynamics done in this call
};

// Where a compression stands between two steps, so that a checkpoint continues it exactly.
struct CompressCursor {
  std::size_t next = 0;    // index (in the sorted targets) of the target being approached or held
  double L_start = 0;      // L_s of the current approach
  int64_t k = 0;           // steps into it: L = L_s exp(-C_v dt k)
  int64_t held = -1;       // steps of the hold at target `next` done; -1 while approaching
};

struct CompressCallbacks {
  std::function<void(const CompressRow&)> log;
  std::function<void(double target, const Stepper&)> snapshot;  // at each target (box at L_target)
  std::function<void(const CompressProgress&)> progress;        // once per log row
  // Once per log row (stopping = false; may ignore) and when `stop` asks for it (stopping = true).
  std::function<void(const Stepper&, const CompressCursor&, bool stopping)> checkpoint;
  // Polled every kCompressStopPoll steps at most (and at every log row).
  std::function<bool()> stop;
  // What steps the compression (engine/stepper.hpp; empty: the CPU engine). The compression
  // measures and checkpoints it through the Stepper views only, and moves the box through
  // Stepper::run_with_box, so a GPU backend keeps the state on the device between log rows.
  StepperFactory backend;
};
inline constexpr int64_t kCompressStopPoll = 100;

// The initial periodic box of 6.1 for an open aggregate: L0 = max extent + 2 r1, enlarged by 1%
// until no non-bonded minimum-image pair touches; the aggregate is translated into [0, L0)^3.
Aggregate make_initial_cell(const Aggregate& agg, double r1);

// The side L <= cell.box.L at which the aggregate first touches one of its own images (just
// above it), solved exactly as a ballistic approach per image shift (docs/physics.md 5.2).
double first_image_contact_side(const Aggregate& cell, double r1);

// Number of pairs closer than 2 r1 in the periodic box of side L that are not contacts of cell.
std::size_t new_touching_pairs(const Aggregate& cell, double L, double r1);

// Runs the compression from cell (periodic, at rest or continuing) through all targets.
// start_time / start_step continue the clock of a resumed cell. Returns where the time went.
StepTimers compress_cell(Aggregate cell, const ContactParams& params, const CompressOptions& opt,
                   const CompressCallbacks& cb, double start_time = 0, int64_t start_step = 0,
                   bool* interrupted = nullptr);
// Continues a compression from a checkpoint's state (moved from) and cursor (no log row at the
// start: the run that wrote the checkpoint has written it). Both return with `interrupted` when
// `stop` said so.
StepTimers continue_compression(System& sys, const CompressOptions& opt, const CompressCallbacks& cb, CompressCursor cur,
                                bool* interrupted = nullptr);

// Tatsuuma et al. (2023) compressive strength, docs/physics.md 6.4: E_roll / r1^3 (1/phi - 1/phi_max)^-3
// (in the units E_roll and r1 are given in).
double compressive_strength(double phi, double E_roll, double r1);
// Arakawa et al. (2019) mean coordination of compressed BCCAs, 2 + 9.38 phi^1.62 (6.4).
double arakawa_coordination(double phi);

}  // namespace dustagg
