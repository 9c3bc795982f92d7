#include "dustagg/study/study_file.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <set>
#include <sstream>

#include "dustagg/io/input_error.hpp"
#include "dustagg/io/material_file.hpp"
#include "dustagg/prepare/relax.hpp"

namespace dustagg {

namespace {

// Closest known key, to suggest a fix for a misspelling.
std::string suggestion(const std::string& key, const std::set<std::string>& known) {
  auto dist = [](const std::string& a, const std::string& b) {
    std::vector<std::size_t> d(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) d[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
      std::size_t prev = d[0];
      d[0] = i;
      for (std::size_t j = 1; j <= b.size(); ++j) {
        const std::size_t cur = d[j];
        d[j] = std::min({d[j] + 1, d[j - 1] + 1, prev + (a[i - 1] == b[j - 1] ? 0 : 1)});
        prev = cur;
      }
    }
    return d[b.size()];
  };
  std::string best;
  std::size_t bd = 4;
  for (const auto& k : known) {
    const std::size_t dd = dist(key, k);
    if (dd < bd) { bd = dd; best = k; }
  }
  return best.empty() ? "" : " (did you mean '" + best + "'?)";
}

struct Reader {
  std::string file;
  void check_keys(const toml::table& t, const std::string& table, const std::set<std::string>& known) const {
    for (const auto& [k, v] : t) {
      (void)v;
      const std::string key(k.str());
      if (!known.count(key))
        throw InputError(file + ": [" + table + "]", "unknown key '" + key + "'" + suggestion(key, known));
    }
  }
  std::string where(const std::string& table, const std::string& key) const { return file + ": [" + table + "]." + key; }
  double number(const toml::table& t, const std::string& table, const std::string& key, double def, bool required = false) const {
    const toml::node* n = t.get(key);
    if (!n) {
      if (required) throw InputError(where(table, key), "missing");
      return def;
    }
    if (!n->is_number()) throw InputError(where(table, key), "must be a number");
    const double v = *n->value<double>();
    if (!std::isfinite(v)) throw InputError(where(table, key), "must be finite");
    return v;
  }
  // unset_allowed: an absent key keeps `def` even when it is not positive (a "not set" marker).
  double positive(const toml::table& t, const std::string& table, const std::string& key, double def, bool required = false,
                  bool unset_allowed = false) const {
    if (unset_allowed && !t.get(key)) return def;
    const double v = number(t, table, key, def, required);
    if (!(v > 0)) throw InputError(where(table, key), "must be positive");
    return v;
  }
  // A whole number in [lo, hi] (counts, seeds): a value outside an integer type's range has no
  // integer value, and casting it would be undefined (the libFuzzer harness found
  // `bcca_monomers = 2E56`).
  double whole(const toml::table& t, const std::string& table, const std::string& key, double def, double lo, double hi) const {
    const double v = number(t, table, key, def);
    if (v != std::floor(v)) throw InputError(where(table, key), "must be a whole number");
    if (v < lo || v > hi) {
      std::ostringstream range;
      range.precision(17);
      range << "must be from " << lo << " to " << hi;
      throw InputError(where(table, key), range.str());
    }
    return v;
  }
  std::vector<double> numbers(const toml::table& t, const std::string& table, const std::string& key, bool required) const {
    const toml::node* n = t.get(key);
    std::vector<double> out;
    if (!n) {
      if (required) throw InputError(where(table, key), "missing");
      return out;
    }
    const toml::array* a = n->as_array();
    if (!a) throw InputError(where(table, key), "must be an array of numbers");
    for (const auto& e : *a) {
      if (!e.is_number()) throw InputError(where(table, key), "must be an array of numbers");
      const double v = *e.value<double>();
      if (!(std::isfinite(v) && v > 0)) throw InputError(where(table, key), "entries must be positive and finite");
      out.push_back(v);
    }
    return out;
  }
  std::string choice(const toml::table& t, const std::string& table, const std::string& key,
                     const std::vector<std::string>& allowed, const std::string& def) const {
    const toml::node* n = t.get(key);
    if (!n) return def;
    std::string all;
    for (const auto& a : allowed) all += (all.empty() ? "" : ", ") + a;
    if (!n->is_string()) throw InputError(where(table, key), "must be a string: one of " + all);
    const std::string v = *n->value<std::string>();
    for (const auto& a : allowed) if (v == a) return v;
    throw InputError(where(table, key), "'" + v + "' is not one of " + all);
  }
  bool flag(const toml::table& t, const std::string& table, const std::string& key, bool def) const {
    const toml::node* n = t.get(key);
    if (!n) return def;
    if (!n->is_boolean()) throw InputError(where(table, key), "must be true or false");
    return *n->value<bool>();
  }
  const toml::table& sub(const toml::table& root, const std::string& name, bool required) const {
    static const toml::table empty;
    const toml::node* n = root.get(name);
    if (!n) {
      if (required) throw InputError(file, "missing table [" + name + "]");
      return empty;
    }
    if (!n->is_table()) throw InputError(file + ": " + name, "must be a table");
    return *n->as_table();
  }
};

}  // namespace

const std::vector<StudyKey>& study_keys() {
  static const std::vector<StudyKey> keys = [] {
    const StudySpec d;
    const RelaxOptions relax;
    auto num = [](double v) { return fmt::format("{}", v); };
    return std::vector<StudyKey>{
        {"study", "name", "", "required", "the study's name (a string), recorded in every output"},
        {"study", "seed", "", num(static_cast<double>(d.seed)), "seed of every random stream of the study (BCCAs, cuts, orientations)"},
        {"study", "samples", "", num(d.samples), "independent samples (BCCAs) per grid cell; sample k collides with a copy of itself (the paper: 4)"},
        {"study", "bcca_monomers", "monomers", num(static_cast<double>(d.bcca_monomers)), "monomers of each BCCA, a power of two (the paper: 16384)"},
        {"study", "material_preset", "", d.material.name, "built-in material (docs/materials.md); or a [material] table, not both"},
        {"material", "(keys of docs/materials.md)", "in the key's name", "the ice preset", "the material as a table: r1_um, rho_g_cm3, gamma_mJ_m2, poisson, young_GPa, xi_crit_nm, twist_stiffness, ..."},
        {"grid", "filling_factors", "", "required", "filling factors of the compressed cells, each in (0, 0.74), e.g. [0.4, 0.45, 0.5]"},
        {"grid", "radii_r1", "r1", "required", "a table: for each filling factor (as a key, e.g. \"0.4\") the list of sphere radii"},
        {"grid", "velocities_m_per_s", "m/s", "the paper's grid", "impact velocities; absent: 2 x 10^(0.1 i) m/s, i < velocity_count"},
        {"grid", "velocity_count", "", num(kPaperVelocityCount), "length of the paper's velocity grid when velocities_m_per_s is absent"},
        {"grid", "mode", "", d.grid_mode, "full (every radius at every velocity) or search (bisect the threshold per phi and v; docs/studies.md)"},
        {"grid", "search_tolerance", "relative", num(d.search_tolerance), "search mode: relative width in radius at which the bisection stops"},
        {"grid", "cuts_per_cell", "spheres", num(d.cuts_per_cell), "spheres cut from each compressed cell at other centres of its tiling, each a sample (cut 1: a study without cuts; docs/studies.md)"},
        {"grid", "search_precision", "factor", "none", "search mode: the sequential design, stopping once m_v1 is known to this factor at 1 sigma (e.g. 1.3; docs/studies.md)"},
        {"grid", "search_batch", "collisions", num(d.search_batch), "sequential design: collisions placed at a time"},
        {"grid", "search_budget", "collisions", "0 (no cap)", "sequential design: at most this many collisions per filling factor"},
        {"preparation", "strain_rate", "1/t_c", num(d.strain_rate), "compression rate C_v (docs/physics.md 6.2, A4)"},
        {"preparation", "relax_fast", "", d.relax_fast ? "true" : "false", "shortened sphere relaxation (demo and tests only)"},
        {"preparation", "damping", "", num(relax.damping), "k_n of the damping in compression and relaxation (docs/physics.md 4, A3)"},
        {"preparation", "relax_ke", "F_c delta_c", num(relax.ke_per_monomer), "relaxation stop: kinetic energy per monomer (docs/physics.md 6.6, A19)"},
        {"preparation", "relax_stable", "t_c", num(relax.stable_time), "relaxation stop: time the contact count stays constant (A19)"},
        {"collision", "dt", "t_c", num(d.dt), "time step (docs/physics.md 3.2, A21)"},
        {"collision", "end_coefficient", "", num(d.end_coefficient), "C_end of t_end = C_end (R/r1) (v / 1 m/s)^-1 t_c (docs/physics.md 7, A2)"},
        {"collision", "early_end", "", d.early_end, "off, on (stop once the outcome is settled) or shadow (run to t_end, record when it settled); docs/collisions.md"},
        {"collision", "snapshot_every", "steps", num(static_cast<double>(d.snapshot_every)), "a VTK snapshot every so many steps (0: only the phase snapshots)"},
        {"analysis", "threshold", "", num(d.threshold), "f_gro at which a cell counts as sticking (docs/physics.md 8.2)"},
        {"analysis", "fit_v_max_m_per_s", "m/s", num(d.fit_v_max_m_s), "velocities below this enter the fixed-slope fit of m_v1 (docs/physics.md 8.3)"},
        {"analysis", "bootstrap", "replicates", num(d.bootstrap), "bootstrap replicates over samples for the intervals (0: none)"},
        {"analysis", "coordination_radius_r1", "r1", num(d.coordination_radius_r1), "sphere radius whose coordination is histogrammed (0: the largest)"},
        {"analysis", "disk_file", "path", "the placeholder disk", "disk TOML for the disk application (docs/disk.md)"},
        {"variants", "NAME.TABLE.KEY", "", "none", "a named copy of the study changing model choices in [study], [material], [preparation], [collision] (docs/sensitivity.md)"},
    };
  }();
  return keys;
}

std::vector<double> paper_velocity_grid(int count, double base, double step) {
  std::vector<double> v;
  for (int i = 0; i < count; ++i) v.push_back(base * std::pow(10.0, step * i));
  return v;
}

namespace {

// The keys study_keys() lists for one TOML table.
std::set<std::string> keys_of(const std::string& table) {
  std::set<std::string> keys;
  for (const StudyKey& k : study_keys())
    if (k.table == table) keys.insert(k.key);
  return keys;
}

// The TOML tables a study file may have: those of study_keys().
std::set<std::string> tables_of_keys() {
  std::set<std::string> tables;
  for (const StudyKey& k : study_keys()) tables.insert(k.table);
  return tables;
}

// The study tables of `root` (no [variants]); `path` names the file (and variant) in errors.
StudySpec parse_study(const toml::table& root, const std::string& path) {
  Reader r{path};
  r.check_keys(root, "top level", tables_of_keys());
  StudySpec s;
  const auto& st = r.sub(root, "study", true);
  r.check_keys(st, "study", keys_of("study"));
  const toml::node* name = st.get("name");
  if (!name || !name->is_string()) throw InputError(r.where("study", "name"), "missing (a string)");
  s.name = *name->value<std::string>();
  // Seeds up to 2^53: the TOML number is read as a double, exact up to there.
  s.seed = static_cast<uint64_t>(r.whole(st, "study", "seed", static_cast<double>(s.seed), 1, 9007199254740992.0));
  s.samples = static_cast<int>(r.whole(st, "study", "samples", s.samples, 1, 1e6));
  s.bcca_monomers = static_cast<std::size_t>(r.whole(st, "study", "bcca_monomers", static_cast<double>(s.bcca_monomers), 1, 1073741824.0));
  if (s.bcca_monomers & (s.bcca_monomers - 1)) throw InputError(r.where("study", "bcca_monomers"), "must be a power of two");
  if (const toml::node* mp = st.get("material_preset")) {
    if (!mp->is_string()) throw InputError(r.where("study", "material_preset"), "must be a string");
    s.material = material_preset(*mp->value<std::string>());
  }
  if (root.get("material")) {
    if (st.get("material_preset")) throw InputError(path, "give either [study].material_preset or a [material] table, not both");
    s.material = parse_material(r.sub(root, "material", true), path + ": [material]");
  }

  const auto& g = r.sub(root, "grid", true);
  r.check_keys(g, "grid", keys_of("grid"));
  s.grid_mode = r.choice(g, "grid", "mode", {"full", "search"}, s.grid_mode);
  s.search_tolerance = r.positive(g, "grid", "search_tolerance", s.search_tolerance);
  s.cuts_per_cell = static_cast<int>(r.whole(g, "grid", "cuts_per_cell", s.cuts_per_cell, 1, 1000));
  s.search_batch = static_cast<int>(r.whole(g, "grid", "search_batch", s.search_batch, 1, 1e4));
  s.search_budget = static_cast<int>(r.whole(g, "grid", "search_budget", s.search_budget, 0, 1e7));
  if (g.get("search_precision")) {
    s.search_precision = r.number(g, "grid", "search_precision", 0);
    if (!(s.search_precision > 1))
      throw InputError(r.where("grid", "search_precision"), "must be a factor above 1 (e.g. 1.3: m_v1 to x/1.3 at 1 sigma)");
    if (s.grid_mode != "search")
      throw InputError(r.where("grid", "search_precision"), "needs mode = \"search\" (the design places the runs of a search)");
  }
  for (const char* k : {"search_batch", "search_budget"})
    if (g.get(k) && !(s.search_precision > 0))
      throw InputError(r.where("grid", k), "belongs to the sequential design: set search_precision too");
  s.filling_factors = r.numbers(g, "grid", "filling_factors", true);
  if (s.filling_factors.empty()) throw InputError(r.where("grid", "filling_factors"), "empty grid");
  for (double phi : s.filling_factors)
    if (!(phi < 0.74)) throw InputError(r.where("grid", "filling_factors"), "filling factors must lie in (0, 0.74)");
  const auto& radii = r.sub(g, "radii_r1", true);
  std::set<std::string> phi_keys;
  for (double phi : s.filling_factors) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", phi);
    phi_keys.insert(buf);
  }
  r.check_keys(radii, "grid.radii_r1", phi_keys);
  for (double phi : s.filling_factors) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", phi);
    auto v = r.numbers(radii, "grid.radii_r1", buf, true);
    if (v.empty()) throw InputError(r.where("grid.radii_r1", buf), "empty grid");
    s.radii_r1[phi] = v;
  }
  if (g.get("velocities_m_per_s")) {
    s.velocities_m_s = r.numbers(g, "grid", "velocities_m_per_s", true);
  } else {
    const double n = r.whole(g, "grid", "velocity_count", kPaperVelocityCount, 1, 1e4);
    s.velocities_m_s = paper_velocity_grid(static_cast<int>(n));
  }
  if (s.velocities_m_s.empty()) throw InputError(r.where("grid", "velocities_m_per_s"), "empty grid");

