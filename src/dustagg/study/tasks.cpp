#include "dustagg/study/tasks.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <stdexcept>
#include <tuple>

#include <nlohmann/json.hpp>

#include "dustagg/physics/material.hpp"
#include "dustagg/study/schedule.hpp"
#include "dustagg/study/search.hpp"
#include "dustagg/study/search_design.hpp"
#include "dustagg/study/thresholds.hpp"

namespace fs = std::filesystem;

namespace dustagg {

const char* to_string(Stage s) {
  switch (s) {
    case Stage::Bcca: return "bcca";
    case Stage::Compress: return "compress";
    case Stage::Sphere: return "sphere";
    case Stage::Collide: return "collide";
  }
  return "?";
}

Stage stage_from_string(const std::string& s) {
  for (Stage st : {Stage::Bcca, Stage::Compress, Stage::Sphere, Stage::Collide})
    if (s == to_string(st)) return st;
  throw std::invalid_argument("unknown stage '" + s + "' (bcca, compress, sphere, collide)");
}

std::string phi_tag(double phi) { return fmt::format("{}", phi); }
std::string material_path(const std::string& dir) { return (fs::path(dir) / "material.toml").string(); }

namespace {
// Seeds derived from the study seed and the grid coordinates, so that a task's randomness does
// not depend on which other tasks exist (growing a grid keeps the finished runs valid).
uint64_t mix(uint64_t a, uint64_t b) {
  uint64_t z = a * 0x9E3779B97F4A7C15ull + b + 0x632BE59BD9B4E019ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return (z ^ (z >> 31)) & 0x7FFFFFFFFFFFull;
}
}  // namespace

namespace {

// Where one study's (the baseline's or a variant's) outputs live: a variant's shared stages are
// the baseline's files, its own stages are under DIR/variants/NAME.
struct Layout {
  fs::path bcca_dir, cell_dir, sphere_dir, run_dir;
  std::string material;   // the material file its BCCAs are built with
  std::string id_prefix;  // "" for the baseline, "NAME." for a variant's own tasks
  std::string variant;    // "" for the baseline
  VariantShares shares = VariantShares::Nothing;
};

Layout baseline_layout(const std::string& dir) {
  const fs::path prep = fs::path(dir) / "prep";
  return {prep, prep, prep, fs::path(dir) / "runs", material_path(dir), "", "", VariantShares::Nothing};
}

Layout variant_layout(const std::string& dir, const StudyVariant& v) {
  Layout l = baseline_layout(dir);
  const fs::path vd = variant_dir(dir, v.name), prep = vd / "prep";
  l.variant = v.name;
  l.id_prefix = v.name + ".";
  l.shares = v.shares;
  if (v.shares < VariantShares::Bcca) { l.bcca_dir = prep; l.material = material_path(vd.string()); }
  if (v.shares < VariantShares::Cells) l.cell_dir = prep;
  if (v.shares < VariantShares::Spheres) l.sphere_dir = prep;
  l.run_dir = vd / "runs";
  return l;
}

// Tasks of several studies in one list: a task is identified by its output, so a variant's shared
// preparation is the baseline's task itself (added once, its dependants pointing at it).
class TaskList {
 public:
  std::size_t add(StudyTask t) {
    if (const auto it = by_output_.find(t.done_file); it != by_output_.end()) {
      if (request_json(t_[it->second].request) != request_json(t.request))
        throw std::logic_error("study planner: two tasks write " + t.done_file + " with different requests");
      return it->second;
    }
    by_output_[t.done_file] = t_.size();
    t_.push_back(std::move(t));
    return t_.size() - 1;
  }
  const StudyTask& operator[](std::size_t i) const { return t_[i]; }
  StudyTask& operator[](std::size_t i) { return t_[i]; }
  std::vector<StudyTask> take() { return std::move(t_); }

 private:
  std::vector<StudyTask> t_;
  std::map<std::string, std::size_t> by_output_;
};

// One study's tasks in dependency order; spheres and collisions are added as the grid (or the
// search) asks for them, each once.
class Planner {
 public:
  Planner(const StudySpec& s, const Layout& l, TaskList& t) : s_(s), l_(l), t_(t) {}

