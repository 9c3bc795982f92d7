// The contact pass's JKR force lanes (engine/lane_jkr.hpp) must give every lane exactly the bits
// of the scalar table evaluation, for every block length (the vector path takes four lanes at a
// time), at the ends of the table's pieces and at its edges, and must not read outside the table
// for lanes the scalar path redoes (beyond the table, NaN).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <algorithm>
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

// F_n(delta) of docs/physics.md 2.1 by this test's own means, not the table: x = sqrt(alpha) by
// bisection (long double) of 3 x^4 - 2 x = delta / delta0 on the physical branch x >= 6^(-1/3),
// delta0 = (16/9)^(1/3) delta_c, then F_n = 4 F_c (x^6 - x^3).
double jkr_force_oracle(double delta) {
  const long double y = delta / std::cbrt(16.0L / 9.0L);
  long double lo = std::cbrt(1.0L / 6.0L), hi = 10;
  for (int k = 0; k < 200; ++k) {
    const long double mid = 0.5L * (lo + hi);
    (3 * mid * mid * mid * mid - 2 * mid < y ? lo : hi) = mid;
  }
  const long double x3 = std::pow(0.5L * (lo + hi), 3.0L);
  return static_cast<double>(4 * x3 * (x3 - 1));
}

// How far F_n moves when delta moves by a few units in its last place (what the inputs' rounding
// allows any evaluation): ~1e-16 relative on most of the range, but ~1e-8 at the break point,
// where d delta / d alpha = 0 and x - x_b grows as the square root of delta - delta_b (2.1).
double conditioning(double delta) {
  const double h = 8 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(delta));
  return std::abs(jkr_force_oracle(delta + h) - jkr_force_oracle(delta - h));
}

TEST(LaneJkr, TheOracleReproducesTheTableOfSection21) {
  EXPECT_NEAR(jkr_force_oracle(-1.0), -5.0 / 9.0, 1e-12 + conditioning(-1.0));
  EXPECT_LT(conditioning(-1.0), 1e-7);
  EXPECT_NEAR(jkr_force_oracle(-std::pow(3.0, -2.0 / 3.0)), -1.0, 1e-12);
  EXPECT_NEAR(jkr_force_oracle(0.0), -8.0 / 9.0, 1e-12);
  EXPECT_NEAR(jkr_force_oracle(std::cbrt(16.0 / 9.0)), 0.0, 1e-12);
  EXPECT_NEAR(jkr_force_oracle(5.0), 5.740016, 1e-6);
  EXPECT_NEAR(jkr_force_oracle(20.0), 50.953864, 1e-6);
}

// The table lanes are the JKR force of 2.1 to round-off, from the break point to 50 delta_c (the
// lanes' range; beyond it the scalar path takes over): checked against the independent inversion
// above, so that the lane function is the JKR force and not merely equal to the table it reads.
TEST(LaneJkr, ForceLanesAreTheJkrForce) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 50.0);
  double t[8], pos[8], fn[8], delta[8];
  double worst = 0;
  for (int round = 0; round < 200; ++round) {
    for (int b = 0; b < 8; ++b) {
      delta[b] = round == 0 && b == 0 ? -1.0 : u(rng);
      t[b] = std::sqrt(dustagg::jkr::detail::overlap_excess(delta[b]));
      pos[b] = pos_of(t[b]);
    }
    dustagg::lanes::jkr_force_lanes(t, pos, 8, fn);
    for (int b = 0; b < 8; ++b) {
      // Round-off of F = 4 x^3 (x^3 - 1) with x to ~1e-16 (~1e-15 of 1 + |F|), and the input's.
      const double want = jkr_force_oracle(delta[b]), scale = 1 + std::abs(want);
      worst = std::max(worst, std::abs(fn[b] - want) / scale);
      EXPECT_NEAR(fn[b], want, 1e-13 * scale + conditioning(delta[b])) << "delta " << delta[b];
    }
  }
  RecordProperty("worst_relative_error", std::to_string(worst));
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
