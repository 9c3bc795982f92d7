// The sequential design of a threshold search and the samples beyond cells (issue 28), on
// synthetic outcomes from a known law P(bounce | x) = 1 / (1 + exp(-(x - mu) / w)), x = ln m +
// (4/3) ln v, drawn per point from a hash of the point and a replica seed (so an outcome is a
// fixed property of its point, as a collision's is of its sphere and seed):
// - the design reaches the requested precision, and against the fixed 4-sample grid on the same
//   truth it buys the grid's interval for fewer particle-steps (the ratio is printed);
// - its plan is the same whichever runs finish first, and every plan is a prefix of the later ones;
// - the random-cell logistic recovers a known between-cell scatter, and finds none where there is none;
// - the planner keeps cut 1's ids and seeds, and adds cuts and the design's tasks; the paper's
//   bootstrap draws a cell with all its cuts.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <variant>
#include <vector>

#include "dustagg/engine/random.hpp"
#include "dustagg/study/logistic.hpp"
#include "dustagg/study/logistic_random_effect.hpp"
#include "dustagg/study/search_design.hpp"
#include "dustagg/study/study_file.hpp"
#include "dustagg/study/tasks.hpp"
#include "dustagg/study/thresholds.hpp"
#include "small_study_file.hpp"

using namespace dustagg;
using namespace dustagg::study;
namespace fs = std::filesystem;

namespace {

constexpr double kPhi = 0.5;
// The lead's phi = 0.5 set-up: ladder 16-28 r1 at 7.96 and 10 m/s; masses in units of m1.
DesignSpace space(int cells, int cuts) {
  DesignSpace s;
  s.radii_r1 = design_radii({16, 28}, 0.2);
  s.velocities = {7.9621, 10.0};
  s.cells = cells;
  s.cuts = cuts;
  s.x_of = [](double R, double v) { return std::log(kPhi * R * R * R) + (4.0 / 3.0) * std::log(v); };
  // study/schedule.hpp's estimates: a collision to t_end = 6.4e3 R / v, a sphere's 1.5e4 t_c, dt 0.1.
  s.collision_cost = [](double R, double v) { return 2 * kPhi * R * R * R * 6.4e3 * R / v / 0.1; };
  s.sphere_cost = [](double R) { return kPhi * R * R * R * 1.5e4 / 0.1; };
  return s;
}

struct Truth {
  double mu, w;
  uint64_t seed;
  std::map<int, double> cell_shift;  // latent shift per cell (0 if absent)
  bool bounce(const DesignPoint& p, double x) const {
    uint64_t h = seed;
    for (uint64_t v : {static_cast<uint64_t>(std::llround(p.radius_r1 * 10)), static_cast<uint64_t>(std::llround(p.v_m_s * 1e4)),
                       static_cast<uint64_t>(p.cell), static_cast<uint64_t>(p.cut)}) {
      h = (h ^ v) * 0x9E3779B97F4A7C15ull;
      h ^= h >> 29;
    }
    Rng rng(h);
    const auto it = cell_shift.find(p.cell);
    const double u = (x - mu) / w + (it == cell_shift.end() ? 0.0 : it->second);
    return rng.uniform() < 1.0 / (1.0 + std::exp(-u));
  }
};

struct DesignRun {
  std::vector<DesignPoint> points;  // in the order they finished
  DesignPlan plan;
  double cost = 0;
  int plans = 0;
};

// Runs the design to its end: each round plans, then finishes the pending points (all of them,
// or only the last pending one, to change the order in which results arrive).
DesignRun drive(const DesignSpace& s, const DesignOptions& o, const Truth& truth, bool one_at_a_time) {
  std::map<std::tuple<double, double, int, int>, Outcome> done;
  auto key = [](const DesignPoint& p) { return std::make_tuple(p.radius_r1, p.v_m_s, p.cell, p.cut); };
  const DesignResult result = [&](const DesignPoint& p) -> std::optional<Outcome> {
    const auto it = done.find(key(p));
    if (it == done.end()) return std::nullopt;
    return it->second;
  };
  DesignRun run;
  std::set<std::tuple<double, int, int>> spheres;
  std::vector<std::vector<DesignPoint>> previous;
  for (;;) {
    run.plan = plan_design(s, o, result);
    ++run.plans;
    // Every plan holds the previous one's batches unchanged (the scheduler's replanning needs it).
    EXPECT_GE(run.plan.batches.size(), previous.size());
    for (std::size_t j = 0; j < previous.size() && j < run.plan.batches.size(); ++j) EXPECT_EQ(run.plan.batches[j], previous[j]);
    previous = run.plan.batches;
    std::vector<DesignPoint> pending;
    for (const auto& b : run.plan.batches)
      for (const auto& p : b) if (!done.count(key(p))) pending.push_back(p);
    if (pending.empty()) break;
    if (one_at_a_time) pending = {pending.back()};
    for (const auto& p : pending) {
      const double x = s.x_of(p.radius_r1, p.v_m_s);
      done[key(p)] = {x, truth.bounce(p, x)};
      run.points.push_back(p);
      run.cost += s.collision_cost(p.radius_r1, p.v_m_s);
      if (spheres.insert({p.radius_r1, p.cell, p.cut}).second) run.cost += s.sphere_cost(p.radius_r1);
    }
    if (run.plans > 10000) { ADD_FAILURE() << "the design does not end"; break; }
  }
  EXPECT_TRUE(run.plan.settled);
  return run;
}

double half_width(const LogisticFit& f) { return std::max(f.mu_hi - f.mu, f.mu - f.mu_lo); }

// The fixed 4-sample grid: every candidate radius at every velocity on four cells.
struct GridResult {
  LogisticFit fit;
  double cost = 0;
  int runs = 0;
};
GridResult grid(const DesignSpace& s, const Truth& truth) {
  GridResult g;
  std::vector<Outcome> d;
  for (double R : s.radii_r1)
    for (int k = 1; k <= 4; ++k) {
      g.cost += s.sphere_cost(R);
      for (double v : s.velocities) {
        const DesignPoint p{R, v, k, 1};
        const double x = s.x_of(R, v);
        d.push_back({x, truth.bounce(p, x)});
        g.cost += s.collision_cost(R, v);
        ++g.runs;
      }
    }
  g.fit = fit_logistic(d);
  return g;
}

}  // namespace