  const auto& p = r.sub(root, "preparation", false);
  r.check_keys(p, "preparation", keys_of("preparation"));
  s.strain_rate = r.positive(p, "preparation", "strain_rate", s.strain_rate);
  s.relax_fast = r.flag(p, "preparation", "relax_fast", s.relax_fast);
  s.damping = r.positive(p, "preparation", "damping", s.damping, false, true);
  s.relax_ke = r.positive(p, "preparation", "relax_ke", s.relax_ke, false, true);
  s.relax_stable = r.positive(p, "preparation", "relax_stable", s.relax_stable, false, true);

  const auto& c = r.sub(root, "collision", false);
  r.check_keys(c, "collision", keys_of("collision"));
  s.dt = r.positive(c, "collision", "dt", s.dt);
  s.end_coefficient = r.positive(c, "collision", "end_coefficient", s.end_coefficient);
  s.early_end = r.choice(c, "collision", "early_end", {"off", "on", "shadow"}, s.early_end);
  s.snapshot_every = static_cast<int64_t>(r.number(c, "collision", "snapshot_every", static_cast<double>(s.snapshot_every)));

  const auto& a = r.sub(root, "analysis", false);
  r.check_keys(a, "analysis", keys_of("analysis"));
  s.threshold = r.positive(a, "analysis", "threshold", s.threshold);
  s.fit_v_max_m_s = r.positive(a, "analysis", "fit_v_max_m_per_s", s.fit_v_max_m_s);
  s.bootstrap = static_cast<int>(r.whole(a, "analysis", "bootstrap", s.bootstrap, 0, 1e7));
  s.coordination_radius_r1 = r.number(a, "analysis", "coordination_radius_r1", s.coordination_radius_r1);
  if (const toml::node* d = a.get("disk_file")) {
    if (!d->is_string()) throw InputError(r.where("analysis", "disk_file"), "must be a string");
    s.disk_file = *d->value<std::string>();
  }
  return s;
}

