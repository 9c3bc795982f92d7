// Small collisions through the full driver (issue 4): books close, momentum, sticking at low
// speed, kill-and-resume and same-seed reproducibility of the summary.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <unistd.h>

#include "dustagg/prepare/cpe.hpp"
#include "dustagg/collide/collision_run.hpp"
#include "dustagg/engine/reference_stepper.hpp"
#include "../physics/old_checkpoint_writer.hpp"
#include "dustagg/io/checkpoint_file.hpp"
#include "dustagg/io/input_error.hpp"
#include "stopping_stepper.hpp"
#include "../physics/outcome_oracle.hpp"

namespace fs = std::filesystem;
using namespace dustagg;

namespace {

// Per process: concurrent test runs (other checkouts on the same machine) must not share files.
fs::path test_root() { return fs::temp_directory_path() / ("dustagg-test-collide-" + std::to_string(::getpid())); }

std::string make_sphere_file(const std::string& name, double radius, double phi, uint64_t seed) {
  const fs::path dir = test_root();
  fs::create_directories(dir);
  const std::string path = (dir / name).string();
  AggregateFile f;
  f.material = Material::ice();
  CpeOptions opt;
  opt.radius_r1 = radius;
  opt.phi = phi;
  opt.seed = seed;
  f.agg = build_cpe(opt, derive_constants(f.material));
  f.properties["radius_r1"] = radius;
  write_aggregate_file(path, f);
  return path;
}

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

// The physics part of a summary: everything except wall-clock facts.
nlohmann::json physics_of(nlohmann::json s) {
  for (const char* k : {"wall_s", "particle_steps_per_s", "timing_s", "team", "resumed", "command", "backend"}) s.erase(k);
  return s;
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = test_root() / name;
  fs::remove_all(d);
  return d;
}

CollisionInputs inputs_for(const std::string& path) {
  CollisionInputs in;
  in.path_a = in.path_b = path;
  in.a = in.b = read_aggregate_file(path);
  return in;
}

CollisionConfig short_config(double v) {
  CollisionConfig c;
  c.v_imp_m_s = v;
  c.seed = 5;
  c.end_coefficient = 250;  // t_end long enough to pass contact and maximum compression
  c.progress = false;
  return c;
}

}  // namespace

TEST(Collide, SlowCollisionSticksAndBooksClose) {
  const std::string path = make_sphere_file("s8.agg", 8, 0.5, 3);
  const fs::path dir = fresh_dir("stick");
  std::atomic<bool> stop{false};
  ASSERT_EQ(run_collision(short_config(1.0), inputs_for(path), dir.string(), stop), RunStatus::Finished);
  const auto s = read_json(dir / "summary.json");
  EXPECT_EQ(s["outcome"], "stick");
  EXPECT_GT(s["f_gro"].get<double>(), 0.9);
  EXPECT_LT(s["energy_error_rel"].get<double>(), 1e-3);
  EXPECT_TRUE(s["phases"].contains("t_contact_s"));
  EXPECT_TRUE(fs::exists(dir / "timeseries.csv"));
  EXPECT_TRUE(fs::exists(dir / "collision.pvd"));
  EXPECT_TRUE(fs::exists(dir / "snapshots" / "final.vtp"));
  EXPECT_TRUE(fs::exists(dir / "monomer_dissipation.csv"));
  EXPECT_FALSE(fs::exists(dir / "checkpoint.bin"));
  // (body, id) names each monomer of its input file, though the driver re-orders the bodies.
  const AggregateFile input = read_aggregate_file(path);
  std::vector<int32_t> want(input.agg.particles.id.begin(), input.agg.particles.id.end());
  std::sort(want.begin(), want.end());
  std::map<int, std::vector<int32_t>> ids;
  std::map<int, std::map<int32_t, Vec3>> x0;  // initial positions (metres) by body and id
  std::ifstream csv(dir / "monomer_dissipation.csv");
  std::string line;
  std::getline(csv, line);
  while (std::getline(csv, line)) {
    std::istringstream row(line);
    std::string f[5];
    for (auto& field : f) std::getline(row, field, ',');
    const int body = std::stoi(f[1]);
    ids[body].push_back(std::stoi(f[0]));
    x0[body][std::stoi(f[0])] = {std::stod(f[2]), std::stod(f[3]), std::stod(f[4])};
  }
  ASSERT_EQ(ids.size(), 2u);
  for (auto& [body, list] : ids) {
    std::sort(list.begin(), list.end());
    EXPECT_EQ(list, want) << "body " << body;
  }
  // The mapping, not just the set: distance ratios are rotation-invariant.
  const auto& in = input.agg.particles;
  std::map<int32_t, Vec3> by_id;
  for (std::size_t i = 0; i < in.size(); ++i) by_id[in.id[i]] = in.x[i];
  const int32_t a = want.front(), b = want[want.size() / 2], c = want.back();
  const double ratio_in = norm(by_id[a] - by_id[b]) / norm(by_id[a] - by_id[c]);
  for (int body : {1, 2}) {
    auto& m = x0[body];
    EXPECT_NEAR(norm(m[a] - m[b]) / norm(m[a] - m[c]), ratio_in, 1e-5) << "body " << body;
  }
}

