// The CUDA backend against the CPU: the reference stepper (engine/reference_stepper.hpp) step by
// step, bit for bit, on the scenarios of tests/kernels (which runs them on the host's execution
// space in every CI run): slips, breaking and creation (a fast collision), periodic moving
// boundaries and relaxation damping (a compression); the CPU engine on the first 100 steps of a
// ~10^4-monomer bench collision (every force and torque), and after 2e4 steps (outcome and energy
// books). Label `gpu`: skipped, with the reason, where no CUDA device can be used.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <span>
#include <string>
#include <utility>

#include "../kernels/kernel_scenarios.hpp"
#include "dustagg/backend/stepper_state.hpp"
#include "dustagg/collide/outcome.hpp"
#include "dustagg/cuda/cuda_stepper.hpp"
#include "dustagg/engine/host_kernel_stepper.hpp"
#include "gpu_available.hpp"

namespace {

using namespace dustagg;
using tsupport::bench_collision;

void compare_with_reference(const System& sys, int steps, double rate_per_step = 0) {
  CudaStepper gpu(sys);
  tsupport::compare_with_reference(sys, steps, rate_per_step, {&gpu}, [](int) {});
}

TEST(CudaStepper, FastCollisionBitForBitWithTheReference) {
  DUSTAGG_SKIP_WITHOUT_GPU();
  const System sys = bench_collision(300, 40.0);
  tsupport::expect_every_channel_dissipates(sys, 600);
  compare_with_reference(sys, 600);
}

TEST(CudaStepper, PeriodicDampedCompressionBitForBitWithTheReference) {
  DUSTAGG_SKIP_WITHOUT_GPU();
  compare_with_reference(tsupport::damped_periodic_cell_at_first_image(), 1200, 2e-3 * 0.1);
}

TEST(CudaStepper, AcrossTheContactSortAndTwiceTheSameBits) {
  DUSTAGG_SKIP_WITHOUT_GPU();
  // run(n) with n past System::kContactSortInterval: the table re-sorted on the device as the
  // reference does; a second GPU run from the same state gives the same bits (no float atomics).
  const System sys = bench_collision(300, 40.0);
  const int64_t n = System::kContactSortInterval + 50;
  ReferenceStepper ref(sys);
  CudaStepper a(sys), b(sys);
  ref.run(n);
  a.run(n);
  b.run(n);
  tsupport::expect_same_state(a, ref);
  tsupport::expect_same_state(a, b);
}

TEST(CudaStepper, FullAdjacencyRowsGrowAndKeepTheBits) {
  DUSTAGG_SKIP_WITHOUT_GPU();
  // Rows started at 2 contacts a monomer must grow (and the step redo its rows), never drop one.
  const System sys = bench_collision(300, 40.0);
  CudaStepper narrow(sys, 2), wide(sys);
  narrow.run(300);
  wide.run(300);
  EXPECT_GT(narrow.adjacency_regrowths(), 0);
  EXPECT_GE(narrow.adjacency_width(), 4);
  EXPECT_EQ(wide.adjacency_regrowths(), 0);
  tsupport::expect_same_state(narrow, wide);
}

TEST(CudaStepper, TheHostKernelsGiveTheDevicesBits) {
  DUSTAGG_SKIP_WITHOUT_GPU();
  // The same orchestration and functors on the host's space (tests/kernels runs it in every CI
  // run): the device's bits, step by step, on the fast collision.
  const System sys = bench_collision(300, 40.0);
  CudaStepper gpu(sys);
  HostKernelStepper host(sys);
  for (int k = 1; k <= 600; ++k) {
    gpu.run(1);
    host.run(1);
    tsupport::expect_same_state(gpu, host);
    ASSERT_FALSE(::testing::Test::HasFailure()) << "first difference at step " << k;
  }
}

// Largest relative difference of two vector fields, |a - b| / max(|a|, |b|) per particle (pairs
// both zero count as equal), and how many particles agree bit for bit.
struct FieldDifference {
  double max_rel = 0;
  std::size_t bit_equal = 0;
};
FieldDifference compare_field(std::span<const Vec3> a, std::span<const Vec3> b) {
  FieldDifference out;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] == b[i]) { ++out.bit_equal; continue; }
    const double scale = std::max(norm(a[i]), norm(b[i]));
    out.max_rel = std::max(out.max_rel, scale > 0 ? norm(a[i] - b[i]) / scale : 0.0);
  }
  return out;
}

