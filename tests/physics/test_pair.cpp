// docs/physics.md Section 10 items 5-7: an isolated pair under the engine's velocity Verlet.
#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <string>
#include <vector>

#include "dustagg/collide/pair_collision.hpp"
#include "helpers.hpp"

namespace {

using namespace dustagg;
using dustagg::tsupport::ice_params;
using dustagg::tsupport::ScopedThreads;

// Two monomers on the x axis at centre distance d, at rest, with their contact already made.
System make_pair(double d, double dt) {
  System sys(ice_params(), dt);
  sys.particles().add({-0.5 * d, 0, 0});
  sys.particles().add({+0.5 * d, 0, 0});
  sys.contacts().add(0, 1, new_contact_state({-1, 0, 0}));  // n_c points from 2 to 1
  sys.initialize();
  return sys;
}

double overlap(const System& sys) {
  return 2 * sys.params().r1 - norm(sys.particles().x[0] - sys.particles().x[1]);
}

TEST(StaticPair, StaysPutAtEquilibrium) {
  ScopedThreads one(1);
  // Item 5: d = 2 r1 - delta0 at rest: drift < 1e-10 delta_c after 1e4 steps (dt = 0.1, the default).
  System sys = make_pair(2 * ice_params().r1 - jkr::kDelta0, 0.1);
  ASSERT_EQ(sys.contacts().size(), 1u);
  const FirstTouchVector<Vec3> x0 = sys.particles().x;
  double drift = 0;
  for (int k = 0; k < 10000; ++k) {
    sys.step();
    for (int i = 0; i < 2; ++i) drift = std::max(drift, norm(sys.particles().x[i] - x0[i]));
  }
  EXPECT_LT(drift, 1e-10);
  EXPECT_EQ(sys.contacts().size(), 1u);
}

TEST(NormalOscillation, PeriodMatchesPairStiffness) {
  ScopedThreads one(1);
  // Item 6: amplitude 0.01 delta_c about delta0; period 2 pi / sqrt(2 k_n) = 4.46396 t_c, rel 0.5%
  // at dt = 0.01. Measured from successive downward crossings of delta0 over about 20 periods.
  const double t_expected = 4.46396;
  const double dt = 0.01;
  System sys = make_pair(2 * ice_params().r1 - (jkr::kDelta0 + 0.01), dt);
  std::vector<double> crossings;
  double prev = overlap(sys) - jkr::kDelta0, dmin = prev, dmax = prev;
  while (sys.time() < 20.5 * t_expected) {
    sys.step();
    const double now = overlap(sys) - jkr::kDelta0;
    dmin = std::min(dmin, now);
    dmax = std::max(dmax, now);
    if (prev > 0 && now <= 0) crossings.push_back(sys.time() - dt * now / (now - prev));
    prev = now;
  }
  ASSERT_GE(crossings.size(), 19u);
  const double period = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  EXPECT_NEAR(period, t_expected, 0.005 * t_expected);
  // The set-up is what item 6 asks for: a small oscillation about delta0.
  EXPECT_NEAR(dmax, 0.01, 1e-4);
  EXPECT_NEAR(dmin, -0.01, 1e-3);
}

// Item 7: v_stick = sqrt(4 E_hys / m1) = 1.934428, v_out = sqrt(v_in^2 - v_stick^2).
constexpr double kVStick = 1.934428;

PairResult collide(double v_in, double dt) {
  ScopedThreads one(1);
  PairOptions opt;
  opt.v_in = v_in;
  opt.dt = dt;
  opt.stick_time = 50;
  return run_pair_collision(opt, ice_params());
}

struct Case { double v_in, dt, tol; };
void PrintTo(const Case& c, std::ostream* os) { *os << "v_in " << c.v_in << ", dt " << c.dt << ", tol " << c.tol; }

class HeadOnCollision : public ::testing::TestWithParam<Case> {};

TEST_P(HeadOnCollision, OutgoingSpeed) {
  // Tolerances of item 7: 2% at dt = 0.005, 0.2% at dt = 0.001, for v_in in {2.5, 3}.
  const Case c = GetParam();
  const PairResult r = collide(c.v_in, c.dt);
  ASSERT_FALSE(r.stuck) << "v_in = " << c.v_in << " is above v_stick";
  const double expected = std::sqrt(c.v_in * c.v_in - kVStick * kVStick);
  EXPECT_NEAR(r.v_out, expected, c.tol * expected) << "v_in = " << c.v_in << ", dt = " << c.dt;
}

TEST_P(HeadOnCollision, BooksClose) {
  // Item 7: K_out + E_dis,n = K_in to integrator accuracy. The make/break force jumps make the
  // integrator error O(dt); the spec allows the same relative error for v_out as above, i.e. 2x that
  // for K_out (K ~ v^2), which is the tolerance used here for |E_tot(end) - E_tot(0)| / K_in.
  const Case c = GetParam();
  const PairResult r = collide(c.v_in, c.dt);
  ASSERT_FALSE(r.stuck);
  EXPECT_LT(r.energy_error_rel, 2 * c.tol) << "v_in = " << c.v_in << ", dt = " << c.dt;
  // Head-on and without spin, only the normal channel may dissipate; nothing stays stored.
  EXPECT_GT(r.final.dissipated.normal, 0.9);
  EXPECT_EQ(r.final.dissipated.slide + r.final.dissipated.roll + r.final.dissipated.twist, 0.0);
  EXPECT_EQ(r.final.elastic.total(), 0.0);
  EXPECT_NEAR(r.final.kinetic() + r.final.dissipated.normal, r.initial.kinetic(), 2 * c.tol * r.initial.kinetic());
}

INSTANTIATE_TEST_SUITE_P(Item7, HeadOnCollision,
                         ::testing::Values(Case{2.5, 0.005, 0.02}, Case{3.0, 0.005, 0.02}, Case{2.5, 0.001, 0.002},
                                           Case{3.0, 0.001, 0.002}),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           const Case& c = info.param;
                           // e.g. vin2p5_dt0p005
                           auto tag = [](double x, int decimals) {
                             std::string s = std::to_string(x);
                             s = s.substr(0, s.find('.') + 1 + decimals);
                             s[s.find('.')] = 'p';
                             return s;
                           };
                           return "vin" + tag(c.v_in, 1) + "_dt" + tag(c.dt, 3);
                         });

TEST(HeadOnCollisionSticking, SticksBelowVStick) {
  // Item 7: sticking below v_stick.
  for (double v_in : {1.0, 1.5, 1.8}) {
    const PairResult r = collide(v_in, 0.005);
    EXPECT_TRUE(r.stuck) << "v_in = " << v_in;
  }
}

}  // namespace