// Head-on at 10 m/s the pair settles before t_end. Run to t_end in shadow mode, the first rule that
// fires says where it would have stopped and what it would have concluded; run with --early-end
// on, the run stops exactly there (the same step: the rules are evaluated at the same samples),
// with the outcome of the full run.
namespace {
// The two early-end scenarios below: two copies of one R = 8 r1 sphere at 10 m/s, in shadow mode.
CollisionConfig shadow_run_at_10_m_per_s(double impact_parameter_r1) {
  CollisionConfig cfg;
  cfg.v_imp_m_s = 10;
  cfg.seed = 1;
  cfg.impact_parameter_r1 = impact_parameter_r1;
  cfg.progress = false;
  cfg.early_end = EarlyEnd::Shadow;
  return cfg;
}
}  // namespace

TEST(Collide, HeadOnRunEndsEarlyWhereShadowModeSaysItWould) {
  const std::string path = make_sphere_file("s8.agg", 8, 0.5, 3);
  std::atomic<bool> stop{false};
  CollisionConfig cfg = shadow_run_at_10_m_per_s(0);
  const fs::path full = fresh_dir("headon-full");
  // The outcome at t_end by the test's own measure (docs/physics.md 8.1) on the state of the last
  // sample, which the driver takes at t_end; and the outcome at each sample, by step.
  const CollisionInputs in = inputs_for(path);
  const std::size_t n1 = in.a.agg.size(), n2 = in.b.agg.size();
  std::map<int64_t, tsupport::OracleOutcome> own;
  CollisionCallbacks watch;
  watch.sample = [&](const SeriesRow&, const Stepper& s) { own[s.step_count()] = tsupport::oracle_outcome(s, n1, n2); };
  ASSERT_EQ(run_collision(cfg, in, full.string(), watch), RunStatus::Finished);
  cfg.early_end = EarlyEnd::On;
  const fs::path early = fresh_dir("headon-early");
  ASSERT_EQ(run_collision(cfg, inputs_for(path), early.string(), stop), RunStatus::Finished);
  const auto a = read_json(full / "summary.json"), b = read_json(early / "summary.json");
  EXPECT_FALSE(a["ended_early"].get<bool>());
  const auto& sh = a["early_end"];
  EXPECT_EQ(sh["mode"], "shadow");
  ASSERT_FALSE(sh["rule"].is_null()) << "no rule fired before t_end, so this tests nothing";
  ASSERT_FALSE(own.empty());
  const auto& [last_step, at_t_end] = *own.rbegin();
  EXPECT_EQ(last_step, a["steps"].get<int64_t>());
  EXPECT_EQ(sh["outcome_at_t_end"], at_t_end.kind);
  EXPECT_EQ(sh["f_gro_at_t_end"].get<double>(), at_t_end.f_gro);
  EXPECT_EQ(a["outcome"], at_t_end.kind);
  EXPECT_EQ(a["n_largest"].get<std::size_t>(), at_t_end.n_large);
  // Where the rule fired, the outcome recorded is the one of that sample, and it is the outcome
  // at t_end (the point of the early end).
  ASSERT_TRUE(own.count(sh["steps_at_stop"].get<int64_t>()));
  const tsupport::OracleOutcome& at_stop = own.at(sh["steps_at_stop"].get<int64_t>());
  EXPECT_EQ(sh["outcome_at_stop"], at_stop.kind);
  EXPECT_EQ(sh["f_gro_at_stop"].get<double>(), at_stop.f_gro);
  EXPECT_EQ(at_stop.kind, at_t_end.kind);
  EXPECT_LT(sh["fraction_of_t_end"].get<double>(), 0.8);
  EXPECT_TRUE(b["ended_early"].get<bool>());
  EXPECT_EQ(b["config"]["early_end"], "on");
  EXPECT_EQ(b["early_end"]["rule"], sh["rule"]);
  EXPECT_EQ(b["steps"], sh["steps_at_stop"]);
  EXPECT_EQ(b["early_end"]["t_stop_s"], sh["t_stop_s"]);
  EXPECT_EQ(b["f_gro"], sh["f_gro_at_stop"]);
  EXPECT_LT(b["steps"].get<int64_t>(), a["steps"].get<int64_t>());
  EXPECT_EQ(b["outcome"], a["outcome"]);
  EXPECT_LT(b["energy_error_rel"].get<double>(), 1e-3);
  // The last energetics row is the sample the run stopped at.
  std::ifstream csv(early / "timeseries.csv");
  std::string line, last;
  while (std::getline(csv, line)) last = line;
  ASSERT_FALSE(last.empty());
  const double t_stop = b["steps"].get<double>() * b["config"]["dt_tc"].get<double>() * b["constants"]["t_c_s"].get<double>();
  EXPECT_NEAR(std::stod(last.substr(0, last.find(','))), t_stop, 1e-9 * t_stop);
  EXPECT_NEAR(b["early_end"]["t_stop_s"].get<double>(), t_stop, 1e-9 * t_stop);
}

