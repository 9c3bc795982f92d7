// The logistic threshold estimator (issue 20) on synthetic outcomes drawn from a known law
// P(bounce) = 1 / (1 + exp(-(ln m - mu) / w)) with fixed seeds: it recovers mu and w inside its
// profile intervals, the 68% interval covers the truth at about its nominal rate over replicas,
// separable and one-sided data are reported as such, and the sensitivity analysis recovers a
// known shift between a baseline and a paired variant.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "dustagg/engine/random.hpp"
#include "dustagg/study/logistic.hpp"
#include "dustagg/study/sensitivity.hpp"

using namespace dustagg;
using namespace dustagg::study;

namespace {

bool draw_bounce(Rng& rng, double x, double mu, double w) { return rng.uniform() < 1.0 / (1.0 + std::exp(-(x - mu) / w)); }

// `levels` masses spaced evenly in ln m over mu +- half_span, `per_level` runs each.
std::vector<Outcome> synthetic(Rng& rng, double mu, double w, int levels, int per_level, double half_span) {
  std::vector<Outcome> d;
  for (int i = 0; i < levels; ++i) {
    const double x = mu - half_span + 2 * half_span * i / (levels - 1);
    for (int k = 0; k < per_level; ++k) d.push_back({x, draw_bounce(rng, x, mu, w)});
  }
  return d;
}

}  // namespace

TEST(Logistic, RecoversTheLawInsideItsIntervals) {
  Rng rng(20);
  const double mu = std::log(1e-11), w = 0.3;
  const auto d = synthetic(rng, mu, w, 8, 12, 1.0);
  // A 68% interval misses the truth in one set of three by design (its calibration is the next
  // test); one set is checked against the 95% interval (log-likelihood drop 1.92).
  LogisticOptions o95;
  o95.delta_loglik = 1.92;
  const LogisticFit f = fit_logistic(d, o95);
  ASSERT_TRUE(f.ok);
  EXPECT_FALSE(f.separable);
  EXPECT_LT(f.mu_lo, mu);
  EXPECT_GT(f.mu_hi, mu);
  EXPECT_LT(f.w_lo, w);
  EXPECT_GT(f.w_hi, w);
  EXPECT_LT(f.mu_lo, f.mu);
  EXPECT_GT(f.mu_hi, f.mu);
  // 96 runs pin ln m_crit to about a tenth (the Fisher error is ~ w / sqrt(n p(1-p)) ~ 0.09).
  EXPECT_LT(f.mu_hi - f.mu_lo, 0.5);
  const LogisticFit f68 = fit_logistic(d);
  EXPECT_LT(f68.mu_hi - f68.mu_lo, f.mu_hi - f.mu_lo);
  EXPECT_DOUBLE_EQ(f68.mu, f.mu);
  // The MLE is a maximum: the log-likelihood is lower a little away from it in either parameter.
  EXPECT_GT(f.loglik, logistic_loglik(d, f.mu + 0.02, f.w));
  EXPECT_GT(f.loglik, logistic_loglik(d, f.mu - 0.02, f.w));
  EXPECT_GT(f.loglik, logistic_loglik(d, f.mu, f.w * 1.05));
  EXPECT_GT(f.loglik, logistic_loglik(d, f.mu, f.w / 1.05));
  // At the interval's ends the profile has dropped by 0.5, so the likelihood there at the fit's w is lower.
  EXPECT_LT(logistic_loglik(d, f.mu_lo, f.w), f.loglik - 1.92 + 1e-9);
}