TEST(SearchDesign, CandidateRadiiSubdivideTheLadder) {
  EXPECT_EQ(design_radii({16, 28}, 0.2), (std::vector<double>{16, 18.4, 21.2, 24.3, 28}));
  EXPECT_EQ(design_radii({20, 16, 20}, 0.3), (std::vector<double>{16, 20}));  // 1.25 <= 1.3: nothing between
}

TEST(SearchDesign, ReachesThePrecisionWhateverTheOrderOfResults) {
  const DesignSpace s = space(4, 4);
  DesignOptions o;
  o.precision = 1.5;
  o.batch = 2;
  const Truth truth{11.2, 0.4, 7, {}};
  const DesignRun a = drive(s, o, truth, false);
  const DesignRun b = drive(s, o, truth, true);
  EXPECT_EQ(a.plan.why, "precision");
  EXPECT_TRUE(reaches_precision(a.plan.fit, o.precision)) << half_width(a.plan.fit);
  // The same results give the same plan: finishing the runs one at a time, last planned first,
  // ends with the same collisions in the same batches.
  EXPECT_EQ(a.plan.batches, b.plan.batches);
  EXPECT_GT(b.plans, a.plans);
  // Both velocities alike (within one run), and more than one cell.
  std::map<double, int> per_v;
  std::set<int> cells;
  for (const auto& p : a.points) { ++per_v[p.v_m_s]; cells.insert(p.cell); }
  ASSERT_EQ(per_v.size(), 2u);
  EXPECT_LE(std::abs(per_v.begin()->second - per_v.rbegin()->second), 1);
  EXPECT_EQ(cells.size(), 4u);
}

TEST(SearchDesign, BudgetAndCandidatesEndIt) {
  DesignOptions o;
  o.precision = 1.01;  // out of reach
  o.budget = 7;
  const Truth truth{11.2, 0.4, 3, {}};
  const DesignRun r = drive(space(2, 1), o, truth, false);
  EXPECT_EQ(r.plan.why, "budget");
  EXPECT_EQ(r.points.size(), 7u);
  o.budget = 0;
  const DesignRun all = drive(space(1, 1), o, truth, false);  // 5 radii x 2 velocities x 1 cell
  EXPECT_EQ(all.plan.why, "candidates");
  EXPECT_EQ(all.points.size(), 10u);
}

