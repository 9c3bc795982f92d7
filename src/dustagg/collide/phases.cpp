#include "dustagg/collide/phases.hpp"

namespace dustagg {

PhaseEvent PhaseTracker::feed(double t, double delta_agg, double ddelta_agg, double K_agg, int64_t contacts_between) {
  if (!contacted()) {
    if (contacts_between == 0) return PhaseEvent::None;
    t_contact_ = t;
    delta_max_ = delta_agg;
    t_mc_ = t;
    return PhaseEvent::Contact;
  }
  if (delta_agg > delta_max_) {
    // A deeper compression supersedes the earlier maximum and the phases after it.
    delta_max_ = delta_agg;
    t_mc_ = t;
    t_K_ = -1; K_max_ = -1; t_ret_ = -1;
    return PhaseEvent::NewMaxCompression;
  }
  if (returned()) return PhaseEvent::None;
  if (t > t_mc_ && ddelta_agg > 0) { t_ret_ = t; return PhaseEvent::Return; }
  if (K_agg > K_max_) { K_max_ = K_agg; t_K_ = t; return PhaseEvent::NewMaxPullK; }
  return PhaseEvent::None;
}

}  // namespace dustagg