// Over 200 replicas of a small study (6 radii x 6 samples, about a campaign's size), the 68.3%
// profile interval of mu covers the truth at its nominal rate: binomial sd sqrt(.68 .32 / 200) = 0.033,
// so 0.58-0.78 is three sd. Replicas that happen to be separable are counted with their gap
// interval (also what a user would get). (Over 600 replicas of this and two other designs the
// coverage of mu was 0.67-0.70, that of w 0.65-0.67.)
TEST(Logistic, ProfileIntervalCoversAtItsNominalRate) {
  Rng rng(2020);
  const double mu = 0.0, w = 0.25;
  int covered_mu = 0, covered_w = 0, fitted = 0;
  for (int rep = 0; rep < 200; ++rep) {
    const auto d = synthetic(rng, mu, w, 6, 6, 0.8);
    const LogisticFit f = fit_logistic(d);
    if (!f.ok) continue;
    ++fitted;
    if (f.mu_lo < mu && mu < f.mu_hi) ++covered_mu;
    if (f.w_lo < w && (w < f.w_hi || !std::isfinite(f.w_hi))) ++covered_w;
  }
  ASSERT_GE(fitted, 195);
  const double c_mu = static_cast<double>(covered_mu) / fitted, c_w = static_cast<double>(covered_w) / fitted;
  RecordProperty("coverage_mu", std::to_string(c_mu));
  RecordProperty("coverage_w", std::to_string(c_w));
  EXPECT_GT(c_mu, 0.58) << "mu coverage " << c_mu;
  EXPECT_LT(c_mu, 0.78) << "mu coverage " << c_mu;
  // The width's interval covers a little less than nominal in small samples (its MLE is biased low).
  EXPECT_GT(c_w, 0.55) << "w coverage " << c_w;
  EXPECT_LT(c_w, 0.78) << "w coverage " << c_w;
}

TEST(Logistic, SeparableDataGiveTheGapNotAZeroWidthPoint) {
  const std::vector<Outcome> d{{1, false}, {1, false}, {2, false}, {3, true}, {4, true}, {4, true}};
  const LogisticFit f = fit_logistic(d);
  ASSERT_TRUE(f.ok);
  EXPECT_TRUE(f.separable);
  EXPECT_DOUBLE_EQ(f.mu, 2.5);
  EXPECT_DOUBLE_EQ(f.x_stick_max, 2);
  EXPECT_DOUBLE_EQ(f.x_bounce_min, 3);
  // The profile at w >= w_min falls by 0.5 just inside the gap's ends (a run on the wrong side
  // costs ln 2 > 0.5).
  EXPECT_NEAR(f.mu_lo, 2, 0.01);
  EXPECT_NEAR(f.mu_hi, 3, 0.01);
  EXPECT_EQ(f.w_lo, 0.0);
  EXPECT_GT(f.w_hi, 0.0);
}

TEST(Logistic, OneSidedAndReversedDataHaveNoFit) {
  const LogisticFit s = fit_logistic({{1, false}, {2, false}});
  EXPECT_FALSE(s.ok);
  EXPECT_TRUE(s.all_stick);
  EXPECT_DOUBLE_EQ(s.x_max, 2);
  const LogisticFit b = fit_logistic({{1, true}, {2, true}});
  EXPECT_FALSE(b.ok);
  EXPECT_TRUE(b.all_bounce);
  // Bouncing at small mass and sticking at large: no threshold of this law.
  const LogisticFit r = fit_logistic({{1, true}, {1, true}, {1, false}, {2, false}, {2, false}, {2, true}, {3, false}});
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(r.no_trend);
  // The point estimator agrees with the full fit on an ordinary set.
  Rng rng(5);
  const auto d = synthetic(rng, 1.0, 0.5, 5, 10, 1.5);
  const LogisticFit full = fit_logistic(d), pt = fit_logistic_point(d);
  ASSERT_TRUE(full.ok && pt.ok);
  EXPECT_DOUBLE_EQ(full.mu, pt.mu);
  EXPECT_DOUBLE_EQ(full.w, pt.w);
}