// A grazing impact (b = 15 r1 on R = 8 r1 spheres) at 10 m/s bounces: shadow mode records the
// bouncing rule as for a head-on run, but --early-end on is refused before anything is written:
// the rules read the approach along the impact axis, which an offset pair's rotation drives
// (docs/collisions.md, "Offset impacts").
TEST(Collide, OffsetImpactRecordsTheRulesInShadowModeAndRefusesEarlyEnds) {
  const std::string path = make_sphere_file("s8.agg", 8, 0.5, 3);
  std::atomic<bool> stop{false};
  CollisionConfig cfg = shadow_run_at_10_m_per_s(15);
  const fs::path full = fresh_dir("graze-full");
  ASSERT_EQ(run_collision(cfg, inputs_for(path), full.string(), stop), RunStatus::Finished);
  const auto a = read_json(full / "summary.json");
  ASSERT_EQ(a["outcome"], "bounce") << "the scenario must bounce, or this tests nothing";
  const auto& sh = a["early_end"];
  ASSERT_EQ(sh["rule"], "apart_receding");
  EXPECT_EQ(sh["outcome_at_stop"], a["outcome"]);
  EXPECT_TRUE(sh["rules"]["turned_back_joined"].is_null());
  cfg.early_end = EarlyEnd::On;
  const fs::path early = fresh_dir("graze-early");
  EXPECT_THROW(run_collision(cfg, inputs_for(path), early.string(), stop), InputError);
  EXPECT_FALSE(fs::exists(early / "summary.json"));
  EXPECT_FALSE(fs::exists(early / "checkpoint.bin"));
}

