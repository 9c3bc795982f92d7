// The GPU path's kernels on the host (backend "host-kernels", engine/host_kernel_stepper.hpp):
// the kernel stepper's orchestration and stages, which the CUDA backend runs on the device, here
// on the host's execution space in every CI run. The scenarios of tests/gpu against the reference
// stepper bit for bit, at 1 and 2 threads (every loop on the team) and twice over; the CPU engine
// on the bench collision; a step that fails part way leaves the stepper unusable, its view whole.
// GCC 12's basic-block (SLP) vectoriser forms fused multiply-add-subtracts (vfmaddsub) from the
// stages' cross products despite -ffp-contract=off, which changes their last bits: off in every
// file that computes the step's stages (engine/step_stages.hpp), as in the engine's own passes.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC optimize("no-tree-slp-vectorize")
#endif
#include <gtest/gtest.h>
#include <omp.h>

#include <stdexcept>
#include <string>

#include "dustagg/engine/host_kernel_stepper.hpp"
#include "dustagg/engine/host_space.hpp"
#include "dustagg/engine/kernel_step.hpp"
#include "kernel_scenarios.hpp"

namespace {

using namespace dustagg;
using tsupport::ScopedThreads;

// A host-kernel stepper whose every loop runs on a team of `threads`.
struct OnTeam {
  HostKernelStepper stepper;
  int threads;
  OnTeam(const System& sys, int t, int width = HostKernelStepper::kInitialAdjacencyWidth) : stepper(sys, width), threads(t) {
    stepper.set_parallel_min(0);
  }
  void run(int64_t n) {
    ScopedThreads st(threads);
    stepper.run(n);
  }
};

// One stepper at 1 thread and one at 2 beside the reference, step by step; then a third at 2
// threads over all the steps in one run: the same bits again.
void one_and_two_threads_twice(const System& sys, int steps, double rate_per_step = 0) {
  OnTeam one(sys, 1), two(sys, 2);
  HostKernelStepper* steppers[] = {&one.stepper, &two.stepper};
  tsupport::compare_with_reference(sys, steps, rate_per_step, {steppers[0], steppers[1]},
                                   [](int which) { omp_set_num_threads(which == 0 ? 1 : 2); });
  omp_set_num_threads(omp_get_num_procs());
  OnTeam again(sys, 2);
  if (rate_per_step == 0) {
    again.run(steps);
  } else {
    ScopedThreads st(2);
    const double L0 = sys.box().L;
    again.stepper.run_with_box(steps, [&](int64_t k) {
      const double L = L0 * std::exp(-rate_per_step * static_cast<double>(k));
      return std::pair{L, -rate_per_step / sys.dt() * L};
    });
  }
  tsupport::expect_same_state(again.stepper, two.stepper);
}

TEST(HostKernels, FastCollisionBitForBitWithTheReference) {
  const System sys = tsupport::bench_collision(300, 40.0);
  tsupport::expect_every_channel_dissipates(sys, 600);
  one_and_two_threads_twice(sys, 600);
}

TEST(HostKernels, PeriodicDampedCompressionBitForBitWithTheReference) {
  one_and_two_threads_twice(tsupport::damped_periodic_cell_at_first_image(), 1200, 2e-3 * 0.1);
}

TEST(HostKernels, AcrossTheContactSortAndTwiceTheSameBits) {
  // run(n) with n past the contact re-sort: the table re-sorted by the kernels as the reference does.
  const System sys = tsupport::bench_collision(300, 40.0);
  const int64_t n = System::kContactSortInterval + 50;
  ReferenceStepper ref(sys);
  OnTeam a(sys, 1), b(sys, 2);
  ref.run(n);
  a.run(n);
  b.run(n);
  tsupport::expect_same_state(a.stepper, ref);
  tsupport::expect_same_state(b.stepper, ref);
}

TEST(HostKernels, FullAdjacencyRowsGrowAndKeepTheBits) {
  // Rows started at 2 contacts a monomer must grow (and the step redo its rows), never drop one.
  const System sys = tsupport::bench_collision(300, 40.0);
  OnTeam narrow(sys, 2, 2), wide(sys, 2);
  narrow.run(300);
  wide.run(300);
  EXPECT_GT(narrow.stepper.adjacency_regrowths(), 0);
  EXPECT_GE(narrow.stepper.adjacency_width(), 4);
  EXPECT_EQ(wide.stepper.adjacency_regrowths(), 0);
  tsupport::expect_same_state(narrow.stepper, wide.stepper);
}

TEST(HostKernels, BenchCollisionStepByStepWithTheCpuEngine) {
  // The ~10^4-monomer bench collision: every step of the first 100 the CPU engine's state, bit
  // for bit (forces and torques included), on 2 threads.
  ScopedThreads st(2);
  System cpu = tsupport::bench_collision(5000, 10.0);
  HostKernelStepper kernels(cpu);
  for (int k = 1; k <= 100; ++k) {
    cpu.run(1);
    kernels.run(1);
    tsupport::expect_same_state(kernels, cpu);
    ASSERT_FALSE(::testing::Test::HasFailure()) << "first difference at step " << k;
  }
}

// The host's space with a fault injected: the for_each that makes calls_left reach zero throws.
struct FailingSpace : HostSpace {
  int* calls_left = nullptr;
  template <class F>
  void for_each(const char* what, int n, const F& f) const {
    if (--*calls_left == 0) throw std::runtime_error(std::string("injected fault in ") + what);
    HostSpace::for_each(what, n, f);
  }
};
class FailingStepper final : public KernelStepper {
 public:
  FailingStepper(const Stepper& s, int* calls_left)
      : KernelStepper(StepState::of(s)), step_(view(), 16, FailingSpace{HostSpace{}, calls_left}) {}
  std::string_view backend() const override { return "failing"; }

 private:
  void step_once(const ContactParams& p, double dt, const Box& box) override { step_.step(p, dt, box); }
  void bring_back(StepState& s) override { step_.download(s); }
  KernelStep<FailingSpace> step_;
};

TEST(HostKernels, AStepThatFailsPartWayLeavesTheStepperUnusableItsViewWhole) {
  const System sys = tsupport::bench_collision(300, 40.0);
  // The for_each calls of three steps and of the fourth: the fault goes half way into the fourth.
  constexpr int kMany = 1 << 30;
  int calls_left = kMany;
  FailingStepper probe(sys, &calls_left);
  probe.run(3);
  const int after3 = kMany - calls_left;
  probe.run(1);
  const int after4 = kMany - calls_left;
  ASSERT_GT(after4 - after3, 5);
  HostKernelStepper good(sys);
  good.run(3);

  calls_left = after3 + (after4 - after3) / 2;
  FailingStepper s(sys, &calls_left);
  s.run(3);
  EXPECT_THROW(s.run(2), std::runtime_error);
  EXPECT_TRUE(s.unusable());
  // The view is the state of the last whole run, with its clock.
  tsupport::expect_same_state(s, good);
  EXPECT_EQ(s.step_count(), 3);
  EXPECT_THROW(s.run(1), std::logic_error);
}

}  // namespace
