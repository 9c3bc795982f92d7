// The early-end rules on synthetic time series (issue 16): what each rule concludes and when,
// with the times worked out by hand from the series below (sample spacing 1, r1 = 1, gap 2 r1).
#include <gtest/gtest.h>

#include <functional>
#include <vector>

#include "dustagg/collide/settle_rules.hpp"

using namespace dustagg;

namespace {

struct Series {
  std::function<double(double)> ddelta, f_gro;
};

SettleRules run(const Series& s, double t_max, SettleConfig cfg = {}) {
  cfg.r1 = 1;
  SettleRules r(cfg);
  for (double t = 0; t <= t_max; t += 1) r.feed({t, s.ddelta(t), s.f_gro(t)});
  return r;
}

// Contact at t = 2 (the bodies form one cluster), maximum compression at t = 10.
double approach_then(double t, double after) { return t < 10 ? 1.0 : after; }

}  // namespace

// Joined from contact on; recedes from t = 10 to t = 30 (a 20-long stretch), then comes back.
// The turn is at t = 30 (first sample with ddelta > 0); the rule waits as long again: t = 50.
TEST(SettleRules, PairThatTurnsBackJoinedSticksAfterAsLongAgainAsItStretched) {
  const Series s{[](double t) { return t < 10 ? 1.0 : (t < 30 ? -0.3 : 0.2); },
                 [](double t) { return t < 2 ? 0.0 : 1.0; }};
  const SettleRules r = run(s, 200);
  ASSERT_TRUE(r.stick().has_value());
  EXPECT_EQ(r.stick()->t, 50.0);
  EXPECT_EQ(r.stick()->f_gro, 1.0);
  EXPECT_FALSE(r.bounce().has_value());
  ASSERT_TRUE(r.first().has_value());
  EXPECT_TRUE(r.first()->sticks());
}

// Stays one cluster while receding for a long time (t = 10 ... 400: no turn), then the neck
// snaps at t = 400 and the bodies recede at 0.5: the sticking rule never fires, the bouncing rule
// fires once the gap of 2 r1 has had time to open, 2 / 0.5 = 4 after the snap.
TEST(SettleRules, LongStretchThenSnapIsABounceNotAStick) {
  const Series s{[](double t) { return approach_then(t, -0.5); },
                 [](double t) { return t < 2 || t >= 400 ? 0.0 : 1.0; }};
  const SettleRules r = run(s, 600);
  EXPECT_FALSE(r.stick().has_value());
  ASSERT_TRUE(r.bounce().has_value());
  EXPECT_EQ(r.bounce()->t, 404.0);
  EXPECT_FALSE(r.first()->sticks());
}

// A long stretch whose d(delta)/dt flicks positive for one sample at t = 200 (internal vibration,
// not a return) and which snaps at t = 300: the flicker arms the sticking rule with a stretch of
// 190 (from t = 10), so it could fire only at t = 390; the snap disarms it first, and the bounce is
// settled 2 / 0.5 = 4 after the snap. A rule that fired at the turn, or waited less than 100, fails.
TEST(SettleRules, FalseTurnDuringALongStretchIsCoveredByTheWait) {
  const Series s{[](double t) { return t < 10 ? 1.0 : (t == 200 ? 0.3 : -0.5); },
                 [](double t) { return t < 2 || t >= 300 ? 0.0 : 1.0; }};
  const auto first = run(s, 600).first();
  ASSERT_TRUE(first.has_value());
  EXPECT_EQ(first->rule, SettleRule::ApartReceding);  // a stick fired at the flicker would come first
  EXPECT_EQ(first->t, 304.0);
}

// A bounce that leaves monomers on the other body: contacts between the bodies remain for ever
// (the old --stop-when-separated never fired), but the largest cluster is below the criterion.
// Separation at t = 25, receding at 0.1: hold 20, so t = 45, with the transferred f_gro.
TEST(SettleRules, BounceWithTransferredMonomersEndsWithItsSmallGrowthEfficiency) {
  const Series s{[](double t) { return approach_then(t, -0.1); },
                 [](double t) { return t < 2 ? 0.0 : (t < 25 ? 1.0 : 0.02); }};
  const SettleRules r = run(s, 300);
  EXPECT_FALSE(r.stick().has_value());
  ASSERT_TRUE(r.bounce().has_value());
  EXPECT_EQ(r.bounce()->t, 45.0);
  EXPECT_DOUBLE_EQ(r.bounce()->f_gro, 0.02);
}