// The sensitivity analysis on synthetic runs: a baseline with m_crit(v) = m_v1 v^-4/3 and a paired
// variant whose threshold is twice as large (the same samples and outcome draws, masses halved).
TEST(Sensitivity, RecoversAKnownShiftAndTheJointLaw) {
  Rng rng(7);
  const double m_v1 = 2e-10, w = 0.2;
  StudyRuns base, var;
  base.name = "baseline";
  var.name = "twice";
  var.shares = VariantShares::Spheres;
  var.changed = {{"collision.dt", "0.05"}};
  base.samples = var.samples = 8;
  const std::vector<double> radii{10, 11, 12, 13, 14, 15, 16, 17};
  for (double v : {6.0, 8.0}) {
    const double mu = std::log(m_v1) - 4.0 / 3.0 * std::log(v);
    for (std::size_t i = 0; i < radii.size(); ++i)
      for (int k = 1; k <= 8; ++k) {
        CollisionRecord r;
        r.phi = 0.5; r.v_m_s = v; r.radius_r1 = radii[i]; r.sample = k;
        // Masses from 0.8 below the baseline's threshold to 1.2 above (the variant's is ln 2 above).
        r.mass_g = std::exp(mu - 0.8 + 2.0 * static_cast<double>(i) / static_cast<double>(radii.size() - 1));
        const double u = rng.uniform();
        r.f_gro = u < 1.0 / (1.0 + std::exp(-(std::log(r.mass_g) - mu) / w)) ? 0.0 : 1.0;
        base.runs.push_back(r);
        // The variant: the same draw u against a threshold twice as large.
        r.f_gro = u < 1.0 / (1.0 + std::exp(-(std::log(r.mass_g) - mu - std::log(2.0)) / w)) ? 0.0 : 1.0;
        var.runs.push_back(r);
      }
  }
  SensitivityOptions opt;
  opt.fit_v_max_m_s = 13;
  opt.bootstrap = 40;
  const auto s = analyse_sensitivity({base, var}, opt);
  ASSERT_EQ(s["studies"].size(), 2u);
  const auto& b = s["studies"][0];
  const auto& t = s["studies"][1];
  EXPECT_TRUE(t["paired"].get<bool>());
  bool saw_m_v1 = false;
  for (const auto& row : b["rows"]) {
    if (row["quantity"] != "m_v1") continue;
    saw_m_v1 = true;
    // Within three half-widths of the 68% interval (about three sd), in ln m.
    const auto& lg = row["logistic"];
    const double half = 0.5 * std::log(lg["profile_hi_g"].get<double>() / lg["profile_lo_g"].get<double>());
    EXPECT_LT(std::abs(std::log(lg["value_g"].get<double>() / m_v1)), 3 * half) << row.dump();
    EXPECT_LT(half, 0.15) << row.dump();
  }
  EXPECT_TRUE(saw_m_v1);
  auto half_width = [](const nlohmann::json& lg) {
    return 0.5 * std::log(lg["profile_hi_g"].get<double>() / lg["profile_lo_g"].get<double>());
  };
  for (std::size_t r = 0; r < t["rows"].size(); ++r) {
    const auto& row = t["rows"][r];
    const auto& brow = b["rows"][r];
    ASSERT_EQ(row["quantity"], brow["quantity"]);
    const auto& sh = row["shift"]["logistic"];
    ASSERT_TRUE(sh["ratio"].is_number()) << row.dump();
    EXPECT_DOUBLE_EQ(sh["ratio"].get<double>(), row["logistic"]["value_g"].get<double>() / brow["logistic"]["value_g"].get<double>());
    // Within three sd of the two thresholds' errors combined (the outcomes share their random
    // draws but sit at other masses relative to the two thresholds, so their errors are not
    // those of one fit). The bootstrap's interval over 8 sample ids is narrower than that: with
    // few samples a percentile bootstrap over them under-covers (docs/sensitivity.md).
    const double sd = std::hypot(half_width(row["logistic"]), half_width(brow["logistic"]));
    EXPECT_LT(std::abs(std::log(sh["ratio"].get<double>() / 2.0)), 3 * sd) << row.dump();
    EXPECT_LT(sh["bootstrap"]["lo"].get<double>(), sh["bootstrap"]["hi"].get<double>()) << row.dump();
    EXPECT_EQ(sh["bootstrap"]["n_valid"].get<int>(), 40) << row.dump();
  }
  const std::string csv = sensitivity_csv(s);
  EXPECT_NE(csv.find("twice,collision.dt = 0.05,spheres,0.5,m_v1,,logistic,"), std::string::npos) << csv;
}