// The baseline's material as a [material] table in SI keys, for variants to override.
toml::table material_table(const Material& m) {
  return toml::table{{"name", m.name},         {"r1_m", m.r1_m},       {"rho_kg_m3", m.rho_kg_m3},
                     {"gamma_J_m2", m.gamma_J_m2}, {"poisson", m.poisson}, {"young_Pa", m.young_Pa},
                     {"xi_crit_m", m.xi_crit_m}, {"twist_stiffness", std::string(to_string(m.twist))}};
}

std::string value_text(const toml::node& n) {
  std::ostringstream o;
  n.visit([&](const auto& x) { o << x; });
  return o.str();
}

// The tables a variant may change, and the most it can then share with the baseline.
VariantShares shares_of(const std::string& table, const std::string& key) {
  if (table == "collision") return VariantShares::Spheres;
  if (table == "preparation")
    return (key == "strain_rate" || key == "damping") ? VariantShares::Bcca : VariantShares::Cells;
  return VariantShares::Nothing;  // [material], [study].bcca_monomers / material_preset
}

// A variant may run on part of the baseline's velocities, to spend a campaign's steps on the
// choices rather than on every velocity of each; its shift is then taken on the cells it shares
// with the baseline (study/sensitivity). Anything but a subset would leave it nothing to pair.
std::string velocity_subset(const toml::table& keys, const StudySpec& base, const std::string& at) {
  for (const auto& [kk, kn] : keys) {
    (void)kn;
    if (kk.str() != "velocities_m_per_s")
      throw InputError(at + ".grid." + std::string(kk.str()),
                       "cannot be varied: a variant may only narrow grid.velocities_m_per_s to some of the baseline's");
  }
  const toml::array* a = keys.get("velocities_m_per_s")->as_array();
  if (!a || a->empty()) throw InputError(at + ".grid.velocities_m_per_s", "must be a non-empty list of the baseline's velocities");
  std::string text;
  for (const auto& n : *a) {
    const std::optional<double> x = n.value<double>();
    const bool in_base = x && std::any_of(base.velocities_m_s.begin(), base.velocities_m_s.end(),
                                          [&](double b) { return std::abs(b - *x) <= 1e-12 * std::abs(b); });
    if (!in_base)
      throw InputError(at + ".grid.velocities_m_per_s",
                       fmt::format("{} is not one of the baseline's velocities", x ? fmt::format("{}", *x) : "a non-number"));
    text += (text.empty() ? "" : ", ") + fmt::format("{}", *x);
  }
  return "velocities_m_per_s = [" + text + "]";
}

