// Results do not depend on the thread count: 1, 2, 3, 5 and 8 threads (more than this machine's
// cores is fine: each run is forced parallel, so every team size really runs its parts, border
// sums and per-part event lists) give the same bits, for a collision with breaking and creation
// and for a periodic damped compression with moving boundaries.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "bitwise.hpp"
#include "dustagg/engine/thread_budget.hpp"
#include "helpers.hpp"

namespace {

using namespace dustagg;
using tsupport::ScopedThreads;

constexpr int kThreadCounts[] = {2, 3, 5, 8};

System compressed_cell_after(int steps) {
  System sys = tsupport::damped_periodic_cell();
  sys.set_parallel_min(0);
  const double L1 = sys.box().L, rate = 2e-3;
  for (int k = 1; k <= steps; ++k) {
    const double L = L1 * std::exp(-rate * 0.1 * k);
    sys.set_box(L, -rate * L);
    sys.step();
  }
  return sys;
}

TEST(ThreadCounts, CollisionWithBreakingAndCreation) {
  auto run_with = [](int threads) {
    ScopedThreads t(threads);
    System sys = tsupport::bcca_collision(6, 40.0);
    sys.set_parallel_min(0);
    sys.run(1000);
    return sys;
  };
  const System one = run_with(1);
  ASSERT_GT(one.counters().contacts_made, 30);
  ASSERT_GT(one.counters().contacts_broken, 30);
  for (const int threads : kThreadCounts) {
    SCOPED_TRACE(threads);
    tsupport::expect_same_state(one, run_with(threads));
  }
}

// initialize() on a team moves the particle and contact arrays into memory the parts write first
// (engine/first_touch.hpp): fresh memory, the same contents, the same run after it.
TEST(ThreadCounts, PlacingTheArraysOnTheTeamChangesNoBit) {
  auto run_with = [](int threads, bool* moved) {
    ScopedThreads t(threads);
    System sys = tsupport::bcca_collision(6, 40.0);
    sys.set_parallel_min(0);
    const Particles before = sys.particles();
    const ContactTable contacts_before = sys.contacts();
    const Vec3* x = sys.particles().x.data();
    const auto* pair = sys.contacts().pair.data();
    sys.initialize();
    if (moved) *moved = sys.particles().x.data() != x && sys.contacts().pair.data() != pair;
    EXPECT_TRUE(tsupport::same_bits(sys.particles().x, before.x));
    EXPECT_TRUE(tsupport::same_bits(sys.particles().v, before.v));
    EXPECT_TRUE(tsupport::same_bits(sys.particles().id, before.id));
    EXPECT_TRUE(tsupport::same_bits(sys.contacts().pair, contacts_before.pair));
    // (initialize's contact phase updates the states and loads: compared after the run, below.)
    sys.run(300);
    return sys;
  };
  bool moved_on_one = true, moved_on_three = false;
  const System one = run_with(1, &moved_on_one);
  EXPECT_FALSE(moved_on_one);  // one thread: already where that thread wrote it
  const System three = run_with(3, &moved_on_three);
  EXPECT_TRUE(moved_on_three);
  tsupport::expect_same_state(one, three);
}

TEST(ThreadCounts, PeriodicDampedCompression) {
  auto run_with = [](int threads) {
    ScopedThreads t(threads);
    return compressed_cell_after(1500);
  };
  const System one = run_with(1);
  ASSERT_GT(one.contacts().size(), 130u);  // contacts beyond the 127 bonds, through the faces
  ASSERT_GT(one.energy().dissipated.damp, 0.0);
  for (const int threads : kThreadCounts) {
    SCOPED_TRACE(threads);
    tsupport::expect_same_state(one, run_with(threads));
  }
}

// On shared cores the governor changes the team between steps (engine/team_governor.hpp): a run
// whose team goes 3, 1, 2, 3, ... every few steps, across contact creation, breaking and the
// contact sort, gives the bits of a run on one thread.
TEST(ThreadCounts, TeamChangedBetweenSteps) {
  auto run_with = [](int threads, bool changing) {
    ScopedThreads t(threads);
    System sys = tsupport::bcca_collision(6, 40.0);
    sys.set_parallel_min(0);
    if (changing) sys.team_governor().force([](int64_t step, int full) { return 1 + static_cast<int>((step / 7) % full); });
    sys.run(400);
    sys.run(600);
    return sys;
  };
  const System one = run_with(1, false);
  ASSERT_GT(one.counters().contacts_broken, 30);
  tsupport::expect_same_state(one, run_with(3, true));
}

// `study run` lends a running task the threads of idle cores and takes them back (a grant,
// engine/thread_budget.hpp): the team changes between steps and the state does not.
TEST(ThreadCounts, ThreadsGrantedAndTakenBackMidRunChangeNoBit) {
  ScopedThreads t(1);
  System one = tsupport::bcca_collision(6, 40.0);
  one.set_parallel_min(0);
  one.run(1000);
  EXPECT_EQ(one.step_timers().team.largest_team, 1);
  System lent = tsupport::bcca_collision(6, 40.0);
  lent.set_parallel_min(0);
  // The whole grant every step: the governor would shrink an oversubscribed team on a loaded node.
  lent.team_governor().force([](int64_t, int full) { return full; });
  lent.run(300);
  EXPECT_EQ(lent.step_timers().team.last_team, 1);
  set_granted_threads(3);
  lent.run(400);
  EXPECT_EQ(lent.step_timers().team.last_team, 3) << "the grant was not taken";
  set_granted_threads(1);
  lent.run(300);
  EXPECT_EQ(lent.step_timers().team.last_team, 1) << "the threads were not given back";
  set_granted_threads(0);
  EXPECT_EQ(lent.step_timers().team.largest_team, 3);
  tsupport::expect_same_state(one, lent);
}

}  // namespace
