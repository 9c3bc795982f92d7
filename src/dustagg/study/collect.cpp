#include "dustagg/study/collect.hpp"

#include <fmt/format.h>

#include "dustagg/build_features.hpp"
#if DUSTAGG_HAVE_SQLITE
#include <sqlite3.h>
#endif

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "dustagg/io/aggregate_file.hpp"
#include "dustagg/io/atomic_file.hpp"
#include "dustagg/io/manifest.hpp"
#include "dustagg/study/analysis.hpp"
#include "dustagg/prepare/relax.hpp"
#include "dustagg/study/schedule.hpp"
#include "dustagg/study/sensitivity.hpp"
#include "dustagg/study/tasks.hpp"

namespace fs = std::filesystem;

namespace dustagg {

namespace {

#if DUSTAGG_HAVE_SQLITE
class Db {
 public:
  explicit Db(const std::string& path) {
    if (sqlite3_open(path.c_str(), &db_) != SQLITE_OK) throw std::runtime_error(path + ": cannot open database");
  }
  ~Db() { sqlite3_close(db_); }
  Db(const Db&) = delete;
  Db& operator=(const Db&) = delete;
  void exec(const std::string& sql) {
    char* err = nullptr;
    if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
      const std::string m = err ? err : "?";
      sqlite3_free(err);
      throw std::runtime_error("sqlite: " + m);
    }
  }
  sqlite3* get() { return db_; }

 private:
  sqlite3* db_ = nullptr;
};

struct Stmt {
  sqlite3_stmt* s = nullptr;
  Stmt(sqlite3* db, const char* sql) {
    if (sqlite3_prepare_v2(db, sql, -1, &s, nullptr) != SQLITE_OK) throw std::runtime_error(std::string("sqlite: ") + sqlite3_errmsg(db));
  }
  ~Stmt() { sqlite3_finalize(s); }
  void bind(int i, double v) { sqlite3_bind_double(s, i, v); }
  void bind(int i, int64_t v) { sqlite3_bind_int64(s, i, v); }
  void bind(int i, const std::string& v) { sqlite3_bind_text(s, i, v.c_str(), -1, SQLITE_TRANSIENT); }
  void run() {
    if (sqlite3_step(s) != SQLITE_DONE) throw std::runtime_error("sqlite: insert failed");
    sqlite3_reset(s);
  }
};
#else
// A build without SQLite (cmake/dependencies.cmake) writes the .csv and .json only, and says so.
struct sqlite3 {};
class Db {
 public:
  explicit Db(const std::string& path) {
    fmt::print(stderr, "dustagg: note: {} not written: this build has no SQLite (Debian libsqlite3-dev); "
                       "results.csv and results.json are written\n", path);
  }
  void exec(const std::string&) {}
  sqlite3* get() { return nullptr; }
};

struct Stmt {
  Stmt(sqlite3*, const char*) {}
  template <class T>
  void bind(int, const T&) {}
  void run() {}
};
#endif

double num(const nlohmann::json& j, const char* a, const char* b = nullptr) {
  const nlohmann::json* p = &j;
  if (!p->contains(a)) return NAN;
  p = &(*p)[a];
  if (b) { if (!p->contains(b)) return NAN; p = &(*p)[b]; }
  return p->is_number() ? p->get<double>() : NAN;
}

}  // namespace

