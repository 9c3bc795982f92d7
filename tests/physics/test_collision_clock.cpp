// The collision driver's clock and initial energy (collide/collision_run.cpp) against their
// formulas, evaluated here in SI from the numbers of docs/physics.md and not from the code's constants:
//   t_end = C_end (R_agg/r1) (v / 1 m/s)^-1 t_c, C_end = 6.4e3 (7, A2), t_c = 2.73617e-10 s (1.2);
//   the footnote time t_end / 3.85 (7, A2), where f_gro is measured a second time (A29);
//   steps = ceil(t_end / dt);
//   K_ini = mu v^2 / 2, mu = m1 n1 n2 / (n1 + n2), m1 = (4 pi / 3) rho1 r1^3 (1.1, 8.6; m_agg v^2 / 4
//   for equal bodies);
// and the values of Section 10 item 18: t_end(110 r1, 2 m/s) = 3.52e5 t_c = 96.3 us, 19.3 us at
// 10 m/s, 9.63 us at 20 m/s.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <vector>

#include <unistd.h>

#include "dustagg/collide/collision_run.hpp"
#include "dustagg/prepare/cpe.hpp"
#include "outcome_oracle.hpp"

namespace fs = std::filesystem;
using namespace dustagg;

namespace {

constexpr double kTcSeconds = 2.73617e-10;  // docs/physics.md 1.2, six digits
constexpr double kTcRel = 5e-6;             // what six digits of t_c allow
const double kM1Kg = 4.0 / 3.0 * std::numbers::pi * 1.0e3 * 1e-21;  // (4 pi/3) rho1 r1^3, Table 1

fs::path test_root() { return fs::temp_directory_path() / ("dustagg-test-clock-" + std::to_string(::getpid())); }

std::string sphere_file(const std::string& name, double radius, uint64_t seed) {
  fs::create_directories(test_root());
  const std::string path = (test_root() / name).string();
  AggregateFile f;
  f.material = Material::ice();
  CpeOptions opt;
  opt.radius_r1 = radius;
  opt.phi = 0.5;
  opt.seed = seed;
  f.agg = build_cpe(opt, derive_constants(f.material));
  f.properties["radius_r1"] = radius;
  write_aggregate_file(path, f);
  return path;
}

CollisionInputs inputs(const std::string& a, const std::string& b) {
  CollisionInputs in;
  in.path_a = a;
  in.path_b = b;
  in.a = read_aggregate_file(a);
  in.b = read_aggregate_file(b);
  return in;
}

nlohmann::json summary_of(const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  return nlohmann::json::parse(in);
}

fs::path fresh(const std::string& name) {
  const fs::path d = test_root() / name;
  fs::remove_all(d);
  return d;
}

}  // namespace

TEST(CollisionClock, DefaultsAreThePapersEndCoefficientAndFootnoteFactor) {
  const CollisionConfig c;
  EXPECT_EQ(c.end_coefficient, 6.4e3);
  EXPECT_EQ(c.footnote_factor, 3.85);
  EXPECT_EQ(c.dt, 0.1);
}

// Item 18 through the driver: a nominal R_agg = 110 r1 (the config's radius, whatever the bodies'
// size) at 2, 10 and 20 m/s. The driver reports t_end and the step count with its first progress;
// the test then stops it (the callbacks' stop: no clock involved).
TEST(CollisionClock, TEndOfItem18) {
  const std::string a = sphere_file("r3a.agg", 3, 1);
  struct Row {
    double v, t_end_tc, t_end_us;
    int64_t steps;
  };
  for (const Row& r : {Row{2, 3.52e5, 96.3, 3520000}, Row{10, 7.04e4, 19.3, 704000}, Row{20, 3.52e4, 9.63, 352000}}) {
    SCOPED_TRACE(r.v);
    CollisionConfig cfg;
    cfg.v_imp_m_s = r.v;
    cfg.radius_r1 = 110;
    cfg.progress = false;
    CollisionCallbacks cb;
    int stops = 0;
    CollisionProgress first;
    cb.stop = [&] { return ++stops == 2; };
    cb.progress = [&](const CollisionProgress& p) {
      if (first.n_steps == 0) first = p;
    };
    const fs::path dir = fresh("item18");
    ASSERT_EQ(run_collision(cfg, inputs(a, a), dir.string(), cb), RunStatus::Interrupted);
    ASSERT_GT(first.n_steps, 0) << "no progress before the stop";
    const double t_end_s = 6.4e3 * 110 / r.v * kTcSeconds;
    EXPECT_NEAR(first.t_end_s, t_end_s, kTcRel * t_end_s);
    EXPECT_NEAR(first.t_end_s / kTcSeconds, r.t_end_tc, kTcRel * r.t_end_tc);
    EXPECT_NEAR(first.t_end_s * 1e6, r.t_end_us, 0.005 * r.t_end_us);  // the spec prints 3 digits
    EXPECT_EQ(first.n_steps, r.steps);  // t_end / dt, here an integer
    // Samples: about 2000 per run by default, the first after n_steps / 2000 steps.
    EXPECT_EQ(first.step, r.steps / 2000);
  }
}