TEST(Collide, SameSeedSameSummaryAndResumeIsExact) {
  const std::string path = make_sphere_file("s8b.agg", 8, 0.5, 4);
  std::atomic<bool> stop{false};
  const fs::path ref = fresh_dir("ref");
  ASSERT_EQ(run_collision(short_config(3.0), inputs_for(path), ref.string(), stop), RunStatus::Finished);
  const fs::path again = fresh_dir("again");
  ASSERT_EQ(run_collision(short_config(3.0), inputs_for(path), again.string(), stop), RunStatus::Finished);
  EXPECT_EQ(physics_of(read_json(ref / "summary.json")), physics_of(read_json(again / "summary.json")));

  // Interrupted part-way (as by SIGINT: the flag the signal handler sets, raised after 1000 of
  // the run's ~2000 stretches, past the contact, by the stepper wrapper, not by a clock), then
  // resumed with the same inputs.
  const fs::path cut = fresh_dir("cut");
  std::atomic<bool> stop_soon{false};
  const auto cpu = [](System&& s) -> std::unique_ptr<Stepper> { return std::make_unique<System>(std::move(s)); };
  const RunStatus first =
      run_collision(short_config(3.0), inputs_for(path), cut.string(), stop_soon, tsupport::stopping_after(cpu, &stop_soon, 1000));
  ASSERT_EQ(first, RunStatus::Interrupted) << "run finished before the interrupt";
  ASSERT_TRUE(fs::exists(cut / "checkpoint.bin"));
  ASSERT_FALSE(fs::exists(cut / "summary.json"));
  ASSERT_EQ(run_collision(short_config(3.0), inputs_for(path), cut.string(), stop), RunStatus::Finished);
  auto resumed = physics_of(read_json(cut / "summary.json"));
  auto whole = physics_of(read_json(ref / "summary.json"));
  EXPECT_EQ(resumed, whole);
}

std::string file_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::unique_ptr<Stepper> reference_backend(System&& s) { return std::make_unique<ReferenceStepper>(s); }

// The driver on the backend seam (issue 14): the same collision stepped by the reference stepper
// (the specification every backend is checked against) gives the CPU engine's run bit for bit:
// summary, series and per-monomer maps. And a checkpoint written while another backend stepped
// continues on the CPU engine as if one backend had run it all (how a GPU run continues on the
// CPU). Fails if the driver measures or checkpoints anything the Stepper views do not carry.
TEST(Collide, EveryBackendGivesTheSameRunAndResumesOnAnother) {
  const std::string path = make_sphere_file("s6r.agg", 6, 0.5, 11);
  const CollisionConfig cfg = short_config(3.0);
  std::atomic<bool> go{false};
  const fs::path cpu = fresh_dir("backend-cpu");
  ASSERT_EQ(run_collision(cfg, inputs_for(path), cpu.string(), go), RunStatus::Finished);
  const fs::path ref = fresh_dir("backend-reference");
  ASSERT_EQ(run_collision(cfg, inputs_for(path), ref.string(), go, reference_backend), RunStatus::Finished);
  const auto sc = read_json(cpu / "summary.json"), sr = read_json(ref / "summary.json");
  EXPECT_EQ(sc["backend"], "cpu");
  EXPECT_EQ(sr["backend"], "reference");
  ASSERT_TRUE(sc["phases"].contains("t_contact_s")) << "the bodies must meet for this test to mean anything";
  EXPECT_GT(sc["steps"].get<int64_t>(), 1000);
  EXPECT_EQ(physics_of(sc), physics_of(sr));
  for (const char* f : {"timeseries.csv", "monomer_dissipation.csv"})
    EXPECT_EQ(file_text(cpu / f), file_text(ref / f)) << f;

  // Cut while the reference stepper ran (after 1500 of its ~2500 run() calls: past the contact at
  // a quarter of the run), resumed
  // by the CPU engine.
  const fs::path cut = fresh_dir("backend-cut");
  std::atomic<bool> stop{false};
  ASSERT_EQ(run_collision(cfg, inputs_for(path), cut.string(), stop, tsupport::stopping_after(reference_backend, &stop, 1500)),
            RunStatus::Interrupted);
  ASSERT_TRUE(fs::exists(cut / "checkpoint.bin"));
  ASSERT_EQ(run_collision(cfg, inputs_for(path), cut.string(), go), RunStatus::Finished);
  const auto resumed = read_json(cut / "summary.json");
  EXPECT_TRUE(resumed["resumed"].get<bool>());
  EXPECT_EQ(physics_of(resumed), physics_of(sc));
  EXPECT_EQ(file_text(cut / "timeseries.csv"), file_text(cpu / "timeseries.csv"));
}