// The comparison: over replicas of the same truth, the fixed 4-sample grid (5 radii x 2
// velocities x 4 cells = 40 runs) gives an interval; the design asked for that interval's width
// gets it for fewer particle-steps.
TEST(SearchDesign, BuysTheGridsIntervalForFewerParticleSteps) {
  const DesignSpace s = space(4, 4);
  int reached = 0, replicas = 0;
  double grid_cost = 0, design_cost = 0, grid_runs = 0, design_runs = 0, grid_half = 0, design_half = 0;
  for (uint64_t seed = 1; seed <= 16; ++seed) {
    const Truth truth{11.0 + 0.05 * static_cast<double>(seed % 7), 0.4, seed, {}};
    const GridResult g = grid(s, truth);
    if (!g.fit.ok || g.fit.separable || !std::isfinite(half_width(g.fit))) continue;
    DesignOptions o;
    o.precision = std::exp(half_width(g.fit));
    const DesignRun r = drive(s, o, truth, false);
    ++replicas;
    reached += reaches_precision(r.plan.fit, o.precision);
    grid_cost += g.cost;
    design_cost += r.cost;
    grid_runs += g.runs;
    design_runs += static_cast<double>(r.points.size());
    grid_half += half_width(g.fit);
    design_half += half_width(r.plan.fit);
  }
  ASSERT_GE(replicas, 12);
  std::printf("design vs fixed 4-sample grid over %d replicas: particle-steps x%.2f (%.3g vs %.3g), collisions x%.2f "
              "(%.1f vs %.1f), mean half-width of ln m_v1 %.3f vs %.3f; precision reached in %d\n",
              replicas, design_cost / grid_cost, design_cost / replicas, grid_cost / replicas, design_runs / grid_runs,
              design_runs / replicas, grid_runs / replicas, design_half / replicas, grid_half / replicas, reached);
  EXPECT_EQ(reached, replicas);
  EXPECT_LT(design_cost, 0.75 * grid_cost);
}

TEST(RandomCell, GaussHermiteIntegratesPolynomialsExactly) {
  std::vector<double> t, w;
  gauss_hermite(24, t, w);
  double m0 = 0, m2 = 0, m4 = 0;
  for (std::size_t i = 0; i < t.size(); ++i) { m0 += w[i]; m2 += w[i] * t[i] * t[i]; m4 += w[i] * std::pow(t[i], 4); }
  EXPECT_NEAR(m0, std::sqrt(M_PI), 1e-12);
  EXPECT_NEAR(m2, std::sqrt(M_PI) / 2, 1e-12);
  EXPECT_NEAR(m4, 3 * std::sqrt(M_PI) / 4, 1e-11);
}

namespace {
// `cells` cells of `runs` runs each, spread over mu +- 1.2, every cell's threshold shifted by a
// normal draw of sd tau (latent scale).
std::vector<ClusteredOutcome> clustered(uint64_t seed, double tau, int cells, int runs) {
  Rng rng(seed);
  const double mu = 0, w = 0.4;
  std::vector<ClusteredOutcome> d;
  for (int k = 0; k < cells; ++k) {
    const double u = tau * rng.normal();
    for (int i = 0; i < runs; ++i) {
      const double x = mu - 1.2 + 2.4 * i / (runs - 1);
      d.push_back({x, rng.uniform() < 1.0 / (1.0 + std::exp(-((x - mu) / w + u))), k});
    }
  }
  return d;
}
}  // namespace

TEST(RandomCell, RecoversABetweenCellScatterAndFindsNoneWhereThereIsNone) {
  const RandomCellFit with = fit_logistic_random_cell(clustered(5, 2.0, 40, 10));
  ASSERT_TRUE(with.ok);
  std::printf("tau = 2: estimate %.2f [%.2f, %.2f], rho %.3f\n", with.tau, with.tau_lo, with.tau_hi, with.rho);
  EXPECT_EQ(with.cells, 40);
  EXPECT_GT(with.tau_lo, 0.8) << with.tau;  // the scatter is resolved from zero
  EXPECT_LT(with.tau_lo, 2.0);
  EXPECT_GT(with.tau_hi, 2.0);
  EXPECT_GT(with.loglik - with.loglik_tau0, 2.0);
  EXPECT_NEAR(with.w, 0.4, 0.15);
  const RandomCellFit none = fit_logistic_random_cell(clustered(6, 0.0, 40, 10));
  ASSERT_TRUE(none.ok);
  EXPECT_EQ(none.tau_lo, 0.0);
  EXPECT_LT(none.tau, 0.8);
  EXPECT_LT(none.tau_hi, 1.6);
  // Two-stage sampling: no scatter between cells, no limit on the runs per cell worth making.
  EXPECT_TRUE(std::isinf(optimal_runs_per_cell(0, 10, 1)));
  EXPECT_NEAR(optimal_runs_per_cell(0.5, 16, 1), 4.0, 1e-12);
}

// ---- The planner: cuts and the design's tasks ----------------------------------------------

namespace {
std::string write_study(const std::string& name, const std::string& grid_extra, const std::string& extra = "") {
  std::string text = test::small_study_text("cuts", 5);
  const std::string at = "[grid]\n";
  text.insert(text.find(at) + at.size(), grid_extra);
  return test::write_small_study("cuts", name, text + extra);
}
std::map<std::string, std::string> requests_by_id(const std::vector<StudyTask>& tasks) {
  std::map<std::string, std::string> m;
  for (const auto& t : tasks) m[t.id] = request_json(t.request).dump();
  return m;
}
}  // namespace

