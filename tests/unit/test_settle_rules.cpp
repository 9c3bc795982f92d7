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
