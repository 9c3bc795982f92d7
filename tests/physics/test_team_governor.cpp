// The governor's decision on synthetic measurement windows (engine/team_governor.hpp): a team one
// of whose threads waited on the run queue for a sizable part of the window gives up as many
// threads as the waits add up to, at least one; an idle node's few-per-mille waits change nothing.
#include <gtest/gtest.h>

#include <vector>

#include "dustagg/engine/team_governor.hpp"

namespace {

using dustagg::team_after_window;
using dustagg::TeamWindow;

TeamWindow window(int team, double wait_fraction) {
  return TeamWindow{team, 0.05, std::vector<double>(static_cast<std::size_t>(team), wait_fraction * 0.05)};
}

TEST(TeamGovernor, IdleCoresKeepTheTeam) {
  EXPECT_EQ(team_after_window(window(2, 0.0)), 2);
  EXPECT_EQ(team_after_window(window(2, 0.01)), 2);
  EXPECT_EQ(team_after_window(window(16, 0.14)), 16);
}

TEST(TeamGovernor, SharedCoresShrinkTheTeamToItsShare) {
  // Two two-thread jobs on two cores: each thread waits about half the time.
  EXPECT_EQ(team_after_window(window(2, 0.5)), 1);
  // Just above the threshold a team of two still gives up one thread (it cannot give up less).
  EXPECT_EQ(team_after_window(window(2, 0.16)), 1);
  // Sixteen threads getting half of their cores keep eight; a sixth lost: 16 x 1/6 = 2.7 threads.
  EXPECT_EQ(team_after_window(window(16, 0.5)), 8);
  EXPECT_EQ(team_after_window(window(16, 1.0 / 6)), 13);
  // Never below one thread, whatever was measured.
  EXPECT_EQ(team_after_window(window(4, 0.99)), 1);
  EXPECT_EQ(team_after_window(window(1, 0.7)), 1);
}

TEST(TeamGovernor, OneLaggingThreadGivesUpOneThread) {
  TeamWindow w = window(4, 0.0);
  w.wait_s[3] = 0.8 * w.wall_s;  // one of four threads shares its core with another job's thread
  EXPECT_EQ(team_after_window(w), 3);
  TeamWindow wide = window(16, 0.01);
  wide.wait_s[5] = 0.6 * wide.wall_s;  // the whole team waits for it at every barrier
  EXPECT_EQ(team_after_window(wide), 15);
}

TEST(TeamGovernor, NoMeasurementKeepsTheTeam) {
  EXPECT_EQ(team_after_window(TeamWindow{3, 0.0, {}}), 3);
  EXPECT_EQ(team_after_window(TeamWindow{3, 0.05, {}}), 3);
}

}  // namespace