StudyVariant parse_variant(const toml::table& root, const StudySpec& base, const std::string& name, const toml::node& node,
                           const std::string& path) {
  const std::string at = path + ": [variants." + name + "]";
  if (name.empty() || name == "baseline" || name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-") != std::string::npos)
    throw InputError(at, "a variant's name is letters, digits, '_' and '-' (and not 'baseline')");
  const toml::table* vt = node.as_table();
  if (!vt || vt->empty()) throw InputError(at, "must be a table of the keys it changes, e.g. collision.dt = 0.05");
  toml::table merged = root;
  merged.erase("variants");
  StudyVariant v;
  v.name = name;
  v.shares = VariantShares::Spheres;
  const std::set<std::string> tables{"study", "material", "preparation", "collision", "grid"};
  for (const auto& [tk, tn] : *vt) {
    const std::string table(tk.str());
    if (!tables.count(table))
      throw InputError(at, "cannot change [" + table + "]: a variant changes model choices in [study] (bcca_monomers, "
                           "material_preset), [material], [preparation] or [collision], and may run on part of the "
                           "baseline's velocities (grid.velocities_m_per_s)" + suggestion(table, tables));
    const toml::table* keys = tn.as_table();
    if (!keys || keys->empty()) throw InputError(at + "." + table, "must hold keys, e.g. " + table + ".KEY = VALUE");
    if (table == "grid") {
      v.grid = velocity_subset(*keys, base, at);
      toml::table& grid = *merged["grid"].as_table();
      grid.erase("velocity_count");
      grid.insert_or_assign("velocities_m_per_s", *keys->get("velocities_m_per_s"));
      continue;
    }
    if (table == "material" && !merged.get("material")) {
      // The baseline's material (a preset, or the default) written out, so that keys override it.
      merged.insert_or_assign("material", material_table(base.material));
      if (auto* st = merged["study"].as_table()) st->erase("material_preset");
    }
    if (table == "study" && keys->get("material_preset")) merged.erase("material");
    toml::table& dest = *merged.emplace(table, toml::table{}).first->second.as_table();
    for (const auto& [kk, kn] : *keys) {
      const std::string key(kk.str());
      if (table == "study" && key != "bcca_monomers" && key != "material_preset")
        throw InputError(at + ".study." + key, "cannot be varied: a variant shares the baseline's identity, samples and seeds");
      if (kn.is_table() || kn.is_array()) throw InputError(at + "." + table + "." + key, "must be a single value");
      if (table == "material") {
        // A key in another unit replaces the baseline's (gamma_mJ_m2 replaces gamma_J_m2).
        const std::string stem = key.substr(0, key.find('_'));
        std::vector<std::string> drop;
        for (const auto& [bk, bn] : dest) {
          (void)bn;
          if (std::string(bk.str()).substr(0, std::string(bk.str()).find('_')) == stem) drop.emplace_back(bk.str());
        }
        for (const auto& d : drop) dest.erase(d);
      }
      dest.insert_or_assign(key, kn);
      v.changed[table + "." + key] = value_text(kn);
      v.shares = std::min(v.shares, shares_of(table, key));
    }
  }
  if (v.changed.empty()) throw InputError(at, "changes no model choice: a variant's grid keys only narrow where it runs");
  v.spec = parse_study(merged, path + " (variant " + name + ")");
  return v;
}

}  // namespace