namespace {

// One study's (the baseline's or a variant's) tasks into `out`: results.sqlite, .csv, .json.
CollectReport collect_one(const StudySpec& spec, const std::vector<StudyTask>& tasks, const std::string& out,
                          std::vector<CollisionRecord>& records) {
  const MaterialConstants mc = derive_constants(spec.material);
  CollectReport rep;
  fs::create_directories(out);
  const std::string db_path = (fs::path(out) / "results.sqlite").string();
  Db db(db_path);
  // Tables written before cuts existed lack the column and key them without it: rebuilt (collect
  // writes every row from the run files again anyway).
  if (sqlite3_exec(db.get(), "SELECT cut FROM collisions LIMIT 0", nullptr, nullptr, nullptr) != SQLITE_OK ||
      sqlite3_exec(db.get(), "SELECT cut FROM spheres LIMIT 0", nullptr, nullptr, nullptr) != SQLITE_OK) {
    db.exec("DROP TABLE IF EXISTS collisions");
    db.exec("DROP TABLE IF EXISTS spheres");
  }
  db.exec("CREATE TABLE IF NOT EXISTS collisions (phi REAL, radius_r1 REAL, v_m_per_s REAL, sample INTEGER, "
          "monomers_1 INTEGER, monomers_2 INTEGER, mass_g REAL, f_gro REAL, f_gro_footnote REAL, outcome TEXT, "
          "n_largest INTEGER, n_clusters INTEGER, energy_error_rel REAL, compression_efficiency REAL, "
          "transition_efficiency REAL, stretching_dissipation_ratio REAL, delta_U_max_J REAL, K_ini_J REAL, "
          "t_contact_s REAL, t_max_compression_s REAL, steps INTEGER, wall_s REAL, run_dir TEXT, cut INTEGER, "
          "PRIMARY KEY (phi, radius_r1, v_m_per_s, sample, cut))");
  db.exec("CREATE TABLE IF NOT EXISTS spheres (phi REAL, radius_r1 REAL, sample INTEGER, monomers INTEGER, "
          "contacts INTEGER, mean_coordination REAL, path TEXT, cut INTEGER, PRIMARY KEY (phi, radius_r1, sample, cut))");
  db.exec("BEGIN");
  Stmt ins(db.get(), "INSERT OR REPLACE INTO collisions VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)");
  Stmt sph(db.get(), "INSERT OR REPLACE INTO spheres VALUES (?,?,?,?,?,?,?,?)");
  std::ostringstream csv;
  csv << "phi,radius_r1,v_m_per_s,sample,monomers_1,monomers_2,mass_g,f_gro,f_gro_footnote,outcome,energy_error_rel,"
         "compression_efficiency,transition_efficiency,stretching_dissipation_ratio,run_dir,cut\n";
  StudyCosts costs;
  // A compression's particle-steps from its log (the last row's step, times the BCCA's monomers);
  // the scheduler's estimate where the log is not there yet.
  double compress_steps = 0;
  int compressions = 0;
  for (const StudyTask& t : tasks) {
    const auto* c = std::get_if<CompressRequest>(&t.request);
    if (!c) continue;
    double monomers = 0;
    for (std::size_t d : t.deps)
      if (const auto* b = std::get_if<BccaRequest>(&tasks[d].request)) monomers += static_cast<double>(b->monomers);
    double steps = NAN;
    std::ifstream log(c->output_prefix + ".csv");
    for (std::string line; std::getline(log, line);)
      if (!line.empty() && std::isdigit(static_cast<unsigned char>(line[0]))) steps = std::strtod(line.c_str(), nullptr);
    compress_steps += std::isfinite(steps) ? monomers * steps : estimated_work(t, tasks);
    ++compressions;
  }
  if (compressions > 0) costs.compression_per_cell = compress_steps / compressions;
  for (const StudyTask& t : tasks) {
    if (t.stage == Stage::Sphere && task_done(t)) {
      const AggregateFile f = read_aggregate_file(t.done_file);
      const double n = static_cast<double>(f.agg.size());
      sph.bind(1, t.phi); sph.bind(2, t.radius_r1); sph.bind(3, static_cast<int64_t>(t.sample));
      sph.bind(4, static_cast<int64_t>(f.agg.size())); sph.bind(5, static_cast<int64_t>(f.agg.contacts.size()));
      sph.bind(6, n > 0 ? 2.0 * f.agg.contacts.size() / n : 0.0); sph.bind(7, t.done_file);
      sph.bind(8, static_cast<int64_t>(t.cut));
      sph.run();
      ++rep.spheres;
      // Its relaxation's particle-steps: the cut's monomers over the relaxation's steps.
      if (f.properties.contains("relaxation") && std::holds_alternative<SphereRequest>(t.request)) {
        const auto& rj = f.properties["relaxation"];
        const double dt = std::get<SphereRequest>(t.request).relax.resolve().dt;
        costs.spheres_particle_steps += rj.value("monomers_before", n) * rj.value("time_tc", 0.0) / dt;
      }
      ++costs.spheres;
    }
    if (t.stage != Stage::Collide) continue;
    if (!task_done(t)) { ++rep.missing; continue; }
    std::ifstream in(t.done_file);
    const auto s = nlohmann::json::parse(in);
    CollisionRecord r;
    r.phi = t.phi; r.radius_r1 = t.radius_r1; r.v_m_s = t.v_m_s; r.sample = t.sample; r.cut = t.cut;
    r.monomers = s["monomers"]["body1"].get<double>();
    r.mass_g = r.monomers * mc.m1_kg * 1e3;
    r.f_gro = s["f_gro"].get<double>();
    const std::string run_dir = fs::path(t.done_file).parent_path().string();
    ins.bind(1, t.phi); ins.bind(2, t.radius_r1); ins.bind(3, t.v_m_s); ins.bind(4, static_cast<int64_t>(t.sample));
    ins.bind(5, s["monomers"]["body1"].get<int64_t>()); ins.bind(6, s["monomers"]["body2"].get<int64_t>());
    ins.bind(7, r.mass_g); ins.bind(8, r.f_gro); ins.bind(9, num(s, "f_gro_at_footnote_time"));
    ins.bind(10, s["outcome"].get<std::string>()); ins.bind(11, s["n_largest"].get<int64_t>());
    ins.bind(12, s["n_clusters"].get<int64_t>()); ins.bind(13, num(s, "energy_error_rel"));
    ins.bind(14, num(s, "ratios", "compression_efficiency")); ins.bind(15, num(s, "ratios", "transition_efficiency"));
    ins.bind(16, num(s, "ratios", "stretching_dissipation_ratio")); ins.bind(17, num(s, "ratios", "Delta_U_max_J"));
    ins.bind(18, num(s, "K_ini_J")); ins.bind(19, num(s, "phases", "t_contact_s"));
    ins.bind(20, num(s, "phases", "t_max_compression_s")); ins.bind(21, s["steps"].get<int64_t>());
    ins.bind(22, num(s, "wall_s")); ins.bind(23, run_dir); ins.bind(24, static_cast<int64_t>(t.cut));
    ins.run();
    csv << fmt::format("{},{},{},{},{},{},{:.6e},{:.6f},{:.6f},{},{:.3e},{:.6f},{:.6f},{:.6f},{},{}\n", t.phi, t.radius_r1,
                       t.v_m_s, t.sample, s["monomers"]["body1"].get<int64_t>(), s["monomers"]["body2"].get<int64_t>(),
                       r.mass_g, r.f_gro, num(s, "f_gro_at_footnote_time"), s["outcome"].get<std::string>(),
                       num(s, "energy_error_rel"), num(s, "ratios", "compression_efficiency"),
                       num(s, "ratios", "transition_efficiency"), num(s, "ratios", "stretching_dissipation_ratio"), run_dir,
                       t.cut);
    const double ps = s["monomers"]["body1"].get<double>() + s["monomers"]["body2"].get<double>();
    r.particle_steps = ps * s["steps"].get<double>();
    records.push_back(r);
    ++rep.collisions;
    rep.particle_steps += r.particle_steps;
    if (s.contains("early_end") && s["early_end"].value("mode", "") == "shadow") {
      const auto& e = s["early_end"];
      ++rep.shadow_runs;
      const bool stopped = !e["rule"].is_null();
      rep.particle_steps_early_end += stopped ? e["particle_steps_at_stop"].get<double>() : ps * s["steps"].get<double>();
      if (stopped && e["outcome_at_stop"] != e["outcome_at_t_end"]) ++rep.shadow_outcome_changes;
    }
  }
  db.exec("COMMIT");
  write_text_atomically((fs::path(out) / "results.csv").string(), csv.str());
  rep.results = analyse_study(spec, records, costs);
  rep.results["study"] = spec.name;
  rep.results["code"] = code_json();
  rep.results["collisions_collected"] = rep.collisions;
  rep.results["collisions_missing"] = rep.missing;
  rep.results["particle_steps"] = rep.particle_steps;
  if (rep.shadow_runs > 0)
    rep.results["shadow_early_end"] = {{"runs", rep.shadow_runs},
                                       {"particle_steps_with_early_ends", rep.particle_steps_early_end},
                                       {"outcomes_changed", rep.shadow_outcome_changes}};
  write_text_atomically((fs::path(out) / "results.json").string(), rep.results.dump(2) + "\n");
  return rep;
}

}  // namespace

