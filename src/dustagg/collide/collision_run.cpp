#include "dustagg/collide/collision_run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "dustagg/engine/random.hpp"
#include "dustagg/collide/energetics.hpp"
#include "dustagg/collide/outcome.hpp"
#include "dustagg/collide/phases.hpp"
#include "dustagg/collide/run_checkpoint.hpp"
#include "dustagg/collide/run_outputs.hpp"
#include "dustagg/collide/run_summary.hpp"
#include "dustagg/collide/settle_rules.hpp"
#include "dustagg/collide/two_body.hpp"
#include "dustagg/io/atomic_file.hpp"
#include "dustagg/io/checkpoint_file.hpp"
#include "dustagg/io/input_error.hpp"
#include "dustagg/io/manifest.hpp"
#include "dustagg/io/team_record.hpp"
#include "dustagg/io/vtk.hpp"

namespace fs = std::filesystem;

namespace dustagg {

namespace {

// Series columns (collide/run_summary.hpp), code units in memory; converted to SI when written.
using namespace col;

// FNV-1a of an input file: the inputs' part of a run's identity.
uint64_t file_hash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  uint64_t h = 1469598103934665603ull;
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    for (std::streamsize k = 0; k < in.gcount(); ++k) { h ^= static_cast<unsigned char>(buf[k]); h *= 1099511628211ull; }
  }
  return h;
}

// The modes' names, in the enum's order (the CLI's and the study file's spelling).
constexpr std::array<const char*, 3> kEarlyEndNames{"off", "on", "shadow"};

}  // namespace

const char* to_string(EarlyEnd e) { return kEarlyEndNames.at(static_cast<std::size_t>(e)); }

EarlyEnd early_end_from_string(const std::string& s) {
  for (std::size_t k = 0; k < kEarlyEndNames.size(); ++k)
    if (s == kEarlyEndNames[k]) return static_cast<EarlyEnd>(k);
  throw std::invalid_argument("'" + s + "' is not off, on or shadow");
}

namespace {

// The nominal radius of body 1 (code units): given, from the file, or measured.
double nominal_radius(const CollisionConfig& cfg, const CollisionInputs& in, const MaterialConstants& mc) {
  double R_agg = cfg.radius_r1 > 0 ? cfg.radius_r1 * mc.r1 : 0;
  if (R_agg == 0 && in.a.properties.contains("radius_r1")) R_agg = in.a.properties["radius_r1"].get<double>() * mc.r1;
  if (R_agg == 0) {
    Vec3 c = center_of_mass(in.a.agg.particles);
    for (const Vec3& x : in.a.agg.particles.x) R_agg = std::max(R_agg, norm(x - c));
    R_agg += mc.r1;
  }
  return R_agg;
}

// t_end of docs/physics.md A2 (code units) and the steps to reach it.
double end_time(const CollisionConfig& cfg, double R_agg, const MaterialConstants& mc) {
  return cfg.end_coefficient * (R_agg / mc.r1) / cfg.v_imp_m_s;
}
int64_t steps_to(double t_end, double dt) { return static_cast<int64_t>(std::ceil(t_end / dt)); }

// Steps between extra snapshots: as asked, or `snapshots` spread evenly over the run (0: none).
int64_t snapshot_interval(const CollisionConfig& cfg, int64_t n_steps) {
  if (cfg.snapshot_every > 0 || cfg.snapshots <= 0) return cfg.snapshot_every;
  return std::max<int64_t>(1, (n_steps + cfg.snapshots - 1) / cfg.snapshots);
}

}  // namespace

nlohmann::json collision_identity(const CollisionConfig& cfg, const CollisionInputs& in) {
  const MaterialConstants mc = derive_constants(in.a.material);
  const int64_t snapshot_every = snapshot_interval(cfg, steps_to(end_time(cfg, nominal_radius(cfg, in, mc), mc), cfg.dt));
  return {{"v_imp_m_s", cfg.v_imp_m_s},
          {"seed", cfg.seed},
          {"dt_tc", cfg.dt},
          {"end_coefficient", cfg.end_coefficient},
          {"footnote_factor", cfg.footnote_factor},
          {"impact_parameter_r1", cfg.impact_parameter_r1},
          {"gap_r1", cfg.gap_r1},
          {"radius_r1", cfg.radius_r1},
          {"sample_every", cfg.sample_every},
          {"snapshot_every", snapshot_every},
          {"early_end", to_string(cfg.early_end)},
          {"input_a", {{"path", in.path_a}, {"fnv64", fmt::format("{:016x}", file_hash(in.path_a))}}},
          {"input_b", {{"path", in.path_b}, {"fnv64", fmt::format("{:016x}", file_hash(in.path_b))}}}};
}

