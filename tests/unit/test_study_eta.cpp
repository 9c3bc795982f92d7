// The study's ETA (study/schedule.hpp study_eta_s) on synthetic schedules: the tasks left at the
// pace their stage's finished tasks took per unit of estimated work, over the slots, never below
// the longest chain left. The numbers are exact for the stated inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "dustagg/study/schedule.hpp"

using namespace dustagg;

namespace {

EtaTask task(Stage st, double work, EtaState state, double seconds = 0, std::vector<std::size_t> deps = {}) {
  EtaTask t;
  t.stage = st;
  t.work = work;
  t.state = state;
  t.seconds = seconds;
  t.deps = std::move(deps);
  return t;
}

}  // namespace

TEST(StudyEta, UnknownUntilATaskWithAPaceHasFinished) {
  EXPECT_TRUE(std::isnan(study_eta_s({task(Stage::Bcca, 1024, EtaState::Running, 5), task(Stage::Compress, 1e9, EtaState::Waiting)}, 2)));
  // A BCCA's estimate is its monomers, not particle-steps: its pace says nothing of a compression's.
  EXPECT_TRUE(std::isnan(study_eta_s({task(Stage::Bcca, 1024, EtaState::Finished, 5), task(Stage::Compress, 1e9, EtaState::Waiting)}, 2)));
  // Done before this run (Other): no pace either; nothing left: no time.
  EXPECT_TRUE(std::isnan(study_eta_s({task(Stage::Sphere, 1e6, EtaState::Other, 5), task(Stage::Collide, 1e8, EtaState::Waiting)}, 2)));
  EXPECT_EQ(study_eta_s({task(Stage::Collide, 1e8, EtaState::Other)}, 2), 0.0);
}

// The newcomer's case ("ETA 56 s" with six minutes left): ten cheap spheres done in a second each,
// two collisions a hundred times their work left. By counts the rate (10 tasks in 10 s) left 2 s;
// by work the collisions take 1e8 x 1e-6 s each, on two slots 100 s.
TEST(StudyEta, CheapTasksDoneDoNotMakeCostlyOnesLeftLookCheap) {
  std::vector<EtaTask> plan;
  for (int k = 0; k < 10; ++k) plan.push_back(task(Stage::Sphere, 1e6, EtaState::Finished, 1.0));
  plan.push_back(task(Stage::Collide, 1e8, EtaState::Waiting));
  plan.push_back(task(Stage::Collide, 1e8, EtaState::Waiting));
  EXPECT_DOUBLE_EQ(study_eta_s(plan, 2), 100.0);
  EXPECT_DOUBLE_EQ(study_eta_s(plan, 1), 200.0);
}

// Once a collision has finished its own pace counts (here 5e-7 s per unit, an early end), the
// spheres keep theirs (1e-6): 2e8 x 5e-7 + 1e6 x 1e-6 = 101 s on one slot.
TEST(StudyEta, EachStageAtItsOwnPace) {
  const std::vector<EtaTask> plan{task(Stage::Sphere, 1e6, EtaState::Finished, 1.0), task(Stage::Collide, 1e8, EtaState::Finished, 50.0),
                                  task(Stage::Collide, 2e8, EtaState::Waiting), task(Stage::Sphere, 1e6, EtaState::Waiting)};
  EXPECT_DOUBLE_EQ(study_eta_s(plan, 1), 101.0);
}

// A running task has run part of its time: 1e8 x 5e-7 = 50 s, 30 s of it behind it. One past its
// estimate has nothing left (not less).
TEST(StudyEta, ARunningTaskHasItsTimeSoFarBehindIt) {
  const EtaTask done = task(Stage::Collide, 1e8, EtaState::Finished, 50.0);
  EXPECT_DOUBLE_EQ(study_eta_s({done, task(Stage::Collide, 1e8, EtaState::Running, 30.0)}, 1), 20.0);
  EXPECT_DOUBLE_EQ(study_eta_s({done, task(Stage::Collide, 1e8, EtaState::Running, 80.0)}, 1), 0.0);
}

// Eight slots, a chain of three 10 s tasks (sphere -> collision -> collision): 30 s / 8 would be
// 3.75 s, but a chain runs one task after another: 30 s. Beside it a 5 s task: still 30 s.
TEST(StudyEta, NeverLessThanTheLongestChainLeft) {
  std::vector<EtaTask> plan{task(Stage::Collide, 1e7, EtaState::Finished, 10.0)};
  plan.push_back(task(Stage::Collide, 1e7, EtaState::Waiting, 0, {0}));  // 1
  plan.push_back(task(Stage::Collide, 1e7, EtaState::Waiting, 0, {1}));  // 2
  plan.push_back(task(Stage::Collide, 1e7, EtaState::Waiting, 0, {2}));  // 3
  EXPECT_DOUBLE_EQ(study_eta_s(plan, 8), 30.0);
  plan.push_back(task(Stage::Collide, 5e6, EtaState::Waiting, 0, {0}));
  EXPECT_DOUBLE_EQ(study_eta_s(plan, 8), 30.0);
  // Many independent tasks instead: their share of the slots, 16 x 10 s / 8.
  std::vector<EtaTask> wide{plan[0]};
  for (int k = 0; k < 16; ++k) wide.push_back(task(Stage::Collide, 1e7, EtaState::Waiting, 0, {0}));
  EXPECT_DOUBLE_EQ(study_eta_s(wide, 8), 20.0);
}
