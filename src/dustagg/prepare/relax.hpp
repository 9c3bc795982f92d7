#pragma once
// Damped relaxation of an open aggregate (docs/physics.md 6.6, A19): the contact law plus the pairwise
// normal damping of Section 4 until the contact count has settled, then fragments are dropped and
// the rigid motion (COM velocity, total angular momentum) is removed.
#include <functional>

#include "dustagg/engine/aggregate.hpp"

namespace dustagg {

struct RelaxOptions {
  double damping = 0.01;        // k_n of Section 4 (Tatsuuma et al. 2019 eq. 5)
  double dt = 0.1;              // t_c
  double sample_every = 100;    // t_c between contact-count samples
  double stable_time = 1e4;     // t_c the contact count must stay constant
  // F_c delta_c: kinetic energy per monomer of the largest component, in its centre-of-mass
  // frame, below which it counts as at rest. A19 suggests 1e-6,
  // but the pairwise normal damping (A3) leaves tangential (rolling) vibrations of ~1e-3 that
  // decay with an e-folding time of ~3e4 t_c, so 1e-6 is only met at the 2e5 t_c cap; 1e-3 is
  // far below every structural energy (E_break = 1.54, E_roll = 11.9). See docs/preparation.md.
  double ke_per_monomer = 1e-3;
  double min_time = 5e3;        // t_c
  double max_time = 2e5;        // t_c (cap)
  // Test-sized settings: the same criterion over times 10x shorter. Not for production inputs.
  static RelaxOptions fast();
};

struct RelaxReport {
  double time = 0;           // t_c relaxed
  bool converged = false;    // false when the cap stopped it
  std::size_t monomers_before = 0, monomers_after = 0;  // after = largest component kept
  std::size_t contacts_before = 0, contacts_after = 0;
  double ke_per_monomer = 0;  // at the stop (largest component, its COM frame)
  StepTimers timers;          // where the time went (the criterion's checks count as analysis)
  bool interrupted = false;   // stopped by RelaxHooks::stop (a checkpoint was written)
};

struct RelaxProgress { double time; std::size_t contacts; double ke_per_monomer; double stable_for; };
using RelaxCallback = std::function<void(const RelaxProgress&)>;

// Where the stop criterion stands: the contact count at the last sample and when it last changed.
struct RelaxCursor {
  int64_t last_count = -1;  // -1: not sampled yet (the count of the starting state)
  double last_change = 0;
};
// Checkpoints of a long relaxation. `stop` is polled every kRelaxStopPoll steps; when it says so,
// `checkpoint` gets the state and relax_aggregate returns with `interrupted` set (agg is then
// unspecified).
// `checkpoint` is also offered the state after every sample (stopping = false; it may ignore it).
// With `resume`, the relaxation continues that state (from a checkpoint; moved from) instead of
// starting from agg.
// `backend` steps the relaxation (engine/stepper.hpp; empty: the CPU engine): the relaxation
// measures and checkpoints it through the Stepper views only.
struct RelaxHooks {
  std::function<bool()> stop;
  std::function<void(const Stepper&, const RelaxCursor&, bool stopping)> checkpoint;
  System* resume = nullptr;
  RelaxCursor cursor;
  StepperFactory backend;
};
inline constexpr int64_t kRelaxStopPoll = 100;

// Relaxes agg in place (open boundaries). params.damping is overridden by opt.damping.
RelaxReport relax_aggregate(Aggregate& agg, ContactParams params, const RelaxOptions& opt,
                            const RelaxCallback& progress = {}, RelaxHooks* hooks = nullptr);

// Subtracts the centre-of-mass velocity and the rigid rotation carrying the total angular
// momentum about the centre of mass (sum of m x*v + I1 omega), so both vanish.
void remove_rigid_motion(Aggregate& agg, double I1);

}  // namespace dustagg