  void add_preparation() {
    bcca_of_.assign(s_.samples + 1, 0);
    compress_of_.assign(s_.samples + 1, 0);
    for (int k = 1; k <= s_.samples; ++k) {
      StudyTask b;
      b.id = fmt::format("{}bcca_s{}", own(VariantShares::Bcca), k);
      b.stage = Stage::Bcca;
      b.sample = k;
      b.variant = owner(VariantShares::Bcca);
      b.done_file = (l_.bcca_dir / fmt::format("bcca_s{}.agg", k)).string();
      BccaRequest r;
      r.material.file = l_.material;
      r.monomers = static_cast<std::size_t>(s_.bcca_monomers);
      r.seed = mix(s_.seed, 1000 + k);
      r.output = b.done_file;
      b.request = r;
      bcca_of_[k] = t_.add(b);
    }
    for (int k = 1; k <= s_.samples; ++k) {
      StudyTask c;
      c.id = fmt::format("{}compress_s{}", own(VariantShares::Cells), k);
      c.stage = Stage::Compress;
      c.sample = k;
      c.variant = owner(VariantShares::Cells);
      const std::string prefix = (l_.cell_dir / fmt::format("cell_s{}", k)).string();
      // The last (largest) target is written last, so its existence means the pass finished.
      c.done_file = fmt::format("{}_phi{}.agg", prefix, phi_tag(s_.filling_factors.back()));
      CompressRequest r;
      r.input = t_[bcca_of_[k]].done_file;
      r.targets = s_.filling_factors;
      r.strain_rate = s_.strain_rate;
      if (s_.damping > 0) r.damping = s_.damping;
      r.output_prefix = prefix;
      c.request = r;
      c.deps = {bcca_of_[k]};
      compress_of_[k] = t_.add(c);
    }
  }

  // Cut c >= 2 of a cell: a sphere of its own (another centre in the tiling, drawn by its seed;
  // another orientation of the tiling is only a rotation of the sphere, which the collision's own
  // orientation seed draws anyway) and collisions of its own. Cut 1 keeps the names and seeds of
  // the studies written before cuts existed.
  static std::string cut_tag(int cut) { return cut == 1 ? "" : fmt::format("_c{}", cut); }
  static uint64_t cut_seed(uint64_t seed, int cut) { return cut == 1 ? seed : mix(seed, static_cast<uint64_t>(cut)); }

  StudyTask make_sphere(double phi, double R, int k, int cut) const {
    StudyTask sp;
    const std::string name = fmt::format("sphere_phi{}_R{}_s{}{}", phi_tag(phi), R, k, cut_tag(cut));
    sp.id = own(VariantShares::Spheres) + name;
    sp.stage = Stage::Sphere;
    sp.variant = owner(VariantShares::Spheres);
    sp.phi = phi; sp.radius_r1 = R; sp.sample = k; sp.cut = cut;
    sp.done_file = (l_.sphere_dir / (name + ".agg")).string();
    SphereRequest r;
    r.cell = (l_.cell_dir / fmt::format("cell_s{}_phi{}.agg", k, phi_tag(phi))).string();
    r.radius_r1 = R;
    r.seed = cut_seed(mix(s_.seed, static_cast<uint64_t>(phi * 1e4) * 100000 + tenths(R) * 10 + k), cut);
    r.output = sp.done_file;
    // The study's unset values (<= 0) leave the stage's defaults, as an absent option does.
    r.relax.fast = s_.relax_fast;
    if (s_.relax_ke > 0) r.relax.ke = s_.relax_ke;
    if (s_.relax_stable > 0) r.relax.stable = s_.relax_stable;
    if (s_.damping > 0) r.relax.damping = s_.damping;
    sp.request = r;
    return sp;
  }

  std::size_t sphere(double phi, double R, int k, int cut = 1) {
    const auto key = std::make_tuple(phi, R, k, cut);
    if (const auto it = sphere_of_.find(key); it != sphere_of_.end()) return it->second;
    StudyTask sp = make_sphere(phi, R, k, cut);
    sp.deps = {compress_of_[k]};
    sphere_of_[key] = t_.add(sp);
    return sphere_of_[key];
  }

