// BCCA growth (docs/physics.md 5.1, oracle 15 of Section 10): tree of touching bonds, one component,
// no overlaps, fractal dimension ~2, same seed -> same aggregate; plus regression pins.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "dustagg/prepare/bcca.hpp"
#include "dustagg/physics/material.hpp"

using namespace dustagg;

namespace {

const double kR1 = derive_constants(Material::ice()).r1;

double position_checksum(const Aggregate& a) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += (1 + i % 7) * dot(a.particles.x[i], Vec3(1, 2, 3));
  return s;
}

TEST(PrepareBcca, TreeOfTouchingBondsWithoutOverlaps) {
  const BccaResult r = build_bcca({1024, 7}, kR1);
  const Aggregate& a = r.agg;
  ASSERT_EQ(a.size(), 1024u);
  ASSERT_EQ(a.contacts.size(), 1023u);  // N - 1 bonds: a tree
  std::size_t ncomp = 0;
  component_labels(a.size(), a.contacts, &ncomp);
  EXPECT_EQ(ncomp, 1u);
  for (std::size_t c = 0; c < a.contacts.size(); ++c) {
    const auto [i, j] = a.contacts.pair[c];
    const Vec3 r12 = a.particles.x[i] - a.particles.x[j];
    EXPECT_LT(std::abs(2 * kR1 - norm(r12)), 1e-9 * kR1) << "bond " << c;
    // Fresh contact state: pointers face each other along the bond (new_contact_state).
    EXPECT_NEAR(dot(a.contacts.state[c].n2, normalized(r12)), 1.0, 1e-12);
    EXPECT_EQ(a.contacts.state[c].phi, 0.0);
  }
  // No non-bonded pair closer than touching (O(N^2) is fine at this size).
  std::size_t close = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = i + 1; j < a.size(); ++j)
      if (norm(a.particles.x[i] - a.particles.x[j]) < 2 * kR1 * (1 - 1e-9)) ++close;
  EXPECT_EQ(close, 0u);
  // Centred on the centre of mass.
  EXPECT_LT(norm(center_of_mass(a.particles)), 1e-9 * kR1);
}

TEST(PrepareBcca, SameSeedSameAggregateOtherSeedOther) {
  const BccaResult a = build_bcca({256, 11}, kR1), b = build_bcca({256, 11}, kR1), c = build_bcca({256, 12}, kR1);
  EXPECT_EQ(a.agg.particles.x, b.agg.particles.x);
  EXPECT_EQ(a.agg.contacts.pair, b.agg.contacts.pair);
  EXPECT_NE(a.agg.particles.x, c.agg.particles.x);
}

TEST(PrepareBcca, RegressionPinsForSeed7) {
  // Pinned from this implementation (mt19937_64 + our own conversions, random.hpp): a change
  // here means the BCCA of a given seed changed and old study inputs are not reproducible.
  const BccaResult r = build_bcca({1024, 7}, kR1);
  EXPECT_EQ(r.agg.contacts.size(), 1023u);
  EXPECT_EQ(r.misses, 17u);
  EXPECT_NEAR(r.level_rg.back() / kR1, 25.10405047, 1e-7);
  EXPECT_NEAR(position_checksum(r.agg), 64062.7215065, 1e-3);  // delta_c; round-off is ~1e-8
}

TEST(PrepareBcca, RejectsNonPowerOfTwo) {
  EXPECT_THROW(build_bcca({1000, 1}, kR1), std::invalid_argument);
  EXPECT_TRUE(is_power_of_two(16384));
  EXPECT_FALSE(is_power_of_two(0));
}

// Oracle 15 at the study's size. One sample of hierarchical BCCA (copies of the same A_k, A6)
// scatters widely (R_g(16384) from ~95 to ~245 r1 over 40 seeds), so the windows are applied to
// an ensemble of 16 seeds: the geometric-mean R_g per level gives D_f, and the mean R_g(16384).
TEST(PrepareBcca, FractalDimensionAndGyrationRadiusOfAnEnsemble) {
  for (std::size_t n : {std::size_t{1024}, std::size_t{16384}}) {
    const int samples = 16;
    std::vector<double> mean_log_rg;
    std::vector<std::size_t> level_n;
    double rg_sum = 0;
    for (int s = 1; s <= samples; ++s) {
      const BccaResult r = build_bcca({n, static_cast<uint64_t>(s)}, kR1);
      ASSERT_EQ(r.agg.contacts.size(), n - 1);
      if (mean_log_rg.empty()) { mean_log_rg.assign(r.level_rg.size(), 0.0); level_n = r.level_n; }
      for (std::size_t k = 1; k < r.level_rg.size(); ++k) mean_log_rg[k] += std::log(r.level_rg[k]) / samples;
      rg_sum += r.level_rg.back();
    }
    std::vector<double> rg(mean_log_rg.size(), 0.0);
    for (std::size_t k = 1; k < rg.size(); ++k) rg[k] = std::exp(mean_log_rg[k]);
    const double df = fractal_dimension(level_n, rg, 16);
    EXPECT_GE(df, 1.85) << "N = " << n;
    EXPECT_LE(df, 2.05) << "N = " << n;
    if (n == 16384) {
      const double rg_mean = rg_sum / samples / kR1;
      EXPECT_GE(rg_mean, 140.0);
      EXPECT_LE(rg_mean, 185.0);
    }
  }
}

TEST(PrepareBcca, FractalDimensionFitIsExactForAPowerLaw) {
  std::vector<std::size_t> n;
  std::vector<double> rg;
  for (int k = 0; k <= 10; ++k) { n.push_back(std::size_t{1} << k); rg.push_back(k ? 1.3 * std::pow(n.back(), 1 / 1.9) : 0.0); }
  EXPECT_NEAR(fractal_dimension(n, rg, 16), 1.9, 1e-12);
}

}  // namespace
