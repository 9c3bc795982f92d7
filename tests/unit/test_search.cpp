// Threshold search (issue 16): the order in which a column's radii are asked for, on synthetic
// step-function columns with the threshold at a known radius.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <vector>

#include "dustagg/study/search.hpp"

using namespace dustagg::study;

namespace {
// Runs the search to the end against f(R); returns the radii in the order asked.
std::vector<double> drive(const std::vector<double>& ladder, const std::function<double(double)>& f,
                          SearchOptions opt = {}) {
  std::map<double, double> known;
  std::vector<double> asked;
  while (auto R = next_search_radius(ladder, known, opt)) {
    EXPECT_EQ(known.count(*R), 0u) << "asked twice for " << *R;
    if (known.count(*R)) break;
    asked.push_back(*R);
    known[*R] = f(*R);
  }
  return asked;
}
}  // namespace

// Sticks below R = 14.2, bounces above. Ladder 8, 12, 16, 20, 25: climbs 8, 12, 16 (bounce), never
// runs 20 or 25, then bisects 12-16: sqrt(192) = 13.86 -> 13.9 (sticks), 13.9-16: 14.9 (bounces),
// 13.9-14.9: 14.4 (bounces); 14.4 / 13.9 - 1 = 0.036 <= 0.05: done.
TEST(Search, ClimbsTheLadderThenBisectsInLogR) {
  SearchOptions opt;
  opt.tolerance = 0.05;
  const auto asked = drive({8, 12, 16, 20, 25}, [](double R) { return R < 14.2 ? 1.0 : 0.0; }, opt);
  const std::vector<double> want{8, 12, 16, 13.9, 14.9, 14.4};
  EXPECT_EQ(asked, want);
}

TEST(Search, NoCrossingInsideTheLadderStopsAtTheBound) {
  // Every rung sticks: the whole ladder, then nothing (the grid's lower bound on m_v1).
  EXPECT_EQ(drive({8, 12, 16}, [](double) { return 1.0; }), (std::vector<double>{8, 12, 16}));
  // The first rung already bounces: one radius (the upper bound).
  EXPECT_EQ(drive({16, 8, 12}, [](double) { return 0.0; }), (std::vector<double>{8}));
}

TEST(Search, ToleranceAndResolutionEndTheBisection) {
  SearchOptions wide;
  wide.tolerance = 0.5;  // 16 / 12 - 1 = 0.33: the ladder's bracket is already narrow enough
  EXPECT_EQ(drive({8, 12, 16}, [](double R) { return R < 14 ? 1.0 : 0.0; }, wide), (std::vector<double>{8, 12, 16}));
  SearchOptions fine;
  fine.tolerance = 0;  // only the 0.1 r1 resolution stops it
  // 10-11: 10.5 (bounces), 10.2, 10.3, 10.4 (stick); sqrt(10.4 x 10.5) rounds back to 10.4: done.
  const auto asked = drive({10, 11}, [](double R) { return R < 10.45 ? 1.0 : 0.0; }, fine);
  EXPECT_EQ(asked, (std::vector<double>{10, 11, 10.5, 10.2, 10.3, 10.4}));
  for (double R : asked) EXPECT_EQ(R, std::round(R * 10) / 10);
}

// Means at 0.5 exactly stick (f >= threshold, as the outcome's criterion); radii known from
// elsewhere (a full grid run into the same directory) are used.
TEST(Search, UsesWhatIsAlreadyKnown) {
  std::map<double, double> known{{8, 1.0}, {12, 0.5}, {16, 0.0}, {14, 0.0}, {13, 1.0}};
  SearchOptions opt;
  opt.tolerance = 0.1;  // bracket 13-14: 14 / 13 - 1 = 0.077: settled with nothing to run
  EXPECT_FALSE(next_search_radius({8, 12, 16}, known, opt).has_value());
}