TEST(CudaStepper, BenchCollisionForcesAndTorquesOverTheFirst100Steps) {
  DUSTAGG_SKIP_WITHOUT_GPU();
  System cpu = bench_collision(5000, 10.0);
  CudaStepper gpu(cpu);
  std::size_t bit_equal = 0, compared = 0;
  double worst = 0;
  for (int k = 1; k <= 100; ++k) {
    cpu.run(1);
    gpu.run(1);
    ASSERT_EQ(gpu.particles().size(), cpu.particles().size());
    const FieldDifference f = compare_field(gpu.particles().force, cpu.particles().force);
    const FieldDifference m = compare_field(gpu.particles().torque, cpu.particles().torque);
    worst = std::max({worst, f.max_rel, m.max_rel});
    bit_equal += f.bit_equal + m.bit_equal;
    compared += 2 * cpu.particles().size();
    ASSERT_LE(f.max_rel, 1e-12) << "forces at step " << k;
    ASSERT_LE(m.max_rel, 1e-12) << "torques at step " << k;
  }
  RecordProperty("bit_equal_fraction", std::to_string(static_cast<double>(bit_equal) / static_cast<double>(compared)));
  RecordProperty("max_relative_difference", std::to_string(worst));
  std::printf("first 100 steps: %zu of %zu force/torque vectors bit-equal, largest relative difference %.3e\n",
              bit_equal, compared, worst);
}

// After 2e4 steps the trajectories need not agree bit for bit: one differing ulp (a sin/cos of a
// large step rotation, a cube root beyond the JKR table: the device's libm is not glibc's) grows
// exponentially in a many-body contact system. What must agree is what the study measures: the
// outcome and where the energy went. 1e-3 of K_ini per channel: the CPU engine's own books close
// to ~1e-4 of K_ini on this collision (bench energy_error_rel), and per-channel fractions of
// independent chaotic realisations of one collision differ by less than 1e-3 at these sizes.
TEST(CudaStepper, BenchCollisionAfter2e4StepsOutcomeAndEnergyChannels) {
  DUSTAGG_SKIP_WITHOUT_GPU();
  System cpu = bench_collision(5000, 10.0);
  const EnergyBooks e0 = cpu.energy();
  const double K = e0.kinetic();
  std::size_t n1 = 0;
  for (const uint8_t b : cpu.particles().body) n1 += b == 1;
  const std::size_t n2 = cpu.particles().size() - n1;
  CudaStepper gpu(cpu);
  cpu.run(20000);
  gpu.run(20000);
  const System back = to_system(gpu);
  const Outcome oc = measure_outcome(cpu, n1, n2), og = measure_outcome(back, n1, n2);
  EXPECT_EQ(og.kind, oc.kind);
  EXPECT_NEAR(og.f_gro, oc.f_gro, 0.05);
  const EnergyBooks ec = cpu.energy(), eg = back.energy();
  EXPECT_NEAR(eg.dissipated.normal / K, ec.dissipated.normal / K, 1e-3);
  EXPECT_NEAR(eg.dissipated.slide / K, ec.dissipated.slide / K, 1e-3);
  EXPECT_NEAR(eg.dissipated.roll / K, ec.dissipated.roll / K, 1e-3);
  EXPECT_NEAR(eg.dissipated.twist / K, ec.dissipated.twist / K, 1e-3);
  EXPECT_NEAR(eg.kinetic() / K, ec.kinetic() / K, 1e-3);
  // The books close on the GPU as on the CPU.
  const double err_cpu = std::abs(ec.total() - e0.total()) / K, err_gpu = std::abs(eg.total() - e0.total()) / K;
  EXPECT_LE(err_gpu, std::max(2 * err_cpu, 1e-6));
  std::printf("2e4 steps: outcome %s / %s, f_gro %.4f / %.4f, energy error %.2e (cpu) %.2e (gpu), state %s\n",
              oc.kind.c_str(), og.kind.c_str(), oc.f_gro, og.f_gro, err_cpu, err_gpu,
              tsupport::same_bits(cpu.particles().x, gpu.particles().x) ? "bit-equal" : "diverged");
}

}  // namespace
