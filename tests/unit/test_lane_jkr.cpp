// The contact pass's JKR force lanes (engine/lane_jkr.hpp) must give every lane exactly the bits
// of the scalar table evaluation, for every block length (the vector path takes four lanes at a
// time), at the ends of the table's pieces and at its edges, and must not read outside the table
// for lanes the scalar path redoes (beyond the table, NaN).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "dustagg/engine/lane_jkr.hpp"

namespace {

using dustagg::jkr::detail::InverseTable;

double pos_of(double t) { return std::min(t, std::nextafter(InverseTable::kTMax, 0.0)) * InverseTable::kInvWidth; }

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(LaneJkr, ForceLanesAreTheScalarTableEvaluationBitForBit) {
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> u(0, InverseTable::kTMax);
  std::vector<double> t;
  for (int k = 0; k <= InverseTable::kIntervals; ++k) {  // piece ends, either side
    const double e = k / InverseTable::kInvWidth;
    t.push_back(e);
    t.push_back(std::nextafter(e, 0.0));
    t.push_back(std::nextafter(e, 10.0));
  }
  for (int q = 0; q < 4000; ++q) t.push_back(u(rng));
  t.push_back(0.0);
  constexpr std::size_t kBlock = 16;
  for (std::size_t start = 0; start + kBlock <= t.size(); start += 7) {
    for (std::size_t nb = 0; nb <= kBlock; ++nb) {
      double pos[kBlock], fn[kBlock];
      for (std::size_t b = 0; b < nb; ++b) pos[b] = pos_of(t[start + b]);
      dustagg::lanes::jkr_force_lanes(&t[start], pos, nb, fn);
      for (std::size_t b = 0; b < nb; ++b) {
        const double ref = dustagg::lanes::jkr_force_lane(t[start + b], pos[b]);
        ASSERT_TRUE(same_bits(fn[b], ref)) << "t " << t[start + b] << " lane " << b << ": " << fn[b] << " vs " << ref;
      }
    }
  }
}

// The table lanes agree with the engine's scalar force (jkr::force) to round-off, so that the lane
// function is the JKR force and not merely equal to itself.
TEST(LaneJkr, ForceLanesAreTheJkrForce) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 50.0);
  double t[8], pos[8], fn[8], delta[8];
  for (int round = 0; round < 200; ++round) {
    for (int b = 0; b < 8; ++b) {
      delta[b] = u(rng);
      t[b] = std::sqrt(dustagg::jkr::detail::overlap_excess(delta[b]));
      pos[b] = pos_of(t[b]);
    }
    dustagg::lanes::jkr_force_lanes(t, pos, 8, fn);
    for (int b = 0; b < 8; ++b) EXPECT_EQ(fn[b], dustagg::jkr::force(delta[b])) << "delta " << delta[b];
  }
}

TEST(LaneJkr, LanesOutsideTheTableReadPieceZero) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  double t[5] = {nan, 1e300, -3.0, 9.0, 2.0};
  double pos[5] = {nan, 1e300, -3.0, 9.0 * InverseTable::kInvWidth, pos_of(2.0)};
  double fn[5];
  dustagg::lanes::jkr_force_lanes(t, pos, 5, fn);
  for (int b = 0; b < 5; ++b) {
    const double ref = dustagg::lanes::jkr_force_lane(t[b], pos[b]);
    EXPECT_TRUE(same_bits(fn[b], ref) || (std::isnan(fn[b]) && std::isnan(ref))) << "lane " << b;
  }
}

}  // namespace