RunStatus run_collision(const CollisionConfig& cfg, const CollisionInputs& in, const std::string& dir,
                        const std::atomic<bool>& stop_requested, const StepperFactory& backend) {
  CollisionCallbacks cb;
  cb.stop = [&] { return stop_requested.load(); };
  cb.backend = backend;
  return run_collision(cfg, in, dir, cb);
}

RunStatus run_collision(const CollisionConfig& cfg, const CollisionInputs& in, const std::string& dir,
                        const CollisionCallbacks& cb) {
  // The settle rules read the approach along the impact axis (delta_agg and K_agg of docs/physics.md
  // 8.6), which an offset pair's rotation drives as well as its neck: in the offset shadow runs a
  // stick called at 0.13 t_end bounced at 0.76 (docs/collisions.md, "Offset impacts").
  if (cfg.early_end == EarlyEnd::On && cfg.impact_parameter_r1 != 0)
    throw InputError("--early-end", "on is for head-on impacts: the settle rules are not valid with an impact parameter "
                                    "(docs/collisions.md, \"Offset impacts\"); use off, or shadow to record them");
  const auto wall0 = std::chrono::steady_clock::now();
  const MaterialConstants mc = derive_constants(in.a.material);
  const nlohmann::json identity = collision_identity(cfg, in);
  const std::string ckpt = (fs::path(dir) / "checkpoint.bin").string();

  RunState st;
  System state;
  const std::size_t n1 = in.a.agg.size(), n2 = in.b.agg.size();
  const double R_agg = nominal_radius(cfg, in, mc);
  const int64_t snapshot_every = identity["snapshot_every"].get<int64_t>();

  // Where the run stands, for the callbacks; `first_step` and `since` mark where this call began stepping.
  auto progress_of = [&](const Stepper& s, int64_t first_step, std::chrono::steady_clock::time_point since) {
    CollisionProgress p;
    p.step = s.step_count();
    p.n_steps = st.n_steps;
    p.t_s = s.time() * mc.t_c_s;
    p.t_end_s = st.t_end * mc.t_c_s;
    p.steps_this_call = p.step - first_step;
    p.wall_this_call_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
    return p;
  };
  const bool resumed = read_run_checkpoint(ckpt, identity, st, state);
  if (resumed) {
    if (cb.resumed) cb.resumed(ckpt, progress_of(state, state.step_count(), std::chrono::steady_clock::now()));
  } else {
    // Independent random orientations of the two bodies (docs/physics.md 7, A8), from the run seed.
    Rng rng(cfg.seed);
    Aggregate a = in.a.agg, b = in.b.agg;
    rotate_rigidly(a, random_rotation(rng));
    rotate_rigidly(b, random_rotation(rng));
    sort_for_locality(a, mc.r1);  // per body: the bodies stay index ranges [0, n1), [n1, n1 + n2)
    sort_for_locality(b, mc.r1);
    TwoBodyOptions tb;
    tb.v_rel = cfg.v_imp_m_s / mc.v_unit_m_s;
    tb.gap = cfg.gap_r1 * mc.r1;
    tb.impact_parameter = cfg.impact_parameter_r1 * mc.r1;
    Aggregate both = place_two_bodies(std::move(a), std::move(b), tb, mc.r1);
    for (auto& w : both.particles.omega) w = {};
    ContactParams params = ContactParams::from(mc);
    params.damping = 0;  // no damping in collisions (docs/physics.md 4)
    state = make_system(std::move(both), params, cfg.dt);
    st.t_end = end_time(cfg, R_agg, mc);
    st.t_footnote = st.t_end / cfg.footnote_factor;
    st.n_steps = steps_to(st.t_end, cfg.dt);
    st.sample_every = cfg.sample_every > 0 ? cfg.sample_every : std::max<int64_t>(1, st.n_steps / 2000);
    const EnergyBooks b0 = state.energy();
    st.K_ini = 0.25 * (2.0 * n1 * n2 / static_cast<double>(n1 + n2)) * tb.v_rel * tb.v_rel;
    st.U0 = b0.elastic.normal;
    st.E0 = b0.total();
    st.x0.assign(state.particles().x.begin(), state.particles().x.end());
  }
  // The settle rules' constants (a checkpoint holds only where they stand): the monomer radius,
  // and bound_joined's wait, a tenth of t_end (docs/collisions.md).
  {
    SettleConfig sc;
    sc.r1 = mc.r1;
    sc.bound_hold = 0.1 * st.t_end;
    SettleRules rules(sc);
    if (resumed) rules.restore(st.rules.state());
    st.rules = rules;
  }
  // From here on the run sees its state through the backend seam only.
  const std::unique_ptr<Stepper> stepper = cb.backend ? cb.backend(std::move(state)) : std::make_unique<System>(std::move(state));
  Stepper& sys = *stepper;
  fs::create_directories(fs::path(dir) / "snapshots");  // after the backend started: a refused --device leaves nothing
  StepTimers driver_time;  // the driver's own share: analysis and output
  const BodyMasses bm = body_masses(sys, R_agg);
  const Aggregate initial_view = extract_aggregate(sys);
  const std::optional<ContactPairs> initial_pairs = initial_contacts(dir, resumed, initial_view);
  const ContactPairs* initial = initial_pairs ? &*initial_pairs : nullptr;
  auto snapshot_path = [&](const std::string& name) { return (fs::path(dir) / name).string(); };
  if (!resumed) {
    write_snapshot(snapshot_path("snapshots/initial.vtp"), initial_view, sys.time() * mc.t_c_s, sys.step_count(),
                   monomer_dissipation(sys), mc, initial);
    st.snapshots.push_back({0.0, "snapshots/initial.vtp"});
  }

  Aggregate mc_copy;
  int64_t mc_step = 0;
  bool mc_copy_valid = false, mc_written = false;
  auto write_mc_snapshot = [&] {
    if (!mc_copy_valid || mc_written) return;
    write_snapshot(snapshot_path("snapshots/max_compression.vtp"), mc_copy, st.tracker.t_mc_ * mc.t_c_s, mc_step, st.at_mc,
                   mc, initial);
    mc_written = true;
  };
  auto sample = [&] {
    ScopedTimer timer(driver_time.analysis);
    const EnergySample s = sample_energetics(sys, bm);
    SeriesRow r{};
    r[T] = s.t; r[DELTA] = s.delta_agg; r[DDELTA] = s.ddelta_agg; r[KAGG] = s.K_agg; r[UN] = s.U_normal;
    r[EKIN] = s.books.kinetic(); r[EEL] = s.books.elastic.total(); r[EDIS] = s.books.dissipated.total();
    r[EDN] = s.books.dissipated.normal; r[EDS] = s.books.dissipated.slide; r[EDR] = s.books.dissipated.roll;
    r[EDT] = s.books.dissipated.twist; r[ECREATE] = s.books.created; r[ETOT] = s.books.total();
    r[NC] = static_cast<double>(s.contacts); r[NCB] = static_cast<double>(s.contacts_between);
    // The clusters at every sample after contact: what the settle rules decide on.
    std::optional<Outcome> now;
    if (st.tracker.contacted() || s.contacts_between > 0) now = measure_outcome(sys, n1, n2);
    r[FGRO] = now ? now->f_gro : 0.0;
    st.rows.push_back(r);
    const SettleRules::Fired fired =
        st.rules.feed({s.t, s.ddelta_agg, r[FGRO], s.K_agg, r[NCB] * mc.E_break, s.contacts_between});
    if (fired.stick) st.stick_at = SettleRecord{s.t, r[FGRO], sys.step_count(), now->kind};
    if (fired.bounce) st.bounce_at = SettleRecord{s.t, r[FGRO], sys.step_count(), now->kind};
    if (fired.bound) st.bound_at = SettleRecord{s.t, r[FGRO], sys.step_count(), now->kind};
    if (cfg.early_end == EarlyEnd::On && fired.any()) st.ended_early = true;
    const PhaseEvent phase = st.tracker.feed(s.t, s.delta_agg, s.ddelta_agg, s.K_agg, s.contacts_between);
    switch (phase) {
      case PhaseEvent::Contact: st.at_contact = monomer_dissipation(sys); st.at_mc = st.at_contact; break;
      case PhaseEvent::NewMaxCompression:
        st.at_mc = monomer_dissipation(sys);
        mc_copy = extract_aggregate(sys); mc_step = sys.step_count(); mc_copy_valid = true; mc_written = false;
        break;
      case PhaseEvent::NewMaxPullK: st.at_K = monomer_dissipation(sys); break;
      case PhaseEvent::Return: write_mc_snapshot(); break;
      case PhaseEvent::None: break;
    }
    if (cb.sample) cb.sample(r, sys);
    if (cb.event && (phase != PhaseEvent::None || fired.any())) cb.event({phase, fired, st.ended_early}, sys);
  };
  if (!resumed) sample();

  auto t_last_ckpt = std::chrono::steady_clock::now();
  const int64_t step0 = sys.step_count();
  const auto stepping0 = std::chrono::steady_clock::now();
  auto checkpoint = [&](bool stopping) {
    ScopedTimer timer(driver_time.output);
    const auto now = std::chrono::steady_clock::now();
    const double wall = st.wall_s + std::chrono::duration<double>(now - wall0).count();
    RunState copy_wall = st;
    copy_wall.wall_s = wall;
    write_run_checkpoint(ckpt, identity, copy_wall, sys);
    write_mc_snapshot();
    write_timeseries((fs::path(dir) / "timeseries.csv").string(), st, mc);
    t_last_ckpt = now;
    if (cb.checkpoint) cb.checkpoint(sys, stopping);
  };

  // Steps up to the next one after which something has to happen (a sample, a snapshot, the
  // footnote time, the end): System::run fuses the steps in between, and the tests below, done
  // after every step before, would all have been false in between. Time is advanced here exactly
  // as the engine advances it (t += dt per step), so the stops fall on the same steps. Only the
  // wall-clock checkpoints and progress lines wait for the next stop. The early ends are decided
  // at samples.
  auto footnote_due = [&](double t) { return !st.footnote_done && t >= st.t_footnote; };
  auto steps_to_next_event = [&] {
    const int64_t k0 = sys.step_count();
    int64_t chunk = std::min(st.n_steps - k0, st.sample_every - k0 % st.sample_every);
    if (snapshot_every > 0) chunk = std::min(chunk, snapshot_every - k0 % snapshot_every);
    if (!st.footnote_done) {
      double t = sys.time();
      for (int64_t m = 1; m <= chunk; ++m) {
        t += sys.dt();
        if (footnote_due(t)) {
          chunk = m;
          break;
        }
      }
    }
    return std::max<int64_t>(chunk, 1);
  };
  while (sys.step_count() < st.n_steps) {
    if (cb.stop && cb.stop()) {
      checkpoint(true);
      return RunStatus::Interrupted;
    }
    sys.run(steps_to_next_event());
    const int64_t k = sys.step_count();
    if (k % st.sample_every == 0 || k == st.n_steps) sample();
    if (snapshot_every > 0 && k % snapshot_every == 0) {
      ScopedTimer timer(driver_time.output);
      const std::string name = fmt::format("snapshots/step_{:09d}.vtp", k);
      write_snapshot(snapshot_path(name), extract_aggregate(sys), sys.time() * mc.t_c_s, k, monomer_dissipation(sys), mc, initial);
      st.snapshots.push_back({sys.time() * mc.t_c_s, name});
    }
    if (footnote_due(sys.time())) {
      const Outcome o = measure_outcome(sys, n1, n2);
      st.footnote_done = true;
      st.f_gro_footnote = o.f_gro;
      st.n_largest_footnote = static_cast<int64_t>(o.n_largest);
    }
    if (st.ended_early) break;
    const auto now = std::chrono::steady_clock::now();
    if (std::chrono::duration<double>(now - t_last_ckpt).count() > cfg.checkpoint_every_s) checkpoint(false);
    if (cb.progress) cb.progress(progress_of(sys, step0, stepping0));
  }
  write_mc_snapshot();

  // Final outputs.
  const Outcome out = measure_outcome(sys, n1, n2);
  if (!st.footnote_done) { st.f_gro_footnote = out.f_gro; st.n_largest_footnote = static_cast<int64_t>(out.n_largest); }
  const std::vector<ChannelEnergy> final_dis = monomer_dissipation(sys);
  std::vector<ScalarArray> maps;
  const bool have_phases = st.tracker.contacted();
  if (have_phases) {
    add_phase_arrays(maps, "compression", difference(st.at_mc, st.at_contact), mc.E_unit_J);
    add_phase_arrays(maps, "stretching", difference(final_dis, st.at_K.empty() ? st.at_mc : st.at_K), mc.E_unit_J);
  }
  write_snapshot(snapshot_path("snapshots/final.vtp"), extract_aggregate(sys), sys.time() * mc.t_c_s, sys.step_count(),
                 final_dis, mc, initial, maps);
  if (mc_copy_valid || fs::exists(fs::path(dir) / "snapshots" / "max_compression.vtp"))
    st.snapshots.push_back({st.tracker.t_mc_ * mc.t_c_s, "snapshots/max_compression.vtp"});
  st.snapshots.push_back({sys.time() * mc.t_c_s, "snapshots/final.vtp"});
  std::sort(st.snapshots.begin(), st.snapshots.end(), [](const PvdEntry& a, const PvdEntry& b) { return a.time_s < b.time_s; });
  write_pvd((fs::path(dir) / "collision.pvd").string(), st.snapshots);
  // The same index beside the snapshots, for viewers opened in that folder.
  std::vector<PvdEntry> local = st.snapshots;
  for (PvdEntry& e : local) e.file = fs::path(e.file).filename().string();
  write_pvd((fs::path(dir) / "snapshots" / "collision.pvd").string(), local);
  write_timeseries((fs::path(dir) / "timeseries.csv").string(), st, mc);
  if (have_phases) write_monomer_dissipation((fs::path(dir) / "monomer_dissipation.csv").string(), st, sys.particles(), final_dis, mc);

  const EnergyBooks bend = energy_books(sys);
  const double E = mc.E_unit_J, ts = mc.t_c_s, K = st.K_ini;
  PhaseSummaryInput psi;
  psi.K_ini = K; psi.U0 = st.U0; psi.E_break = mc.E_break; psi.t_now = sys.time(); psi.E_unit_J = E; psi.t_c_s = ts;
  const PhaseSummary ps = phase_summary(st.rows, st.tracker, psi);
  nlohmann::json hist = nlohmann::json::array();
  for (const auto& [size, count] : out.size_histogram) hist.push_back({{"monomers", size}, {"clusters", count}});
  const double wall = st.wall_s + std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  StepTimers tm = sys.step_timers();
  tm.analysis += driver_time.analysis;
  tm.output += driver_time.output;
  nlohmann::json cfg_json = identity;
  nlohmann::json summary = {
      {"inputs", {{"a", in.path_a}, {"b", in.path_b}, {"provenance_a", in.a.provenance}}},
      {"config", cfg_json},
      {"seed", cfg.seed},
      {"material", material_json(in.a.material)},
      {"constants", constants_json(mc)},
      {"code", code_json()},
      {"references", references_json()},
      {"command", command_line()},
      {"monomers", {{"body1", n1}, {"body2", n2}}},
      {"R_agg_m", R_agg * mc.delta_c_m},
      {"v_imp_m_per_s", cfg.v_imp_m_s},
      {"t_end_s", st.t_end * ts},
      {"steps", sys.step_count()},
      {"ended_early", st.ended_early},
      {"early_end", early_end_json(cfg.early_end, st, out, sys.step_count(), n1 + n2, ts)},
      {"particle_steps", static_cast<double>(n1 + n2) * static_cast<double>(sys.step_count())},
      {"outcome", out.kind},
      {"f_gro", out.f_gro},
      {"n_largest", out.n_largest},
      {"n_second", out.n_second},
      {"n_clusters", out.n_clusters},
      {"fragment_mass_distribution", hist},
      {"f_gro_at_footnote_time", st.f_gro_footnote},
      {"footnote_time_s", st.t_footnote * ts},
      {"K_ini_J", K * E},
      {"energy_error_rel", std::abs(bend.total() - st.E0) / K},
      {"E_create_rel", bend.created / K},
      {"energy_final_J", {{"kinetic", bend.kinetic() * E}, {"elastic", bend.elastic.total() * E},
                          {"dissipated_normal", bend.dissipated.normal * E}, {"dissipated_slide", bend.dissipated.slide * E},
                          {"dissipated_roll", bend.dissipated.roll * E}, {"dissipated_twist", bend.dissipated.twist * E}}},
      {"phases", ps.phases},
      {"ratios", ps.ratios},
      {"dissipation_fractions_of_K_ini", ps.fractions},
      {"wall_s", wall},
      {"particle_steps_per_s", static_cast<double>(n1 + n2) * static_cast<double>(sys.step_count() - step0) /
                                   std::max(1e-9, wall - st.wall_s)},
      {"timing_s", {{"neighbor", tm.neighbor}, {"contacts", tm.contacts}, {"integration", tm.integration},
                    {"analysis", tm.analysis}, {"output", tm.output}, {"serial", tm.serial}}},
      {"team", team_json(tm.team)},
      {"resumed", resumed},
      {"backend", std::string(sys.backend())},
  };
  write_text_atomically((fs::path(dir) / "summary.json").string(), summary.dump(2) + "\n");
  fs::remove(ckpt);
  return RunStatus::Finished;
}

}  // namespace dustagg