// Turns back joined at t = 30 but snaps during the wait (t = 40 < 50): no sticking decision;
// the snap then settles a bounce (receding at 0.25 from t = 60: hold 8).
TEST(SettleRules, SnapDuringTheWaitDisarmsTheStickingRule) {
  const Series s{[](double t) { return t < 10 ? 1.0 : (t < 30 ? -0.3 : (t < 60 ? 0.2 : -0.25)); },
                 [](double t) { return t < 2 || t >= 40 ? 0.0 : 1.0; }};
  const SettleRules r = run(s, 300);
  EXPECT_FALSE(r.stick().has_value());
  ASSERT_TRUE(r.bounce().has_value());
  EXPECT_EQ(r.bounce()->t, 68.0);
}

// Apart but approaching (before contact, or a fragment coming back) settles nothing; receding
// that is interrupted restarts the wait.
TEST(SettleRules, ApproachingOrInterruptedRecessionDoesNotSettleABounce) {
  const Series before{[](double) { return 1.0; }, [](double) { return 0.0; }};
  EXPECT_FALSE(run(before, 100).first().has_value());
  // Separated at t = 20 receding at 0.1 (hold 20) but approaching again at t = 30 only: restart at 31.
  const Series wobble{[](double t) { return t < 10 ? 1.0 : (t == 30 ? 0.05 : -0.1); },
                      [](double t) { return t < 2 || t >= 20 ? 0.0 : 1.0; }};
  const SettleRules r = run(wobble, 200);
  ASSERT_TRUE(r.bounce().has_value());
  EXPECT_EQ(r.bounce()->t, 51.0);
}

TEST(SettleRules, MinimumHoldAppliesToBothRules) {
  SettleConfig cfg;
  cfg.min_hold = 100;
  const Series stick{[](double t) { return t < 10 ? 1.0 : (t < 30 ? -0.3 : 0.2); },
                     [](double t) { return t < 2 ? 0.0 : 1.0; }};
  EXPECT_EQ(run(stick, 300, cfg).stick()->t, 130.0);
  const Series bounce{[](double t) { return approach_then(t, -0.5); },
                      [](double t) { return t < 2 || t >= 50 ? 0.0 : 1.0; }};
  EXPECT_EQ(run(bounce, 300, cfg).bounce()->t, 150.0);
}

// A checkpoint mid-series (state, restore) continues to the same decisions.
TEST(SettleRules, StateRoundTripContinuesIdentically) {
  const Series s{[](double t) { return t < 10 ? 1.0 : (t < 30 ? -0.3 : 0.2); },
                 [](double t) { return t < 2 ? 0.0 : 1.0; }};
  SettleConfig cfg;
  SettleRules a(cfg);
  for (double t = 0; t <= 35; t += 1) a.feed({t, s.ddelta(t), s.f_gro(t)});
  SettleRules b(cfg);
  b.restore(nlohmann::json::parse(a.state().dump()));
  for (double t = 36; t <= 100; t += 1) { a.feed({t, s.ddelta(t), s.f_gro(t)}); b.feed({t, s.ddelta(t), s.f_gro(t)}); }
  ASSERT_TRUE(a.stick() && b.stick());
  EXPECT_EQ(a.stick()->t, b.stick()->t);
}

namespace {
// The energetics of a joined pair for bound_joined: K_agg(t), contacts between the bodies(t);
// U_bind = contacts x 1 (E_break = 1).
struct Bound {
  std::function<double(double)> ddelta, f_gro, K;
  std::function<int64_t(double)> contacts;
};
SettleRules run_bound(const Bound& s, double t_max, double hold) {
  SettleConfig cfg;
  cfg.r1 = 1;
  cfg.bound_hold = hold;
  SettleRules r(cfg);
  for (double t = 0; t <= t_max; t += 1) {
    const int64_t c = s.contacts(t);
    r.feed({t, s.ddelta(t), s.f_gro(t), s.K(t), static_cast<double>(c), c});
  }
  return r;
}
}  // namespace