const char* to_string(VariantShares s) {
  switch (s) {
    case VariantShares::Nothing: return "nothing";
    case VariantShares::Bcca: return "bcca";
    case VariantShares::Cells: return "cells";
    case VariantShares::Spheres: return "spheres";
  }
  return "?";
}

std::string variant_dir(const std::string& dir, const std::string& name) {
  return (std::filesystem::path(dir) / "variants" / name).string();
}

StudySpec read_study_file(const std::string& path) {
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw InputError(path + ":" + std::to_string(e.source().begin.line), "not valid TOML: " + std::string(e.description()));
  }
  StudySpec s = parse_study(root, path);
  if (const toml::node* vs = root.get("variants")) {
    const toml::table* t = vs->as_table();
    if (!t) throw InputError(path + ": variants", "must be a table of named variants, e.g. [variants.small_dt]");
    for (const auto& [k, n] : *t) s.variants.push_back(parse_variant(root, s, std::string(k.str()), n, path));
  }
  return s;
}

nlohmann::json study_json(const StudySpec& s) {
  nlohmann::json radii = nlohmann::json::object();
  for (const auto& [phi, rs] : s.radii_r1) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", phi);
    radii[buf] = rs;
  }
  nlohmann::json j = {{"name", s.name},
          {"material", {{"name", s.material.name}, {"r1_m", s.material.r1_m}, {"rho_kg_m3", s.material.rho_kg_m3},
                        {"gamma_J_m2", s.material.gamma_J_m2}, {"poisson", s.material.poisson},
                        {"young_Pa", s.material.young_Pa}, {"xi_crit_m", s.material.xi_crit_m},
                        {"twist_stiffness", to_string(s.material.twist)}}},
          {"bcca_monomers", s.bcca_monomers},
          {"samples", s.samples},
          {"seed", s.seed},
          {"filling_factors", s.filling_factors},
          {"radii_r1", radii},
          {"velocities_m_per_s", s.velocities_m_s},
          {"strain_rate", s.strain_rate},
          {"relax_fast", s.relax_fast},
          {"dt", s.dt},
          {"end_coefficient", s.end_coefficient},
          {"early_end", s.early_end},
          {"grid_mode", s.grid_mode},
          {"search_tolerance", s.search_tolerance},
          {"snapshot_every", s.snapshot_every},
          {"threshold", s.threshold},
          {"fit_v_max_m_per_s", s.fit_v_max_m_s},
          {"bootstrap", s.bootstrap},
          {"coordination_radius_r1", s.coordination_radius_r1},
          {"disk_file", s.disk_file}};
  // Recorded only when set, so that directories of studies written before these keys still match.
  if (s.damping > 0) j["damping"] = s.damping;
  if (s.relax_ke > 0) j["relax_ke"] = s.relax_ke;
  if (s.relax_stable > 0) j["relax_stable"] = s.relax_stable;
  if (s.cuts_per_cell != 1) j["cuts_per_cell"] = s.cuts_per_cell;
  if (s.search_precision > 0) {
    j["search_precision"] = s.search_precision;
    j["search_batch"] = s.search_batch;
    j["search_budget"] = s.search_budget;
  }
  if (!s.variants.empty()) {
    nlohmann::json vs = nlohmann::json::object();
    for (const auto& v : s.variants)
    {
      vs[v.name] = {{"changed", v.changed}, {"shares", to_string(v.shares)}, {"spec", study_json(v.spec)}};
      if (!v.grid.empty()) vs[v.name]["grid"] = v.grid;
    }
    j["variants"] = vs;
  }
  return j;
}

}  // namespace dustagg
