#pragma once
// The scenarios the kernel stepper (engine/kernel_step.hpp) is checked on, on either execution
// space: tests/kernels runs them on the host (every CI run), tests/gpu on the GPU (where one can
// be used). Each is stepped beside the reference stepper (engine/reference_stepper.hpp), the
// whole state compared bit for bit after every step.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "../physics/bitwise.hpp"
#include "../physics/helpers.hpp"
#include "dustagg/collide/bench_scenario.hpp"
#include "dustagg/engine/reference_stepper.hpp"
#include "dustagg/prepare/compress.hpp"

namespace dustagg::tsupport {

// The bench collision (two CPE spheres at phi ~ 0.4) at `v_m_s`.
inline System bench_collision(std::size_t per_body, double v_m_s) {
  const MaterialConstants c = derive_constants(Material::ice());
  BenchScenario sc;
  sc.monomers_per_body = per_body;
  sc.v_rel_m_s = v_m_s;
  return make_system(make_bench_collision(sc, c), ContactParams::from(c), 0.1);
}

// The fast collision steps with slips in every channel and breaking, or a test on it tests less
// than it says.
inline void expect_every_channel_dissipates(const System& sys, int steps) {
  ReferenceStepper probe(sys);
  probe.run(steps);
  const ChannelEnergy d = energy_books(probe).dissipated;
  EXPECT_GT(d.slide, 0.0);
  EXPECT_GT(d.roll, 0.0);
  EXPECT_GT(d.twist, 0.0);
  EXPECT_GT(d.normal, 0.0);
}

// A periodic cell at its first image contact, every monomer wrapped into [0, L)^3, with the
// relaxation damping on: contacts through the faces, moving boundaries, the damping channel.
inline System damped_periodic_cell_at_first_image() {
  const auto& mc = ice_constants();
  Aggregate cell = make_initial_cell(clean_bcca(7, 5, equilibrium_bond(), 3.0), mc.r1);
  cell.box.L = first_image_contact_side(cell, mc.r1);
  const double side = cell.box.L;
  std::transform(cell.particles.x.begin(), cell.particles.x.end(), cell.particles.x.begin(), [side](Vec3 q) {
    return Vec3{q.x - side * std::floor(q.x / side), q.y - side * std::floor(q.y / side), q.z - side * std::floor(q.z / side)};
  });
  ContactParams damped = ice_params();
  damped.damping = 0.01;
  return make_system(std::move(cell), damped, 0.1);
}

// Steps each of `steppers` (run(1) after `before(k)`, which may set threads) and the reference side
// by side, comparing every stepper's whole state with the reference's after every step; stops at
// the first difference. rate_per_step: compression of a periodic cell (moving box).
template <class Stepper_, class Before>
void compare_with_reference(const System& sys, int steps, double rate_per_step, std::initializer_list<Stepper_*> steppers,
                            Before&& before) {
  ReferenceStepper ref(sys);
  const double L0 = sys.box().L;
  for (int k = 1; k <= steps; ++k) {
    if (rate_per_step != 0) {
      const double L = L0 * std::exp(-rate_per_step * k), Ldot = -rate_per_step / sys.dt() * L;
      ref.set_box(L, Ldot);
      for (Stepper_* s : steppers) s->set_box(L, Ldot);
    }
    ref.step();
    int which = 0;
    for (Stepper_* s : steppers) {
      before(which++);
      s->run(1);
      expect_same_state(*s, ref);
    }
    if (::testing::Test::HasFailure()) {
      ADD_FAILURE() << "first difference at step " << k;
      return;
    }
  }
}

}  // namespace dustagg::tsupport