std::vector<std::string> lines_of(const fs::path& p) {
  std::vector<std::string> out;
  std::ifstream in(p);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// The driver's callbacks (issue 14): a caller watches the run (each sample with the state it was
// measured on, the phase events, the checkpoints, the progress) and stops it at a chosen sample,
// with no signal and no clock. Cut at the 1000th of ~2000 samples (past the contact), the run
// resumes from exactly there and ends as the uncut run does: summary and series.
TEST(Collide, CallbacksWatchARunAndStopItAtAChosenSample) {
  const CollisionConfig cfg = short_config(3.0);
  const std::string path = make_sphere_file("s6cb.agg", 6, 0.5, 13);
  CollisionCallbacks plain;
  const fs::path whole = fresh_dir("callbacks-whole");
  ASSERT_EQ(run_collision(cfg, inputs_for(path), whole.string(), plain), RunStatus::Finished);

  struct Watch {
    std::vector<int64_t> sample_steps;  // the step of each sample seen
    std::vector<PhaseEvent> phases;
    std::vector<std::pair<int64_t, bool>> checkpoints;  // (step, stopping)
    std::vector<int64_t> resumed_at;
    int64_t last_progress_step = -1, n_steps = 0;
    bool rows_are_the_states = true;  // each row's time is its state's: the row was measured on it
  };
  auto watching = [](Watch& w) {
    CollisionCallbacks cb;
    cb.sample = [&w](const SeriesRow& r, const Stepper& s) {
      w.sample_steps.push_back(s.step_count());
      w.rows_are_the_states = w.rows_are_the_states && r[col::T] == s.time();
    };
    cb.event = [&w](const CollisionEvent& e, const Stepper&) {
      if (e.phase != PhaseEvent::None) w.phases.push_back(e.phase);
    };
    cb.checkpoint = [&w](const Stepper& s, bool stopping) { w.checkpoints.emplace_back(s.step_count(), stopping); };
    cb.resumed = [&w](const std::string&, const CollisionProgress& p) { w.resumed_at.push_back(p.step); };
    cb.progress = [&w](const CollisionProgress& p) {
      EXPECT_GT(p.step, w.last_progress_step);
      w.last_progress_step = p.step;
      w.n_steps = p.n_steps;
    };
    return cb;
  };
  const std::size_t cut_at = 1000;
  const fs::path cut = fresh_dir("callbacks-cut");
  Watch first;
  CollisionCallbacks cb = watching(first);
  cb.stop = [&] { return first.sample_steps.size() == cut_at; };
  ASSERT_EQ(run_collision(cfg, inputs_for(path), cut.string(), cb), RunStatus::Interrupted);
  ASSERT_EQ(first.sample_steps.size(), cut_at);
  const int64_t cut_step = first.sample_steps.back();
  ASSERT_EQ(first.checkpoints.size(), 1u);
  EXPECT_EQ(first.checkpoints[0], std::make_pair(cut_step, true)) << "one checkpoint, the stop's, at the chosen sample";
  EXPECT_TRUE(first.resumed_at.empty());
  EXPECT_EQ(first.last_progress_step, cut_step);
  ASSERT_FALSE(first.phases.empty()) << "cut before the contact: cut later";
  EXPECT_EQ(first.phases.front(), PhaseEvent::Contact);
  EXPECT_TRUE(first.rows_are_the_states);

  Watch second;
  ASSERT_EQ(run_collision(cfg, inputs_for(path), cut.string(), watching(second)), RunStatus::Finished);
  EXPECT_EQ(second.resumed_at, std::vector<int64_t>{cut_step});
  ASSERT_FALSE(second.sample_steps.empty());
  EXPECT_GT(second.sample_steps.front(), cut_step) << "no sample taken twice";
  EXPECT_EQ(second.last_progress_step, second.n_steps);
  EXPECT_TRUE(second.checkpoints.empty()) << "no periodic checkpoint in a run this short";
  EXPECT_EQ(std::count(second.phases.begin(), second.phases.end(), PhaseEvent::Contact), 0);
  EXPECT_TRUE(second.rows_are_the_states);
  // One series row per sample seen, across the two calls, and the run is the uncut one.
  EXPECT_EQ(lines_of(cut / "timeseries.csv").size(), 1 + first.sample_steps.size() + second.sample_steps.size());
  EXPECT_EQ(file_text(cut / "timeseries.csv"), file_text(whole / "timeseries.csv"));
  EXPECT_EQ(file_text(cut / "monomer_dissipation.csv"), file_text(whole / "monomer_dissipation.csv"));
  EXPECT_EQ(physics_of(read_json(cut / "summary.json")), physics_of(read_json(whole / "summary.json")));
}

// A collision interrupted under the previous version (d9820ef: checkpoints as memory images, no
// f_gro column, stop_when_separated instead of early ends) continues under this one (issue 17):
// the checkpoint of a run cut half-way is rewritten as d9820ef wrote it, and the resumed run
// gives the uninterrupted run's summary; its series equals the uninterrupted one except the
// f_gro of the samples before the cut, which the old file cannot hold (NaN). A run with early
// ends does not take it for its own.
TEST(Collide, RunInterruptedUnderThePreviousVersionContinues) {
  const std::string path = make_sphere_file("s6old.agg", 6, 0.5, 12);
  const CollisionConfig cfg = short_config(3.0);
  std::atomic<bool> go{false};
  const fs::path whole = fresh_dir("old-whole");
  ASSERT_EQ(run_collision(cfg, inputs_for(path), whole.string(), go), RunStatus::Finished);

  const fs::path cut = fresh_dir("old-cut");
  std::atomic<bool> stop{false};
  const auto cpu = [](System&& s) -> std::unique_ptr<Stepper> { return std::make_unique<System>(std::move(s)); };
  ASSERT_EQ(run_collision(cfg, inputs_for(path), cut.string(), stop, tsupport::stopping_after(cpu, &stop, 1500)),
            RunStatus::Interrupted);
  const std::string ckpt = (cut / "checkpoint.bin").string();
  const nlohmann::json identity = collision_identity(cfg, inputs_for(path));
  tsupport::OldRun old;
  auto ck = find_checkpoint(ckpt, "collide", identity, [&](const RecordReader& r) {
    const std::size_t n = r.rows("x");
    r.read("x0", "<f8", n, 3, old.x0);
    r.read("at_contact", "<f8", r.rows("at_contact") ? n : 0, 5, old.at_contact);
    r.read("at_mc", "<f8", r.rows("at_mc") ? n : 0, 5, old.at_mc);
    r.read("at_K", "<f8", r.rows("at_K") ? n : 0, 5, old.at_K);
  });
  ASSERT_TRUE(ck.has_value());
  ASSERT_FALSE(old.at_contact.empty()) << "cut before the contact: make the run cut later";
  old.header = ck->run;
  for (const char* k : {"rules", "stick_at", "bounce_at"}) old.header.erase(k);
  nlohmann::json old_identity = identity;
  old_identity.erase("early_end");
  old_identity["stop_when_separated"] = false;
  old.header["identity"] = old_identity;
  old.header["t_last_between"] = -1.0;
  const std::size_t samples_before = old.header["rows"].size();
  for (auto& row : old.header["rows"]) row.erase(row.size() - 1);  // no f_gro column then
  remove_checkpoint(ckpt);
  std::ofstream(ckpt, std::ios::binary) << tsupport::old_checkpoint(ck->sys, old);

  CollisionConfig with_early_ends = cfg;
  with_early_ends.early_end = EarlyEnd::Shadow;
  EXPECT_THROW(run_collision(with_early_ends, inputs_for(path), cut.string(), go), InputError);
  ASSERT_EQ(run_collision(cfg, inputs_for(path), cut.string(), go), RunStatus::Finished);
  const auto resumed = read_json(cut / "summary.json");
  EXPECT_TRUE(resumed["resumed"].get<bool>());
  EXPECT_EQ(physics_of(resumed), physics_of(read_json(whole / "summary.json")));
  EXPECT_FALSE(fs::exists(ckpt));
  const auto a = lines_of(whole / "timeseries.csv"), b = lines_of(cut / "timeseries.csv");
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GT(samples_before, 10u);
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (k == 0 || k > samples_before) { EXPECT_EQ(a[k], b[k]) << "line " << k; continue; }
    EXPECT_EQ(a[k].substr(0, a[k].rfind(',')), b[k].substr(0, b[k].rfind(','))) << "line " << k;
    EXPECT_EQ(b[k].substr(b[k].rfind(',') + 1), "nan") << "line " << k;
  }
}