// A variant that ran part of the baseline's cells (one velocity, a cell missing) is compared with the
// baseline on the cells both ran: a variant identical to the baseline there shifts by exactly 1,
// whatever the baseline's other cells say.
TEST(Sensitivity, ShiftsAreTakenOnTheCellsBothRan) {
  Rng rng(11);
  StudyRuns base, same;
  base.name = "baseline";
  same.name = "narrow";
  same.shares = VariantShares::Spheres;
  same.changed = {{"collision.dt", "0.050000000000000003"}};  // as toml++ records 0.05; shown as 0.05
  same.grid = "velocities_m_per_s = [8]";
  base.samples = same.samples = 6;
  for (double v : {6.0, 8.0})
    for (int i = 0; i < 8; ++i)
      for (int k = 1; k <= 6; ++k) {
        CollisionRecord r;
        r.phi = 0.5; r.v_m_s = v; r.radius_r1 = 10 + i; r.sample = k;
        r.mass_g = std::exp(-24.0 + 0.25 * i);
        r.f_gro = rng.uniform() < 1.0 / (1.0 + std::exp(-(std::log(r.mass_g) + 23.0) / 0.3)) ? 0.0 : 1.0;
        base.runs.push_back(r);
        // The variant: the baseline's outcomes at 8 m/s, but without its largest cell of sample 1.
        if (v == 8.0 && !(i == 7 && k == 1)) same.runs.push_back(r);
      }
  SensitivityOptions opt;
  opt.fit_v_max_m_s = 13;
  opt.bootstrap = 30;
  const auto s = analyse_sensitivity({base, same}, opt);
  const auto& t = s["studies"][1];
  EXPECT_EQ(t["collisions"].get<std::size_t>(), 47u);
  EXPECT_EQ(t["common_collisions"].get<std::size_t>(), 47u);
  EXPECT_EQ(t["grid"], "velocities_m_per_s = [8]");
  int rows = 0;
  for (const auto& row : t["rows"]) {
    ++rows;
    for (const char* est : {"logistic", "interpolation"}) {
      const auto& sh = row["shift"][est];
      ASSERT_TRUE(sh["ratio"].is_number()) << est << " " << row.dump();
      EXPECT_EQ(sh["ratio"].get<double>(), 1.0) << est << " " << row.dump();
      EXPECT_EQ(sh["bootstrap"]["lo"].get<double>(), 1.0) << est;
      EXPECT_EQ(sh["bootstrap"]["hi"].get<double>(), 1.0) << est;
      EXPECT_EQ(sh["variant_g"], sh["baseline_g"]) << est;
    }
  }
  EXPECT_EQ(rows, 2);  // m_crit at 8 m/s and m_v1 from it; nothing at 6 m/s
  // The baseline's own rows still use all its runs (both velocities): its m_v1 is not the one
  // on the cells it shares with the variant.
  auto m_v1_row = [](const nlohmann::json& st) {
    for (const auto& row : st["rows"]) if (row["quantity"] == "m_v1") return row;
    return nlohmann::json();
  };
  EXPECT_NE(m_v1_row(s["studies"][0])["logistic"]["value_g"], m_v1_row(t)["shift"]["logistic"]["baseline_g"]);
  const std::string table = sensitivity_table(s);
  EXPECT_NE(table.find("narrow (collision.dt = 0.05; on velocities_m_per_s = [8]; shares spheres, 47 collisions, 47 on cells "
                       "the baseline ran)"), std::string::npos) << table;
}