// A whole run of two unequal bodies, short enough that they never meet (the gap of 1 r1 takes
// 1 r1 / v = 523 t_c to close at 0.7 m/s; t_end is 42.9 t_c): t_end from body a's radius, the
// step count rounded up, the footnote time, K_ini with the reduced mass, and f_gro = 0 at both times
// (the largest cluster is the larger body).
TEST(CollisionClock, AWholeRunOfUnequalBodies) {
  const std::string a = sphere_file("r3b.agg", 3, 2), b = sphere_file("r4b.agg", 4, 3);
  const CollisionInputs in = inputs(a, b);
  const std::size_t n1 = in.a.agg.size(), n2 = in.b.agg.size();
  ASSERT_NE(n1, n2);
  CollisionConfig cfg;
  cfg.v_imp_m_s = 0.7;
  cfg.end_coefficient = 10;
  cfg.progress = false;
  const fs::path dir = fresh("unequal");
  std::atomic<bool> go{false};
  ASSERT_EQ(run_collision(cfg, in, dir.string(), go), RunStatus::Finished);
  const auto s = summary_of(dir);
  const double t_end_tc = 10 * 3 / 0.7;  // 42.857 t_c
  EXPECT_NEAR(s["t_end_s"].get<double>(), t_end_tc * kTcSeconds, kTcRel * t_end_tc * kTcSeconds);
  EXPECT_EQ(s["steps"].get<int64_t>(), 429);  // ceil(428.57)
  EXPECT_NEAR(s["footnote_time_s"].get<double>(), s["t_end_s"].get<double>() / 3.85, 1e-12 * s["t_end_s"].get<double>());
  EXPECT_EQ(s["monomers"]["body1"].get<std::size_t>(), n1);
  EXPECT_EQ(s["monomers"]["body2"].get<std::size_t>(), n2);
  const double mu = kM1Kg * static_cast<double>(n1 * n2) / static_cast<double>(n1 + n2);
  const double k_ini = 0.5 * mu * 0.7 * 0.7;
  EXPECT_NEAR(s["K_ini_J"].get<double>(), k_ini, 1e-5 * k_ini);  // m1 in code units is exact; 1e-5: SI round trip
  EXPECT_EQ(s["f_gro"].get<double>(), 0.0);
  EXPECT_EQ(s["f_gro_at_footnote_time"].get<double>(), 0.0);
  EXPECT_EQ(s["outcome"], "bounce");
  EXPECT_EQ(s["phases"].contains("t_contact_s"), false) << "the bodies met: the run is not the one described";
}

// Equal bodies: K_ini = m_agg v^2 / 4, and f_gro is measured a second time at t_end / footnote_factor.
// R = 3 r1 spheres at 1 m/s meet at 1 r1 / v = 365 t_c and stick well before t_end = 750 t_c. With
// the footnote time before the contact (factor 4: 187.5 t_c) the footnote's f_gro is 0 while the
// final one is 1; with it after (factor 1.6: 469 t_c) both are 1. At every stretch the test measures
// f_gro itself on the state the driver holds (the stop callback is asked at each stretch, and the
// driver ends a stretch at the footnote step), and the summary's footnote value must be the one of
// the first state at or past the footnote time.
TEST(CollisionClock, FootnoteOutcomeIsMeasuredAtTheFootnoteTime) {
  const std::string a = sphere_file("r3c.agg", 3, 4);
  const CollisionInputs in = inputs(a, a);
  const std::size_t n = in.a.agg.size();
  for (const double factor : {4.0, 1.6}) {
    SCOPED_TRACE(factor);
    CollisionConfig cfg;
    cfg.v_imp_m_s = 1.0;
    cfg.end_coefficient = 250;
    cfg.footnote_factor = factor;
    cfg.progress = false;
    const double t_end = 250 * 3 / 1.0, t_footnote = t_end / factor;  // t_c
    const Stepper* state = nullptr;
    double f_at_footnote = std::nan(""), t_seen = 0;
    CollisionCallbacks cb;
    cb.sample = [&](const SeriesRow&, const Stepper& s) { state = &s; };
    cb.stop = [&] {
      if (state && std::isnan(f_at_footnote) && state->time() >= t_footnote) {
        f_at_footnote = tsupport::oracle_outcome(*state, n, n).f_gro;
        t_seen = state->time();
      }
      return false;
    };
    const fs::path dir = fresh("footnote");
    ASSERT_EQ(run_collision(cfg, in, dir.string(), cb), RunStatus::Finished);
    const auto s = summary_of(dir);
    ASSERT_FALSE(std::isnan(f_at_footnote)) << "no stretch ended past the footnote time";
    EXPECT_LT(t_seen - t_footnote, cfg.dt * (1 + 1e-9)) << "the driver did not stop at the footnote step";
    EXPECT_NEAR(s["footnote_time_s"].get<double>(), t_footnote * kTcSeconds, kTcRel * t_footnote * kTcSeconds);
    EXPECT_EQ(s["f_gro_at_footnote_time"].get<double>(), f_at_footnote);
    EXPECT_EQ(s["outcome"], "stick");
    EXPECT_EQ(s["f_gro"].get<double>(), 1.0);
    EXPECT_EQ(f_at_footnote, factor == 4.0 ? 0.0 : 1.0) << "the scenario is not the one described";
    const double k_ini = kM1Kg * static_cast<double>(n) * 1.0 / 4;  // m_agg v^2 / 4
    EXPECT_NEAR(s["K_ini_J"].get<double>(), k_ini, 1e-5 * k_ini);
  }
}
