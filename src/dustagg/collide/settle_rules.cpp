#include "dustagg/collide/settle_rules.hpp"

#include <algorithm>
#include <cmath>

namespace dustagg {

const char* to_string(SettleRule r) {
  switch (r) {
    case SettleRule::TurnedBackJoined: return "turned_back_joined";
    case SettleRule::ApartReceding: return "apart_receding";
    case SettleRule::BoundJoined: return "bound_joined";
  }
  return "?";
}

SettleRules::Fired SettleRules::feed(const SettleSample& s) {
  Fired out;
  const bool joined = s.f_gro >= cfg_.f_stick;
  if (joined) joined_once_ = true;

  // Sticking. A receding stretch of the joined pair starts where d(delta)/dt turns negative; the
  // turn is where it comes back positive with the pair still one cluster.
  if (!joined) {
    t_recede_ = -1;
    t_turn_ = -1;  // the cluster came apart: whatever turn there was did not settle anything
  } else if (have_prev_) {
    if (s.ddelta < 0 && prev_ddelta_ >= 0) t_recede_ = s.t;
    if (s.ddelta > 0 && prev_ddelta_ <= 0 && t_recede_ >= 0 && t_turn_ < 0) {
      t_turn_ = s.t;
      stretch_ = s.t - t_recede_;
    }
  }
  if (!stick_ && t_turn_ >= 0 && joined && s.t - t_turn_ >= std::max(stretch_, cfg_.min_hold)) {
    stick_ = SettleDecision{SettleRule::TurnedBackJoined, s.t, s.f_gro};
    out.stick = stick_;
  }

  // Bouncing: apart (in the cluster sense) after a contact, and receding.
  if (joined_once_ && !joined && s.ddelta < 0) {
    if (t_apart_ < 0) t_apart_ = s.t;
    const double hold = std::max(cfg_.min_hold, cfg_.gap_r1 * cfg_.r1 / std::abs(s.ddelta));
    if (!bounce_ && s.t - t_apart_ >= hold) {
      bounce_ = SettleDecision{SettleRule::ApartReceding, s.t, s.f_gro};
      out.bounce = bounce_;
    }
  } else {
    t_apart_ = -1;
  }
  // Bound: joined, the relative motion's energy far below what the contacts between the bodies
  // bind, and none of those contacts changing (a neck that is being pulled apart loses them).
  const bool bound = bound_enabled_ && joined && s.U_bind > 0 && s.K_agg < cfg_.bound_fraction * s.U_bind &&
                     (t_bound_ < 0 || s.contacts_between == bound_contacts_);
  if (!bound) {
    t_bound_ = -1;
  } else {
    if (t_bound_ < 0) { t_bound_ = s.t; bound_contacts_ = s.contacts_between; }
    if (!bound_ && s.t - t_bound_ >= std::max(cfg_.bound_hold, cfg_.min_hold)) {
      bound_ = SettleDecision{SettleRule::BoundJoined, s.t, s.f_gro};
      out.bound = bound_;
    }
  }
  prev_ddelta_ = s.ddelta;
  have_prev_ = true;
  return out;
}

std::optional<SettleDecision> SettleRules::first() const {
  std::optional<SettleDecision> f;
  // Ties go to the rules in this order (the earlier rules' decisions as before the third rule).
  for (const auto* d : {&stick_, &bounce_, &bound_})
    if (*d && (!f || (*d)->t < f->t)) f = *d;
  return f;
}

namespace {
nlohmann::json decision_json(const std::optional<SettleDecision>& d) {
  if (!d) return nullptr;
  return {static_cast<int>(d->rule), d->t, d->f_gro};
}
std::optional<SettleDecision> decision_from(const nlohmann::json& j) {
  if (j.is_null()) return std::nullopt;
  return SettleDecision{static_cast<SettleRule>(j[0].get<int>()), j[1].get<double>(), j[2].get<double>()};
}
}  // namespace

nlohmann::json SettleRules::state() const {
  return {{"joined_once", joined_once_}, {"t_recede", t_recede_}, {"t_turn", t_turn_},   {"stretch", stretch_},
          {"prev_ddelta", prev_ddelta_}, {"have_prev", have_prev_}, {"t_apart", t_apart_},
          {"stick", decision_json(stick_)}, {"bounce", decision_json(bounce_)},
          {"t_bound", t_bound_}, {"bound_contacts", bound_contacts_}, {"bound", decision_json(bound_)},
          {"bound_enabled", bound_enabled_}};
}

void SettleRules::restore(const nlohmann::json& j) {
  joined_once_ = j.at("joined_once"); t_recede_ = j.at("t_recede"); t_turn_ = j.at("t_turn");
  stretch_ = j.at("stretch"); prev_ddelta_ = j.at("prev_ddelta"); have_prev_ = j.at("have_prev");
  t_apart_ = j.at("t_apart");
  stick_ = decision_from(j.at("stick"));
  bounce_ = decision_from(j.at("bounce"));
  // A checkpoint from before the third rule: the run goes on with the two it began with, so that
  // it ends as it would have uninterrupted.
  bound_enabled_ = j.contains("t_bound") ? j.value("bound_enabled", true) : false;
  t_bound_ = j.value("t_bound", -1.0);
  bound_contacts_ = j.value("bound_contacts", int64_t{0});
  bound_ = j.contains("bound") ? decision_from(j.at("bound")) : std::nullopt;
}

}  // namespace dustagg