  StudyTask make_collision(const StudyTask& sp, double v) const {
    StudyTask c;
    const std::string name =
        fmt::format("phi{}_R{}_s{}{}_v{:.3f}", phi_tag(sp.phi), sp.radius_r1, sp.sample, cut_tag(sp.cut), v);
    c.id = l_.id_prefix + "collide_" + name;
    c.stage = Stage::Collide;
    c.variant = l_.variant;
    c.phi = sp.phi; c.radius_r1 = sp.radius_r1; c.sample = sp.sample; c.cut = sp.cut; c.v_m_s = v;
    const std::string run = (l_.run_dir / name).string();
    c.done_file = (fs::path(run) / "summary.json").string();
    // The orientation seed is per (phi, R, sample, cut) and shared by all velocities (docs/physics.md 7).
    CollideRequest r;
    r.a = sp.done_file;
    r.output = run;
    r.cfg.v_imp_m_s = v;
    r.cfg.seed = cut_seed(
        mix(s_.seed, 7 + static_cast<uint64_t>(sp.phi * 1e4) * 1000 + static_cast<uint64_t>(sp.radius_r1) * 10 + sp.sample),
        sp.cut);
    r.cfg.dt = s_.dt;
    r.cfg.end_coefficient = s_.end_coefficient;
    r.cfg.early_end = early_end_from_string(s_.early_end);  // checked when the study file was read
    r.cfg.progress = false;
    if (s_.snapshot_every > 0) r.cfg.snapshot_every = s_.snapshot_every;
    c.request = r;
    return c;
  }

  void collision(std::size_t si, double v) {
    StudyTask c = make_collision(t_[si], v);
    c.deps = {si};
    last_collision_ = t_.add(c);
  }

  // All samples of (phi, R, v), once; returns their mean f_gro when every one has finished.
  // `rungs_after`: what a search may ask for once this cell is complete (StudyTask).
  std::optional<double> cell(double phi, double R, double v, const std::vector<double>& rungs_after = {}) {
    double sum = 0;
    bool complete = true;
    for (int k = 1; k <= s_.samples; ++k)
      for (int cut = 1; cut <= s_.cuts_per_cell; ++cut) {
        collision(sphere(phi, R, k, cut), v);
        t_[last_collision_].search_rungs_after = rungs_after;
        const StudyTask& c = t_[last_collision_];
        if (!task_done(c)) { complete = false; continue; }
        std::ifstream in(c.done_file);
        const auto j = nlohmann::json::parse(in, nullptr, false);
        if (j.is_discarded() || !j.contains("f_gro")) { complete = false; continue; }
        sum += j["f_gro"].get<double>();
      }
    if (!complete) return std::nullopt;
    return sum / (s_.samples * s_.cuts_per_cell);
  }

  // The sequential design of one filling factor over the velocities below fit_v_max
  // (study/search_design.hpp): every batch it has placed, as spheres and collisions.
  void design(double phi) {
    study::DesignSpace sp;
    for (double v : s_.velocities_m_s) if (v < s_.fit_v_max_m_s) sp.velocities.push_back(v);
    if (sp.velocities.empty()) return;
    sp.radii_r1 = study::design_radii(s_.radii_r1.at(phi), s_.search_tolerance);
    sp.cells = s_.samples;
    sp.cuts = s_.cuts_per_cell;
    // Units of the estimator's x (sensitivity.cpp joint_x): ln of the mass in g + (4/3) ln v.
    const double m1_g = derive_constants(s_.material).m1_kg * study::kGramsPerKg;
    sp.x_of = [phi, m1_g](double R, double v) { return std::log(m1_g * phi * R * R * R) - study::kBounceSlope * std::log(v); };
    const std::vector<StudyTask> none;
    sp.collision_cost = [&](double R, double v) { return estimated_work(make_collision(make_sphere(phi, R, 1, 1), v), none); };
    sp.sphere_cost = [&](double R) { return estimated_work(make_sphere(phi, R, 1, 1), none); };
    const double f_threshold = s_.threshold;
    const study::DesignResult result = [&](const study::DesignPoint& p) -> std::optional<study::Outcome> {
      const StudyTask c = make_collision(make_sphere(phi, p.radius_r1, p.cell, p.cut), p.v_m_s);
      if (!task_done(c)) return std::nullopt;
      std::ifstream in(c.done_file);
      const auto j = nlohmann::json::parse(in, nullptr, false);
      if (j.is_discarded() || !j.contains("f_gro") || !j.contains("monomers")) return std::nullopt;
      const double mass_g = j["monomers"]["body1"].get<double>() * m1_g;
      return study::Outcome{std::log(mass_g) - study::kBounceSlope * std::log(p.v_m_s), j["f_gro"].get<double>() < f_threshold};
    };
    study::DesignOptions o;
    o.precision = s_.search_precision;
    o.batch = s_.search_batch;
    o.budget = s_.search_budget;
    const study::DesignPlan plan = study::plan_design(sp, o, result);
    for (const auto& batch : plan.batches)
      for (const auto& p : batch) collision(sphere(phi, p.radius_r1, p.cell, p.cut), p.v_m_s);
  }

