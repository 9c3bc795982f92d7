#pragma once
// Phase boundaries of a collision (docs/physics.md 8.6, A11), found online from successive samples so
// that the same logic can take per-monomer snapshots at the boundaries during the run:
//   contact  first sample with contacts between the bodies
//   mc       maximum delta_agg after contact (end of compression)
//   ret      first sample after mc with d(delta_agg)/dt > 0 (return to compression)
//   K        maximum K_agg on [mc, ret] (end of the transition phase)
#include <cstdint>

namespace dustagg {

enum class PhaseEvent { None, Contact, NewMaxCompression, NewMaxPullK, Return };

struct PhaseTracker {
  // Feeds one sample; reports the event it caused (at most one per sample).
  PhaseEvent feed(double t, double delta_agg, double ddelta_agg, double K_agg, int64_t contacts_between);

  bool contacted() const { return t_contact_ >= 0; }
  double t_contact() const { return t_contact_; }
  double t_mc() const { return t_mc_; }
  double t_K() const { return t_K_; }
  double t_ret() const { return t_ret_; }
  double delta_max() const { return delta_max_; }
  double K_pull_max() const { return K_max_; }
  bool returned() const { return t_ret_ >= 0; }

  // State (public so that checkpoints can store it).
  double t_contact_ = -1, t_mc_ = -1, t_K_ = -1, t_ret_ = -1;
  double delta_max_ = -1e300, K_max_ = -1;
};

}  // namespace dustagg