TEST(Collide, CheckpointOfAnotherRunIsRefused) {
  const std::string path = make_sphere_file("s8c.agg", 8, 0.5, 5);
  const fs::path dir = fresh_dir("other");
  std::atomic<bool> stop{true};  // stops at once: leaves a checkpoint
  ASSERT_EQ(run_collision(short_config(2.0), inputs_for(path), dir.string(), stop), RunStatus::Interrupted);
  std::atomic<bool> go{false};
  EXPECT_THROW(run_collision(short_config(2.5), inputs_for(path), dir.string(), go), std::runtime_error);
}

TEST(Collide, RegressionPinsForAFixedCollision) {
  // Pinned from this implementation (CPE R = 8 r1 at phi 0.5, seed 4; 3 m/s, seed 5): a change
  // means a collision of given inputs no longer gives the same result (force law, integrator,
  // contact order, rotations). Tolerances are far above round-off (~1e-14) and far below any
  // physical change.
  const std::string path = make_sphere_file("s8pin.agg", 8, 0.5, 4);
  const fs::path dir = fresh_dir("pin");
  std::atomic<bool> stop{false};
  ASSERT_EQ(run_collision(short_config(3.0), inputs_for(path), dir.string(), stop), RunStatus::Finished);
  const auto s = read_json(dir / "summary.json");
  const auto& e = s["energy_final_J"];
  auto near = [](double got, double pinned) { return std::abs(got - pinned) <= 1e-9 * std::abs(pinned); };
  EXPECT_EQ(s["outcome"], "stick");
  EXPECT_DOUBLE_EQ(s["f_gro"].get<double>(), 1.0);
  EXPECT_PRED2(near, e["kinetic"].get<double>(), 5.13639928391e-16);
  EXPECT_PRED2(near, e["elastic"].get<double>(), -4.0587776008e-14);
  EXPECT_PRED2(near, e["dissipated_normal"].get<double>(), 3.71301081428e-17);
  EXPECT_PRED2(near, e["dissipated_slide"].get<double>(), 1.4163975989e-15);
  EXPECT_PRED2(near, e["dissipated_roll"].get<double>(), 1.19762904489e-16);
  EXPECT_PRED2(near, e["dissipated_twist"].get<double>(), 4.87426052398e-17);
}