CollectReport collect_study(const StudySpec& spec, const std::string& dir) {
  std::vector<StudyRuns> studies(1);
  studies[0].name = "baseline";
  studies[0].samples = spec.samples;
  CollectReport rep = collect_one(spec, plan_one_study(spec, dir, ""), dir, studies[0].runs);
  if (spec.variants.empty()) return rep;
  // Each variant as a study of its own under DIR/variants/NAME, then the comparison in DIR.
  for (const StudyVariant& v : spec.variants) {
    StudyRuns s;
    s.name = v.name;
    s.changed = v.changed;
    s.shares = v.shares;
    s.grid = v.grid;
    s.samples = v.spec.samples;
    const CollectReport r = collect_one(v.spec, plan_one_study(spec, dir, v.name), variant_dir(dir, v.name), s.runs);
    rep.variant_collisions += r.collisions;
    rep.variant_missing += r.missing;
    rep.particle_steps_variants += r.particle_steps;
    rep.variant_results.emplace_back(v.name, r.results);
    studies.push_back(std::move(s));
  }
  SensitivityOptions so;
  so.f_threshold = spec.threshold;
  so.fit_v_max_m_s = spec.fit_v_max_m_s;
  so.bootstrap = spec.bootstrap;
  so.seed = spec.seed;
  rep.sensitivity = analyse_sensitivity(studies, so);
  rep.sensitivity["study"] = spec.name;
  rep.sensitivity["code"] = code_json();
  write_text_atomically((fs::path(dir) / "sensitivity.json").string(), rep.sensitivity.dump(2) + "\n");
  write_text_atomically((fs::path(dir) / "sensitivity.csv").string(), sensitivity_csv(rep.sensitivity));
  return rep;
}

}  // namespace dustagg