  // Plans the whole study: its grid, or its search from the results so far.
  void plan() {
    add_preparation();
    if (s_.grid_mode != "search") {
      // Spheres first (all velocities share them), then every collision.
      std::vector<std::size_t> spheres;
      for (double phi : s_.filling_factors)
        for (double R : s_.radii_r1.at(phi))
          for (int k = 1; k <= s_.samples; ++k)
            for (int cut = 1; cut <= s_.cuts_per_cell; ++cut) spheres.push_back(sphere(phi, R, k, cut));
      for (std::size_t si : spheres)
        for (double v : s_.velocities_m_s) collision(si, v);
      return;
    }
    // Search: each column's finished cells, then the one it asks for next (if any). A study is
    // run in rounds (cmd_study): each round's plan holds what the results so far ask for.
    study::SearchOptions so;
    so.f_threshold = s_.threshold;
    so.tolerance = s_.search_tolerance;
    const bool designed = s_.search_precision > 0;
    for (double phi : s_.filling_factors) {
      if (designed) design(phi);
      for (double v : s_.velocities_m_s) {
        // The design holds the velocities of the m_v1 fit; the others are bisected per column.
        if (designed && v < s_.fit_v_max_m_s) continue;
        const std::vector<double>& ladder = s_.radii_r1.at(phi);
        std::map<double, double> known;
        while (const auto R = study::next_search_radius(ladder, known, so)) {
          std::vector<double> above;
          for (double r : ladder) if (r > *R && !known.count(r)) above.push_back(r);
          const auto f = cell(phi, *R, v, above);
          if (!f) break;
          known[*R] = *f;
        }
      }
    }
  }

 private:
  static uint64_t tenths(double R) { return static_cast<uint64_t>(std::llround(R * 10)); }
  // The id prefix and owner of a task of the stage that a variant shares from `stage` on.
  std::string own(VariantShares stage) const { return l_.shares < stage ? l_.id_prefix : ""; }
  std::string owner(VariantShares stage) const { return l_.shares < stage ? l_.variant : ""; }
  const StudySpec& s_;
  const Layout& l_;
  TaskList& t_;
  std::size_t last_collision_ = 0;
  std::vector<std::size_t> bcca_of_, compress_of_;
  std::map<std::tuple<double, double, int, int>, std::size_t> sphere_of_;
};

}  // namespace

std::vector<StudyTask> plan_study(const StudySpec& s, const std::string& dir) {
  TaskList list;
  const Layout base = baseline_layout(dir);
  Planner(s, base, list).plan();
  for (const StudyVariant& v : s.variants) {
    const Layout l = variant_layout(dir, v);
    Planner(v.spec, l, list).plan();
  }
  return list.take();
}

std::vector<StudyTask> plan_one_study(const StudySpec& s, const std::string& dir, const std::string& variant) {
  TaskList list;
  if (variant.empty()) {
    const Layout base = baseline_layout(dir);
    Planner(s, base, list).plan();
    return list.take();
  }
  for (const StudyVariant& v : s.variants)
    if (v.name == variant) {
      const Layout l = variant_layout(dir, v);
      Planner(v.spec, l, list).plan();
      return list.take();
    }
  throw std::invalid_argument("study " + s.name + " has no variant '" + variant + "'");
}

bool task_done(const StudyTask& t) { return fs::exists(t.done_file); }

const StudyTask* find_task(const std::vector<StudyTask>& tasks, const std::string& id) {
  for (const auto& t : tasks)
    if (t.id == id) return &t;
  return nullptr;
}

std::vector<std::size_t> tasks_of_stage(const std::vector<StudyTask>& tasks, Stage s) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < tasks.size(); ++i) if (tasks[i].stage == s) out.push_back(i);
  return out;
}

}  // namespace dustagg