// A slow joined recession (the three campaign sticks that ran to t_end): the bodies keep
// receding at a crawl and never turn back, with K_agg far below U_bind and the 10 contacts of the
// neck unchanged. K_agg drops from 5 to 0.05, below 0.1 U_bind = 1, at t = 20: bound_joined
// fires at 20 + hold 50 = 70; turned_back_joined never does.
TEST(SettleRules, SlowJoinedRecessionIsBound) {
  const Bound s{[](double t) { return t < 10 ? 1.0 : -0.01; }, [](double t) { return t < 2 ? 0.0 : 1.0; },
                [](double t) { return t < 20 ? 5.0 : 0.05; }, [](double t) { return t < 2 ? int64_t{0} : int64_t{10}; }};
  const SettleRules r = run_bound(s, 300, 50);
  EXPECT_FALSE(r.stick().has_value());
  EXPECT_FALSE(r.bounce().has_value());
  ASSERT_TRUE(r.bound().has_value());
  EXPECT_EQ(r.bound()->t, 70.0);
  EXPECT_TRUE(r.first()->sticks());
  EXPECT_EQ(r.first()->rule, SettleRule::BoundJoined);
}

// A neck being pulled apart: slow, K_agg small, but a contact between the bodies breaks every 20
// samples, each restarting the wait (hold 30), until the last one goes at t = 100 and the bodies
// are apart: never bound; the bounce is settled instead (receding at 0.5: hold 4 after t = 100).
TEST(SettleRules, NeckLosingContactsIsNotBound) {
  const Bound s{[](double t) { return t < 10 ? 1.0 : -0.5; }, [](double t) { return t < 2 || t >= 100 ? (t < 2 ? 0.0 : 0.01) : 1.0; },
                [](double) { return 0.05; },
                [](double t) { return t < 2 ? int64_t{0} : std::max<int64_t>(0, 5 - static_cast<int64_t>((t - 2) / 20)); }};
  const SettleRules r = run_bound(s, 300, 30);
  EXPECT_FALSE(r.bound().has_value());
  ASSERT_TRUE(r.bounce().has_value());
  EXPECT_EQ(r.bounce()->t, 104.0);
  EXPECT_EQ(r.first()->rule, SettleRule::ApartReceding);
}

// Joined but moving with K_agg of half the binding energy: not bound, however long it lasts.
TEST(SettleRules, EnergeticJoinedPairIsNotBound) {
  const Bound s{[](double t) { return t < 10 ? 1.0 : -0.2; }, [](double t) { return t < 2 ? 0.0 : 1.0; },
                [](double) { return 5.0; }, [](double t) { return t < 2 ? int64_t{0} : int64_t{10}; }};
  EXPECT_FALSE(run_bound(s, 300, 10).bound().has_value());
}

// bound_joined's place in a checkpoint: restored mid-wait, it fires where an uninterrupted run
// does; a state written before the rule existed (no bound keys) goes on without it, as the run
// began, and keeps it off through later checkpoints.
TEST(SettleRules, BoundStateRoundTrip) {
  SettleConfig cfg;
  cfg.r1 = 1;
  cfg.bound_hold = 50;
  auto sample = [](double t) {
    return SettleSample{t, t < 10 ? 1.0 : -0.01, t < 2 ? 0.0 : 1.0, t < 20 ? 5.0 : 0.05, t < 2 ? 0.0 : 10.0, t < 2 ? 0 : 10};
  };
  SettleRules a(cfg), b(cfg), old(cfg);
  for (double t = 0; t <= 40; t += 1) a.feed(sample(t));
  b.restore(nlohmann::json::parse(a.state().dump()));
  nlohmann::json before_rule = a.state();
  for (const char* k : {"t_bound", "bound_contacts", "bound"}) before_rule.erase(k);
  old.restore(before_rule);
  for (double t = 41; t <= 200; t += 1) { a.feed(sample(t)); b.feed(sample(t)); old.feed(sample(t)); }
  ASSERT_TRUE(a.bound() && b.bound());
  EXPECT_EQ(a.bound()->t, 70.0);
  EXPECT_EQ(b.bound()->t, 70.0);
  EXPECT_FALSE(old.bound().has_value());
  SettleRules again(cfg);
  again.restore(nlohmann::json::parse(old.state().dump()));
  for (double t = 201; t <= 300; t += 1) again.feed(sample(t));
  EXPECT_FALSE(again.bound().has_value());
}
