// Results do not depend on the thread count: 1, 2, 3, 5 and 8 threads (more than this machine's
// cores is fine: each run is forced parallel, so every team size really runs its parts, border
// sums and per-part event lists) give the same bits, for a collision with breaking and creation
// and for a periodic damped compression with moving boundaries.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "bitwise.hpp"
#include "dustagg/build/compress.hpp"
#include "dustagg/collide/two_body.hpp"
#include "helpers.hpp"

namespace {

using namespace dustagg;
using tsupport::ScopedThreads;

constexpr int kThreadCounts[] = {2, 3, 5, 8};

System collision(double v_m_s) {
  const auto& mc = tsupport::ice_constants();
  Aggregate a = tsupport::clean_bcca(6, 11, tsupport::equilibrium_bond(), 3.0);
  Aggregate b = tsupport::clean_bcca(6, 23, tsupport::equilibrium_bond(), 3.0);
  Rng rng(8);
  rotate_rigidly(a, random_rotation(rng));
  rotate_rigidly(b, random_rotation(rng));
  TwoBodyOptions opt;
  opt.v_rel = v_m_s / mc.v_unit_m_s;
  opt.gap = 2.0;
  return make_system(place_two_bodies(std::move(a), std::move(b), opt, mc.r1), tsupport::ice_params(), 0.1);
}

System compressed_cell_after(int steps) {
  const auto& mc = tsupport::ice_constants();
  Aggregate cell = make_initial_cell(tsupport::clean_bcca(7, 5, tsupport::equilibrium_bond(), 3.0), mc.r1);
  const double L1 = first_image_contact_side(cell, mc.r1);
  cell.box.L = L1;
  for (Vec3& p : cell.particles.x)
    for (int k = 0; k < 3; ++k) p[k] -= L1 * std::floor(p[k] / L1);
  ContactParams p = tsupport::ice_params();
  p.damping = 0.01;
  System sys = make_system(std::move(cell), p, 0.1);
  sys.set_parallel_min(0);
  const double rate = 2e-3;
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
    System sys = collision(40.0);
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

}  // namespace
