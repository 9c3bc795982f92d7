// docs/physics.md Section 10 item 19: the threshold and fit analyses (8.2-8.4) on synthetic data, and
// the bootstrap's determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "dustagg/engine/random.hpp"
#include "dustagg/study/thresholds.hpp"

namespace {

using namespace dustagg::study;

std::vector<double> log_masses(double lo, double hi, int n) {
  std::vector<double> m;
  for (int j = 0; j < n; ++j) m.push_back(lo * std::pow(hi / lo, static_cast<double>(j) / (n - 1)));
  return m;
}

// f falls linearly in log10 m through 0.5 at m0 over `width` dex, clamped to [0, 1]: linear
// interpolation in log m must recover m0 exactly.
double ramp(double m, double m0, double width = 0.6) {
  return std::clamp(0.5 - (std::log10(m) - std::log10(m0)) / width, 0.0, 1.0);
}

std::vector<double> study_velocities() {  // 2 x 10^(0.1 i) m/s, i = 0..10 (issue 5)
  std::vector<double> v;
  for (int i = 0; i <= 10; ++i) v.push_back(2.0 * std::pow(10.0, 0.1 * i));
  return v;
}

TEST(CriticalMass, RecoversKnownRampExactly) {
  const double m0 = 3.7e-18 * 2.2e6;
  std::vector<GridPoint> pts;
  for (double m : log_masses(1e-12, 1e-10, 15)) pts.push_back({m, ramp(m, m0)});
  const ThresholdResult r = critical_mass(pts);
  ASSERT_TRUE(r.defined());
  EXPECT_NEAR(r.m_crit_kg / m0, 1.0, 1e-12);
}

TEST(CriticalMass, SharpStepGivesLogMidpoint) {
  // f = 1 up to m_j, 0 from m_{j+1}: the crossing sits halfway in log m (8.2 step 3).
  const std::vector<GridPoint> pts = {{1e-12, 1.0}, {2e-12, 1.0}, {8e-12, 0.0}, {1e-11, 0.0}};
  const ThresholdResult r = critical_mass(pts);
  ASSERT_TRUE(r.defined());
  EXPECT_NEAR(r.m_crit_kg, 4e-12, 1e-24);
}

TEST(CriticalMass, FirstDownwardCrossingAndExactHalf) {
  // Sticks, bounces, sticks again, bounces: the first crossing counts (A12).
  const std::vector<GridPoint> pts = {{1.0, 1.0}, {10.0, 0.0}, {100.0, 1.0}, {1000.0, 0.0}};
  EXPECT_NEAR(critical_mass(pts).m_crit_kg, std::sqrt(10.0), 1e-12);
  // f_j = 0.5 exactly belongs to the sticking side (f_j >= 0.5 > f_{j+1}).
  const std::vector<GridPoint> half = {{1.0, 1.0}, {10.0, 0.5}, {100.0, 0.25}};
  EXPECT_NEAR(critical_mass(half).m_crit_kg, 10.0, 1e-12);
}

TEST(CriticalMass, FlagsAboveAndBelowGrid) {
  const ThresholdResult above = critical_mass({{1.0, 1.0}, {2.0, 0.75}, {3.0, 0.5}});
  EXPECT_TRUE(above.above_grid);
  EXPECT_FALSE(above.defined());
  EXPECT_TRUE(std::isnan(above.m_crit_kg));
  // Bouncing at the smallest mass: below the grid even though f rises later (8.2 step 4).
  const ThresholdResult below = critical_mass({{1.0, 0.25}, {2.0, 1.0}, {3.0, 0.0}});
  EXPECT_TRUE(below.below_grid);
  EXPECT_FALSE(below.defined());
  EXPECT_THROW(critical_mass({}), std::invalid_argument);
  EXPECT_THROW(critical_mass({{2.0, 1.0}, {1.0, 0.0}}), std::invalid_argument);
  EXPECT_THROW(critical_mass({{1.0, 1.0}, {1.0, 0.0}}), std::invalid_argument);
}

TEST(FixedSlopeFit, NoiseFreeDataGiveMv1Exactly) {
  const double m_v1 = 1.676e-11;  // kg
  std::vector<VelocityThreshold> t;
  for (double v : study_velocities()) t.push_back({v, {m_v1 * std::pow(v, -4.0 / 3.0), false, false}});
  t[2].threshold = {kNaN, true, false};  // undefined thresholds are left out
  const SlopeFit f = fit_fixed_slope(t);
  EXPECT_EQ(f.n_used, 6);  // v < 10 m/s: i = 0..6, less the undefined one
  EXPECT_NEAR(f.m_v1_kg / m_v1, 1.0, 1e-12);
  EXPECT_NEAR(f.b_log10_kg, std::log10(m_v1), 1e-12);
  EXPECT_NEAR(f.sigma_log_dex, 0.0, 1e-12);
  EXPECT_NEAR(f.sigma_m_kg, 0.0, 1e-20);
  ASSERT_EQ(f.residuals.size(), 6u);
  for (const Residual& r : f.residuals) EXPECT_LT(r.v_m_s, 10.0);
}

TEST(FixedSlopeFit, ScatterDefinitions) {
  // Two points off the law by +d and -d: sigma_log = sqrt(2 d^2 / 1) (A13, n - 1).
  const double d = 0.1;
  const std::vector<VelocityThreshold> t = {{2.0, {std::pow(10.0, d) * std::pow(2.0, -4.0 / 3), false, false}},
                                            {4.0, {std::pow(10.0, -d) * std::pow(4.0, -4.0 / 3), false, false}}};
  const SlopeFit f = fit_fixed_slope(t);
  EXPECT_NEAR(f.m_v1_kg, 1.0, 1e-12);
  EXPECT_NEAR(f.sigma_log_dex, std::sqrt(2.0) * d, 1e-12);
  EXPECT_NEAR(f.sigma_m_kg, std::pow(10.0, std::sqrt(2.0) * d) - 1.0, 1e-12);
  EXPECT_FALSE(fit_fixed_slope({}).ok());
}

TEST(FixedSlopeFit, BoundsWhereNoThresholdLiesInsideTheGrid) {
  // Sticking up to the grid's largest mass at v gives m_v1 > m_max v^(4/3); bouncing already at
  // the smallest mass gives m_v1 < m_min v^(4/3). The tightest over v < 10 m/s; 12.6 m/s is ignored.
  auto column = [](double v, bool above, double m_min, double m_max) {
    VelocityThreshold t{v, critical_mass({{m_min, above ? 1.0 : 0.0}, {m_max, above ? 1.0 : 0.0}})};
    return t;
  };
  const std::vector<VelocityThreshold> sticks = {column(2.0, true, 1.0, 4.0), column(5.0, true, 1.0, 3.0),
                                                 column(12.6, true, 1.0, 100.0)};
  const SlopeFit f = fit_fixed_slope(sticks);
  EXPECT_FALSE(f.ok());
  EXPECT_NEAR(f.m_v1_lower_kg, 3.0 * std::pow(5.0, 4.0 / 3.0), 1e-12);  // 3 * 8.55 > 4 * 2.52
  EXPECT_TRUE(std::isnan(f.m_v1_upper_kg));
  const std::vector<VelocityThreshold> bounces = {column(2.0, false, 2.0, 4.0), column(8.0, false, 1.0, 3.0)};
  const SlopeFit g = fit_fixed_slope(bounces);
  EXPECT_NEAR(g.m_v1_upper_kg, 2.0 * std::pow(2.0, 4.0 / 3.0), 1e-12);  // 5.04 < 1 * 16
  EXPECT_TRUE(std::isnan(g.m_v1_lower_kg));
}

TEST(BounceVelocity, ExponentAndPaperExample) {
  EXPECT_DOUBLE_EQ(v_bounce_m_s(3e-9, 3e-9), 1.0);                    // definition of m_v1
  EXPECT_NEAR(v_bounce_m_s(16.0, 1.0), 0.125, 1e-15);                  // exponent -3/4
  // 9.1: m(100 um, phi 0.4) = 1.676e-6 g and v_bounce = 0.0316 m/s. The spec gives no m_v1; the
  // pair implies m_v1 = m v^(4/3) = 1.676e-8 g (a factor 100 below m).
  EXPECT_NEAR(v_bounce_m_s(1.676e-6, 1.676e-8), 0.0316, 5e-5);
}

TEST(CompressivePressure, TatsuumaValues) {
  const double scale = pressure_scale_Pa(dustagg::Material::ice());
  EXPECT_NEAR(scale, 4.73741e5, 1.0);
  EXPECT_NEAR(phi_max(), 0.740480, 1e-6);
  EXPECT_NEAR(P_comp_Pa(0.40, scale), 3.119e5, 0.001e5);
  EXPECT_NEAR(P_comp_Pa(0.45, scale), 7.151e5, 0.001e5);
  EXPECT_NEAR(P_comp_Pa(0.50, scale), 1.7288e6, 0.0001e6);
}

TEST(PowerLaws, NoiseFreeExact) {
  const double scale = 4.73741e5, C = 2e-10, k = 3.5, A = 4e-12, kp = 1.2;
  std::vector<PhiPoint> by_phi, by_p;
  for (double phi : {0.4, 0.45, 0.5}) {
    by_phi.push_back({phi, C * std::pow(phi, k)});
    by_p.push_back({phi, A * std::pow(P_comp_Pa(phi, scale) / 1e5, kp)});
  }
  const PhiPowerLaw a = fit_m_v1_phi(by_phi);
  EXPECT_NEAR(a.k, k, 1e-10);
  EXPECT_NEAR(a.c_log10_kg, std::log10(C), 1e-10);
  EXPECT_NEAR(a.k_err, 0.0, 1e-8);
  const PcompPowerLaw b = fit_m_v1_pcomp(by_p, scale);
  EXPECT_NEAR(b.k_prime, kp, 1e-10);
  EXPECT_NEAR(b.A_kg() / A, 1.0, 1e-10);
  // Kothe et al. comparison (8.4): the inverse returns the pressure that gives a mass.
  const double P = 2.5e5;
  EXPECT_NEAR(b.P_comp_implied_Pa(b.m_v1_kg(P)) / P, 1.0, 1e-12);
  EXPECT_NEAR(b.P_comp_implied_Pa(A), 1e5, 1e-6);
}

TEST(PowerLaws, NoisyDataRecoveredWithinErrors) {
  // Many phi with 0.05 dex log-normal noise; seeded, so the test is deterministic.
  const double scale = 4.73741e5, C = 2e-10, k = 3.5, A = 4e-12, kp = 1.2, noise = 0.05;
  dustagg::Rng rng(20250205);
  std::vector<PhiPoint> by_phi, by_p;
  for (int i = 0; i < 12; ++i) {
    const double phi = 0.30 + 0.02 * i;
    by_phi.push_back({phi, C * std::pow(phi, k) * std::pow(10.0, noise * rng.normal())});
    by_p.push_back({phi, A * std::pow(P_comp_Pa(phi, scale) / 1e5, kp) * std::pow(10.0, noise * rng.normal())});
  }
  const PhiPowerLaw a = fit_m_v1_phi(by_phi);
  ASSERT_GT(a.k_err, 0.0);
  EXPECT_LT(std::abs(a.k - k), 3 * a.k_err) << "k = " << a.k << " +- " << a.k_err;
  EXPECT_LT(std::abs(a.c_log10_kg - std::log10(C)), 3 * a.c_err);
  const PcompPowerLaw b = fit_m_v1_pcomp(by_p, scale);
  ASSERT_GT(b.k_prime_err, 0.0);
  EXPECT_LT(std::abs(b.k_prime - kp), 3 * b.k_prime_err) << "k' = " << b.k_prime << " +- " << b.k_prime_err;
  EXPECT_LT(std::abs(b.log10_A_kg - std::log10(A)), 3 * b.log10_A_err);
}

// A synthetic study: per phi, m_v1 = C phi^k; each sample's f falls through 0.5 at
// m_crit = m_v1 v^-4/3 10^offset, offset = per-sample noise (dex).
std::vector<CellSamples> synthetic_study(double C, double k, double sample_noise_dex, uint64_t seed) {
  dustagg::Rng rng(seed);
  std::vector<CellSamples> cells;
  const int samples = 4;
  for (double phi : {0.4, 0.45, 0.5}) {
    const double m_v1 = C * std::pow(phi, k);
    std::vector<double> offset(samples);
    for (double& o : offset) o = sample_noise_dex * rng.normal();
    for (double m : log_masses(m_v1 * 0.01, m_v1 * 10, 25))
      for (double v : study_velocities()) {
        CellSamples c{phi, m, v, {}};
        for (double o : offset) c.f_gro.push_back(ramp(m, m_v1 * std::pow(v, -4.0 / 3.0) * std::pow(10.0, o)));
        cells.push_back(c);
      }
  }
  return cells;
}

TEST(StudyAnalysis, NoiseFreePipelineRecoversInputs) {
  const double C = 3e-9, k = 4.0;
  const StudyAnalysis a = analyse_thresholds(synthetic_study(C, k, 0.0, 1));
  ASSERT_EQ(a.per_phi.size(), 3u);
  for (const PhiAnalysis& p : a.per_phi) {
    EXPECT_EQ(p.thresholds.size(), 11u);
    EXPECT_EQ(p.fit.n_used, 7);
    EXPECT_NEAR(p.fit.m_v1_kg / (C * std::pow(p.phi, k)), 1.0, 1e-10) << "phi " << p.phi;
  }
  EXPECT_NEAR(a.phi_law.k, k, 1e-8);
  EXPECT_NEAR(a.phi_law.c_log10_kg, std::log10(C), 1e-8);
  EXPECT_TRUE(a.pcomp_law.ok());
}

TEST(StudyAnalysis, BootstrapIsDeterministic) {
  const std::vector<CellSamples> cells = synthetic_study(3e-9, 4.0, 0.1, 7);
  BootstrapOptions b;
  b.replicates = 200;
  b.seed = 42;
  const BootstrapResult r1 = bootstrap_thresholds(cells, b), r2 = bootstrap_thresholds(cells, b);
  ASSERT_EQ(r1.m_v1_kg.size(), 3u);
  for (std::size_t p = 0; p < 3; ++p) {
    EXPECT_EQ(r1.m_v1_kg[p].lo, r2.m_v1_kg[p].lo);
    EXPECT_EQ(r1.m_v1_kg[p].hi, r2.m_v1_kg[p].hi);
    EXPECT_EQ(r1.m_v1_kg[p].n_valid, 200);
    EXPECT_LE(r1.m_v1_kg[p].lo, r1.m_v1_kg[p].median);
    EXPECT_LE(r1.m_v1_kg[p].median, r1.m_v1_kg[p].hi);
  }
  EXPECT_EQ(r1.k.lo, r2.k.lo);
  EXPECT_EQ(r1.k.hi, r2.k.hi);
  EXPECT_EQ(r1.A_kg.lo, r2.A_kg.lo);
  EXPECT_EQ(r1.k_prime.hi, r2.k_prime.hi);
  EXPECT_LT(r1.k.lo, r1.k.hi);
  // Independent per-cell resampling is deterministic too, and depends on the seed. (Joint draws of
  // 4 sample ids have only 35 distinct outcomes, so two seeds can share every percentile.)
  b.joint_samples = false;
  const BootstrapResult i1 = bootstrap_thresholds(cells, b), i2 = bootstrap_thresholds(cells, b);
  EXPECT_EQ(i1.k.lo, i2.k.lo);
  EXPECT_EQ(i1.k.hi, i2.k.hi);
  b.seed = 43;
  EXPECT_NE(bootstrap_thresholds(cells, b).k.hi, i1.k.hi);
}

TEST(StudyAnalysis, PercentileInterpolates) {
  EXPECT_DOUBLE_EQ(percentile({3.0, 1.0, 2.0, 4.0}, 50), 2.5);
  EXPECT_DOUBLE_EQ(percentile({1.0, 2.0}, 16), 1.16);
  EXPECT_DOUBLE_EQ(percentile({5.0}, 84), 5.0);
  EXPECT_TRUE(std::isnan(percentile({}, 50)));
}

}  // namespace
