#pragma once
// Settled outcomes (docs/collisions.md, "Early ends"): two rules, fed one energetics sample at a
// time, that say when a collision's outcome can no longer change, so that the run may stop there
// (`--early-end on`) or record when it could have (`shadow`). Pure: plain values in and out, no
// System, so that the rules are tested on synthetic time series (tests/unit/test_settle_rules.cpp).
//
//   turned_back_joined  (sticking) the bodies, still one cluster, stopped receding and came back
//                       towards each other, and stayed one cluster for as long again as the
//                       stretching that preceded the turn took.
//   apart_receding      (bouncing) the largest cluster is below the sticking criterion and the
//                       bodies recede, continuously for the time the current receding speed
//                       needs to open a gap of `gap_r1` monomer radii (whatever was transferred).
//   bound_joined        (sticking) the bodies, one cluster, move relative to each other with a
//                       kinetic energy K_agg below `bound_fraction` of the binding energy of the
//                       contacts between them (U_bind), and the number of contacts between
//                       them unchanged, continuously for `bound_hold`: the slow joined
//                       recessions that never turn back within t_end. A run resumed from a state
//                       written before this rule existed goes on without it (as it began).
#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace dustagg {

// Code units throughout (t_c, delta_c).
struct SettleSample {
  double t = 0;
  double ddelta = 0;  // d(delta_agg)/dt: > 0 approaching, < 0 receding
  double f_gro = 0;   // growth efficiency of the largest cluster now (docs/physics.md 8.1)
  double K_agg = 0;   // kinetic energy of the bodies' relative motion (docs/physics.md 8.6)
  double U_bind = 0;  // contacts between the bodies x E_break (0: bound_joined never fires)
  int64_t contacts_between = 0;
};

struct SettleConfig {
  double f_stick = 0.5;   // sticking criterion on f_gro (the outcome's own threshold)
  double r1 = 1;          // monomer radius, code units
  double gap_r1 = 2.0;    // gap the receding bodies must open before a bounce is settled
  double min_hold = 0;    // shortest wait of either rule (code time); 0: one sample
  double bound_fraction = 0.1;  // bound_joined: K_agg below this fraction of U_bind ...
  double bound_hold = 0;        // ... for this long (code time; the driver: 0.1 t_end)
};

enum class SettleRule { TurnedBackJoined, ApartReceding, BoundJoined };
const char* to_string(SettleRule r);

struct SettleDecision {
  SettleRule rule;
  double t = 0;       // the sample at which the rule fired
  double f_gro = 0;   // f_gro there
  bool sticks() const { return rule != SettleRule::ApartReceding; }
};

class SettleRules {
 public:
  explicit SettleRules(const SettleConfig& cfg = {}) : cfg_(cfg) {}

  // Feeds one sample (in time order). Returns, once per rule, the sample at which that rule
  // fires; both rules keep being evaluated, so that shadow runs can record either.
  struct Fired {
    std::optional<SettleDecision> stick, bounce, bound;  // turned_back_joined, apart_receding, bound_joined
    bool any() const { return stick || bounce || bound; }
  };
  Fired feed(const SettleSample& s);

  const std::optional<SettleDecision>& stick() const { return stick_; }
  const std::optional<SettleDecision>& bounce() const { return bounce_; }
  const std::optional<SettleDecision>& bound() const { return bound_; }
  // The first rule that fired (what `--early-end on` stops at), if any.
  std::optional<SettleDecision> first() const;

  // State, for checkpoints.
  nlohmann::json state() const;
  void restore(const nlohmann::json& j);

 private:
  SettleConfig cfg_;
  bool joined_once_ = false;   // the bodies have formed one cluster (contact)
  double t_recede_ = -1;       // start of the current receding stretch while joined (-1: none)
  double t_turn_ = -1;         // turned back while joined; -1: not armed
  double stretch_ = 0;         // duration of the stretch before that turn
  double prev_ddelta_ = 0;
  bool have_prev_ = false;
  double t_apart_ = -1;        // start of the current apart-and-receding stretch (-1: none)
  double t_bound_ = -1;        // start of the current bound stretch (-1: none)
  int64_t bound_contacts_ = 0; // contacts between the bodies over it
  bool bound_enabled_ = true;  // false for a run that began before the rule existed
  std::optional<SettleDecision> stick_, bounce_, bound_;
};

}  // namespace dustagg
