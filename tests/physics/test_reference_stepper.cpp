// The backend seam: the CPU engine against the reference stepper (engine/reference_stepper.hpp),
// step by step, bit for bit. Each contact's load from the engine's vectorised pass must be that of
// the contact law's full path on the same state: a term added to one of the law's paths only (or
// to the engine's pass only) fails here. The scenarios have slips, breaking and creation (a
// collision at 40 m/s), and periodic moving boundaries with relaxation damping (a compression).
#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "bitwise.hpp"
#include "dustagg/engine/reference_stepper.hpp"
#include "helpers.hpp"

namespace {

using namespace dustagg;
using tsupport::ScopedThreads;

System collision(double v_m_s) { return tsupport::bcca_collision(6, v_m_s); }

// Every contact's load in this step: the engine's against the reference's (NaN for a contact that
// broke, in both), and then the whole state.
void expect_same_step(const System& sys, const ReferenceStepper& ref) {
  const auto &le = sys.recorded_loads(), &lr = ref.last_loads();
  ASSERT_EQ(le.size(), lr.size()) << "contacts evaluated in step " << sys.step_count();
  for (std::size_t c = 0; c < le.size(); ++c)
    ASSERT_TRUE(tsupport::same_bits(le[c], lr[c]))
        << "load of contact " << c << " in step " << sys.step_count() << ": engine force.x " << le[c].force1.x
        << ", law " << lr[c].force1.x;
  tsupport::expect_same_state(sys, ref);
}

// Steps the engine (on `threads` threads, forced parallel so that border sums and per-part events
// run) and the reference side by side from the same state, comparing after every step.
struct Events {
  int64_t made = 0, broken = 0;
  ChannelEnergy dissipated;
};
Events compare_steps(System sys, int threads, int steps, double rate_per_step = 0) {
  ScopedThreads t(threads);
  sys.set_parallel_min(0);
  sys.record_loads(true);
  ReferenceStepper ref(sys);
  const double L0 = sys.box().L;
  for (int k = 1; k <= steps; ++k) {
    if (rate_per_step != 0) {
      const double L = L0 * std::exp(-rate_per_step * k);
      sys.set_box(L, -rate_per_step / sys.dt() * L);
      ref.set_box(L, -rate_per_step / sys.dt() * L);
    }
    const int failures_before = ::testing::UnitTest::GetInstance()->current_test_info()->result()->total_part_count();
    sys.step();
    ref.step();
    expect_same_step(sys, ref);
    if (::testing::UnitTest::GetInstance()->current_test_info()->result()->total_part_count() != failures_before) {
      ADD_FAILURE() << "first difference at step " << k << " on " << threads << " threads";
      break;
    }
  }
  Events e;
  e.made = sys.counters().contacts_made;
  e.broken = sys.counters().contacts_broken;
  e.dissipated = sys.energy().dissipated;
  return e;
}

TEST(ReferenceStepper, CollisionWithSlipsBreakingAndCreation) {
  for (const int threads : {1, 3}) {
    const Events e = compare_steps(collision(40.0), threads, 600);
    // The scenario must exercise what it claims to, or this tests nothing.
    EXPECT_GT(e.made, 15);
    EXPECT_GT(e.broken, 10);
    EXPECT_GT(e.dissipated.slide, 0.0);
    EXPECT_GT(e.dissipated.roll, 0.0);
    EXPECT_GT(e.dissipated.twist, 0.0);
    EXPECT_GT(e.dissipated.normal, 0.0);
  }
}

TEST(ReferenceStepper, PeriodicDampedCompression) {
  const Events e = compare_steps(tsupport::damped_periodic_cell(), 2, 1200, 2e-3 * 0.1);
  EXPECT_GT(e.made, 3);  // contacts through the cell's faces
  EXPECT_GT(e.dissipated.damp, 0.0);
}

TEST(ReferenceStepper, FusedRunMatchesAcrossTheContactSort) {
  // run(n) fuses each corrector into the next predictor and re-sorts the table every
  // kContactSortInterval steps: after n steps it must still be the reference's state.
  ScopedThreads t(2);
  System sys = collision(40.0);
  sys.set_parallel_min(0);
  ReferenceStepper ref(sys);
  const int64_t n = System::kContactSortInterval + 50;
  sys.run(n);
  ref.run(n);
  ASSERT_GT(sys.counters().contacts_broken, 0);
  tsupport::expect_same_state(sys, ref);
}

}  // namespace