TEST(Cuts, CutOneKeepsTheIdsAndSeedsOfAStudyWithoutCuts) {
  const std::string dir = (fs::temp_directory_path() / ("dustagg_cuts_dir_" + std::to_string(::getpid()))).string();
  const auto one = requests_by_id(plan_study(read_study_file(write_study("one", "")), dir));
  const auto three = plan_study(read_study_file(write_study("three", "cuts_per_cell = 3\n")), dir);
  const auto by_id = requests_by_id(three);
  for (const auto& [id, req] : one) {
    ASSERT_TRUE(by_id.count(id)) << id;
    EXPECT_EQ(by_id.at(id), req) << id;
  }
  // 2 cells x 2 radii x 3 cuts spheres, each at both velocities; every sphere seed distinct.
  std::set<uint64_t> seeds;
  int spheres = 0, collisions = 0;
  for (const auto& t : three) {
    if (const auto* s = std::get_if<SphereRequest>(&t.request)) { ++spheres; seeds.insert(s->seed); }
    if (t.stage == Stage::Collide) ++collisions;
  }
  EXPECT_EQ(spheres, 12);
  EXPECT_EQ(seeds.size(), 12u);
  EXPECT_EQ(collisions, 24);
  EXPECT_TRUE(find_task(three, "sphere_phi0.5_R5_s2_c3"));
  EXPECT_TRUE(find_task(three, "collide_phi0.5_R6_s1_c2_v12.000"));
  // The study recorded in a directory before cuts existed still matches (the key is written only when set).
  EXPECT_FALSE(study_json(read_study_file(write_study("one_again", ""))).contains("cuts_per_cell"));
}

TEST(Cuts, TheDesignPlansItsFirstBatchesAndTheOtherVelocitiesBisect) {
  const std::string dir = (fs::temp_directory_path() / ("dustagg_design_dir_" + std::to_string(::getpid()))).string();
  const StudySpec s = read_study_file(
      write_study("design", "mode = \"search\"\nsearch_precision = 1.3\nsearch_batch = 3\ncuts_per_cell = 2\n", "[analysis]\nfit_v_max_m_per_s = 10\n"));
  const auto tasks = plan_study(s, dir);
  int at_2 = 0, at_12 = 0;
  for (const auto& t : tasks)
    if (t.stage == Stage::Collide) (t.v_m_s < 10 ? at_2 : at_12) += 1;
  // Nothing finished: the design's first two batches (placed before any outcome) at 2 m/s; the
  // 12 m/s column (above fit_v_max) climbs its ladder as before, its first rung on every cut.
  EXPECT_EQ(at_2, 6);
  EXPECT_EQ(at_12, 4);
  EXPECT_EQ(plan_study(s, dir).size(), tasks.size());
}

TEST(Cuts, DesignKeysAreChecked) {
  EXPECT_THROW(read_study_file(write_study("bad1", "search_precision = 1.3\n")), std::exception);  // not a search
  EXPECT_THROW(read_study_file(write_study("bad2", "mode = \"search\"\nsearch_precision = 0.9\n")), std::exception);
  EXPECT_THROW(read_study_file(write_study("bad3", "mode = \"search\"\nsearch_batch = 2\n")), std::exception);
  EXPECT_THROW(read_study_file(write_study("bad4", "cuts_per_cell = 0\n")), std::exception);
}

// The paper's bootstrap with cuts: a cell's cuts are drawn together. One column, two masses; at the
// larger, cell 1's two cuts bounce and cell 2's stick. A crossing (mean f < 0.5) needs cell 1 in
// both draws of two cells (1/4 of the replicates), against 5/16 when the four runs are drawn as
// independent units (at least three draws of cell 1's two runs).
TEST(Cuts, ThePapersBootstrapDrawsACellWithItsCuts) {
  const std::vector<CellSamples> cells{{0.5, 1e-14, 5.0, {1, 1, 1, 1}}, {0.5, 2e-14, 5.0, {0, 0, 1, 1}}};
  BootstrapOptions b;
  b.replicates = 8000;
  b.cluster = 2;
  const double by_cell = bootstrap_thresholds(cells, b).m_v1_kg[0].n_valid / 8000.0;
  b.cluster = 1;
  const double by_run = bootstrap_thresholds(cells, b).m_v1_kg[0].n_valid / 8000.0;
  EXPECT_NEAR(by_cell, 0.25, 0.02);   // binomial sd 0.005
  EXPECT_NEAR(by_run, 0.3125, 0.02);
  b.cluster = 3;
  EXPECT_THROW(bootstrap_thresholds(cells, b), std::invalid_argument);  // 4 runs are not whole cells of 3
}
