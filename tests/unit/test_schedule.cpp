// The study runner's choices (study/schedule.hpp): which ready task goes first (the longest chain
// of work ahead) and how idle cores' threads are shared out among the running tasks.
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "dustagg/study/schedule.hpp"

using namespace dustagg;

namespace {

StudyTask bcca(std::size_t monomers) {
  StudyTask t;
  t.id = "bcca";
  t.stage = Stage::Bcca;
  BccaRequest r;
  r.monomers = monomers;
  t.request = r;
  return t;
}

StudyTask compress(std::size_t dep, double phi_max) {
  StudyTask t;
  t.id = "compress";
  t.stage = Stage::Compress;
  CompressRequest r;
  r.targets = {0.4, phi_max};
  r.strain_rate = 1e-4;
  t.request = r;
  t.deps = {dep};
  return t;
}

StudyTask sphere(std::size_t dep, double phi, double R) {
  StudyTask t;
  t.id = "sphere_R" + std::to_string(R);
  t.stage = Stage::Sphere;
  t.phi = phi;
  t.radius_r1 = R;
  SphereRequest r;
  r.relax.fast = true;
  t.request = r;
  t.deps = {dep};
  return t;
}

StudyTask collide(std::size_t dep, double phi, double R, double v) {
  StudyTask t;
  t.id = "collide_R" + std::to_string(R) + "_v" + std::to_string(v);
  t.stage = Stage::Collide;
  t.phi = phi;
  t.radius_r1 = R;
  t.v_m_s = v;
  CollideRequest r;
  r.cfg.v_imp_m_s = v;
  r.cfg.dt = 0.1;
  r.cfg.end_coefficient = 1.66e3;
  t.request = r;
  t.deps = {dep};
  return t;
}

}  // namespace

// A collision's estimate is its two bodies' monomers (phi R^3 each) times the steps to t_end
// (C_end R / v / dt): it scales as phi R^4 / v, and is exact for the stated inputs.
TEST(Schedule, CollisionWorkScalesAsPhiRToTheFourthOverV) {
  const std::vector<StudyTask> none;
  const double w = estimated_work(collide(0, 0.5, 20, 10), none);
  EXPECT_NEAR(w, 2 * 0.5 * 8000 * (1.66e3 * 20 / 10) / 0.1, 1e-6 * w);
  EXPECT_NEAR(estimated_work(collide(0, 0.5, 40, 10), none) / w, 16.0, 1e-12);
  EXPECT_NEAR(estimated_work(collide(0, 0.5, 20, 20), none) / w, 0.5, 1e-12);
  EXPECT_NEAR(estimated_work(collide(0, 0.25, 20, 10), none) / w, 0.5, 1e-12);
}

// The fast relaxation stops no earlier than its minimum time plus the stable time (500 + 1000
// t_c at dt 0.1): phi R^3 monomers for 15000 steps.
TEST(Schedule, SphereWorkIsItsMonomersTimesTheRelaxationsLeastSteps) {
  const std::vector<StudyTask> none;
  EXPECT_NEAR(estimated_work(sphere(0, 0.5, 10), none), 0.5 * 1000 * 15000, 1e-6);
}

// bcca -> compress -> {sphere R30 -> collide R30, sphere R16 -> collide R16}: each task's path
// is its work plus the costlier chain after it, so the R30 sphere goes before the R16 one and
// the compression (on every chain) has the longest path of all.
TEST(Schedule, CriticalPathPutsTheChainOfTheLargestCollisionFirst) {
  std::vector<StudyTask> plan{bcca(1024), compress(0, 0.55)};
  plan.push_back(sphere(1, 0.55, 30));        // 2
  plan.push_back(collide(2, 0.55, 30, 10));   // 3
  plan.push_back(sphere(1, 0.5, 16));         // 4
  plan.push_back(collide(4, 0.5, 16, 10));    // 5
  const std::vector<double> path = critical_path_work(plan);
  ASSERT_EQ(path.size(), plan.size());
  EXPECT_DOUBLE_EQ(path[3], estimated_work(plan[3], plan));
  EXPECT_DOUBLE_EQ(path[2], estimated_work(plan[2], plan) + path[3]);
  EXPECT_GT(path[2], path[4]);
  EXPECT_DOUBLE_EQ(path[1], estimated_work(plan[1], plan) + path[2]);
  EXPECT_DOUBLE_EQ(path[0], estimated_work(plan[0], plan) + path[1]);
  // The compression's estimate counts the monomers of the BCCA it compresses.
  const double with_1024 = estimated_work(plan[1], plan);
  plan[0] = bcca(2048);
  EXPECT_NEAR(estimated_work(plan[1], plan) / with_1024, 2.0, 1e-12);
}

// A search's collision whose cell its column waits for has the rest of the ladder ahead of it:
// one collision per rung above (here 35 r1), so a cheap column with a long ladder is not left
// for last behind a costly column with a short one.
TEST(Schedule, ASearchCellCountsTheRestOfItsLadderAhead) {
  std::vector<StudyTask> plan{collide(0, 0.55, 30, 10)};
  plan[0].deps.clear();
  const double own = estimated_work(plan[0], plan);
  EXPECT_DOUBLE_EQ(critical_path_work(plan)[0], own);
  plan[0].search_rungs_after = {35, 40};
  const double rungs = estimated_work(collide(0, 0.55, 35, 10), plan) + estimated_work(collide(0, 0.55, 40, 10), plan);
  EXPECT_NEAR(critical_path_work(plan)[0], own + rungs, 1e-9 * (own + rungs));
}

TEST(Schedule, APlanListingATaskBeforeItsDependencyIsRefused) {
  std::vector<StudyTask> plan{sphere(1, 0.5, 10), bcca(1024)};
  EXPECT_THROW(critical_path_work(plan), std::logic_error);
}

// Two cores, one task each: a task left alone gets both; none is lent while a task waits for a slot.
TEST(Schedule, IdleCoresGoToTheRunningTasksUnlessATaskIsWaiting) {
  EXPECT_EQ(granted_teams(2, 1, {5.0}, false), (std::vector<int>{2}));
  EXPECT_EQ(granted_teams(2, 1, {5.0}, true), (std::vector<int>{1}));
  EXPECT_EQ(granted_teams(2, 1, {5.0, 3.0}, false), (std::vector<int>{1, 1}));
  EXPECT_TRUE(granted_teams(2, 1, {}, false).empty());
}

// 16 threads in shares of 4, three tasks running: 4 spare, one more each and the remainder to the
// task with the most work ahead; every thread of the pool is handed out, none twice.
TEST(Schedule, SpareThreadsAreSharedEvenlyTheRemainderToTheLongestWork) {
  const std::vector<int> teams = granted_teams(16, 4, {9e9, 1e9, 5e9}, false);
  EXPECT_EQ(teams, (std::vector<int>{6, 5, 5}));
  const std::vector<int> two = granted_teams(16, 4, {1e9, 9e9}, false);
  EXPECT_EQ(two, (std::vector<int>{8, 8}));
  const std::vector<int> three_spare = granted_teams(7, 2, {1.0, 3.0, 2.0}, false);  // 1 spare
  EXPECT_EQ(three_spare, (std::vector<int>{2, 3, 2}));
}
