#include "dustagg/study/sensitivity.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <tuple>

#include "dustagg/engine/random.hpp"
#include "dustagg/study/logistic.hpp"
#include "dustagg/study/thresholds.hpp"

namespace dustagg {

namespace {

using study::kNaN;

// A quantity of one study: m_crit at (phi, v), or m_v1 at phi (v = 0).
using Key = std::pair<double, double>;

struct Estimates {
  std::map<Key, double> logistic_g, interpolation_g;
};

// The multiset of sample ids a replicate uses (all once for the estimate itself).
using Draw = std::vector<int>;

double joint_x(double mass_g, double v) { return std::log(mass_g) - study::kBounceSlope * std::log(v); }

// Both estimators on the runs of the drawn samples.
Estimates estimate(const StudyRuns& s, const Draw& draw, const SensitivityOptions& opt) {
  std::map<int, int> times;
  for (int k : draw) ++times[k];
  std::map<Key, std::vector<study::Outcome>> per_v, joint;
  std::map<std::tuple<double, double, double>, study::CellSamples> cells;
  std::map<std::tuple<double, double, double>, std::pair<double, int>> cell_mass;
  for (const CollisionRecord& r : s.runs) {
    auto& cm = cell_mass[{r.phi, r.radius_r1, r.v_m_s}];
    cm.first += r.mass_g;
    ++cm.second;
    const auto it = times.find(r.sample);
    if (it == times.end()) continue;
    const bool bounce = r.f_gro < opt.f_threshold;
    auto& c = cells[{r.phi, r.radius_r1, r.v_m_s}];
    c.phi = r.phi;
    c.v_m_s = r.v_m_s;
    for (int t = 0; t < it->second; ++t) {
      per_v[{r.phi, r.v_m_s}].push_back({std::log(r.mass_g), bounce});
      if (r.v_m_s < opt.fit_v_max_m_s) joint[{r.phi, 0.0}].push_back({joint_x(r.mass_g, r.v_m_s), bounce});
      c.f_gro.push_back(r.f_gro);
    }
  }
  Estimates e;
  for (const auto& [k, d] : per_v) {
    const study::LogisticFit f = study::fit_logistic_point(d);
    e.logistic_g[k] = f.ok ? std::exp(f.mu) : kNaN;
  }
  for (const auto& [k, d] : joint) {
    const study::LogisticFit f = study::fit_logistic_point(d);
    e.logistic_g[k] = f.ok ? std::exp(f.mu) : kNaN;
  }
  // The paper's estimator: a cell's mass is its mean over all its samples, as in analysis.cpp.
  std::vector<study::CellSamples> cs;
  for (auto& [k, c] : cells) {
    const auto& cm = cell_mass[k];
    c.mass_kg = cm.first / cm.second / study::kGramsPerKg;
    cs.push_back(c);
  }
  if (cs.empty()) return e;
  study::AnalysisOptions ao;
  ao.f_threshold = opt.f_threshold;
  ao.v_max_m_s = opt.fit_v_max_m_s;
  const study::StudyAnalysis an = study::analyse_thresholds(cs, ao);
  for (const auto& pa : an.per_phi) {
    for (const auto& t : pa.thresholds) e.interpolation_g[{pa.phi, t.v_m_s}] = t.threshold.m_crit_kg * study::kGramsPerKg;
    e.interpolation_g[{pa.phi, 0.0}] = pa.fit.ok() ? pa.fit.m_v1_kg * study::kGramsPerKg : kNaN;
  }
  return e;
}

// The runs of `s` at the cells (phi, R, v, sample) that `other` ran too. A variant's shift is
// taken on these, so that a variant run on part of the grid, or one whose runs are not all done,
// is compared with the baseline on the same cells and not with cells it never had.
StudyRuns on_common_cells(const StudyRuns& s, const StudyRuns& other) {
  using Cell = std::tuple<double, double, double, int, int>;
  std::set<Cell> theirs;
  for (const CollisionRecord& r : other.runs) theirs.insert({r.phi, r.radius_r1, r.v_m_s, r.sample, r.cut});
  StudyRuns c = s;
  c.runs.clear();
  for (const CollisionRecord& r : s.runs)
    if (theirs.count({r.phi, r.radius_r1, r.v_m_s, r.sample, r.cut})) c.runs.push_back(r);
  return c;
}

nlohmann::json num(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

nlohmann::json interval(std::vector<double> v, int replicates) {
  return {{"lo", num(study::percentile(v, 16))}, {"median", num(study::percentile(v, 50))},
          {"hi", num(study::percentile(v, 84))}, {"n_valid", v.size()}, {"replicates", replicates}};
}

// The profile-likelihood fit of a quantity, as JSON (masses in g).
nlohmann::json logistic_json(const std::vector<study::Outcome>& d) {
  const study::LogisticFit f = study::fit_logistic(d);
  nlohmann::json j = {{"runs", f.n}, {"bounces", f.n_bounce}};
  if (f.all_stick) {
    j["note"] = "every run stuck: m_crit above the largest mass";
    j["lower_bound_g"] = num(std::exp(f.x_max));
  } else if (f.all_bounce) {
    j["note"] = "every run bounced: m_crit below the smallest mass";
    j["upper_bound_g"] = num(std::exp(f.x_min));
  } else if (f.no_trend) {
    j["note"] = "bouncing does not grow with mass in these runs: no threshold";
  }
  if (!f.ok) return j;
  j["value_g"] = std::exp(f.mu);
  j["profile_lo_g"] = num(std::exp(f.mu_lo));
  j["profile_hi_g"] = num(std::exp(f.mu_hi));
  j["w_ln_m"] = f.w;
  j["w_lo"] = num(f.w_lo);
  j["w_hi"] = num(f.w_hi);
  j["separable"] = f.separable;
  if (f.separable)
    j["note"] = fmt::format("separable (all stick up to {:.3e} g, all bounce from {:.3e} g): no MLE, the gap's midpoint; "
                            "w at its bound, interval at w >= 1e-3",
                            std::exp(f.x_stick_max), std::exp(f.x_bounce_min));
  return j;
}

}  // namespace

nlohmann::json analyse_sensitivity(const std::vector<StudyRuns>& studies, const SensitivityOptions& opt) {
  if (studies.empty()) return nlohmann::json::object();
  const StudyRuns& base = studies.front();
  auto all_of = [](const StudyRuns& s) {
    Draw d;
    for (int k = 1; k <= s.samples; ++k) d.push_back(k);
    return d;
  };
  std::vector<Estimates> point;
  for (const auto& s : studies) point.push_back(estimate(s, all_of(s), opt));
  std::vector<StudyRuns> base_common(studies.size()), var_common(studies.size());
  std::vector<Estimates> point_base_common(studies.size()), point_var_common(studies.size());
  for (std::size_t i = 1; i < studies.size(); ++i) {
    base_common[i] = on_common_cells(base, studies[i]);
    var_common[i] = on_common_cells(studies[i], base);
    point_base_common[i] = estimate(base_common[i], all_of(base), opt);
    point_var_common[i] = estimate(var_common[i], all_of(studies[i]), opt);
  }
  // Bootstrap: one draw of sample ids per replicate for the baseline and every variant with as many
  // samples (sample k is the same BCCA seed, and where shared the same cell and sphere, in both).
  std::vector<std::map<Key, std::vector<double>>> boot_log(studies.size()), boot_int(studies.size());
  std::vector<std::map<Key, std::vector<double>>> shift_log(studies.size()), shift_int(studies.size());
  Rng rng(opt.seed);
  for (int rep = 0; rep < opt.bootstrap; ++rep) {
    std::map<int, Draw> by_count;
    auto draw_for = [&](int K) -> const Draw& {
      auto it = by_count.find(K);
      if (it != by_count.end()) return it->second;
      Draw d;
      for (int i = 0; i < K; ++i) d.push_back(1 + static_cast<int>(rng.below(static_cast<uint64_t>(K))));
      return by_count.emplace(K, d).first->second;
    };
    auto ratios = [](const std::map<Key, double>& v, const std::map<Key, double>& b, std::map<Key, std::vector<double>>& out) {
      for (const auto& [k, m] : v) {
        const auto c = b.find(k);
        if (std::isfinite(m) && c != b.end() && std::isfinite(c->second)) out[k].push_back(m / c->second);
      }
    };
    for (std::size_t i = 0; i < studies.size(); ++i) {
      const Estimates e = estimate(studies[i], draw_for(studies[i].samples), opt);
      for (const auto& [k, m] : e.logistic_g)
        if (std::isfinite(m)) boot_log[i][k].push_back(m);
      for (const auto& [k, m] : e.interpolation_g)
        if (std::isfinite(m)) boot_int[i][k].push_back(m);
      if (i == 0) continue;
      const Estimates eb = estimate(base_common[i], draw_for(base.samples), opt);
      const Estimates ev = estimate(var_common[i], draw_for(studies[i].samples), opt);
      ratios(ev.logistic_g, eb.logistic_g, shift_log[i]);
      ratios(ev.interpolation_g, eb.interpolation_g, shift_int[i]);
    }
  }
  nlohmann::json out_studies = nlohmann::json::array();
  for (std::size_t i = 0; i < studies.size(); ++i) {
    const StudyRuns& s = studies[i];
    std::map<Key, std::vector<study::Outcome>> per_v;
    for (const CollisionRecord& r : s.runs) {
      const bool bounce = r.f_gro < opt.f_threshold;
      per_v[{r.phi, r.v_m_s}].push_back({std::log(r.mass_g), bounce});
      if (r.v_m_s < opt.fit_v_max_m_s) per_v[{r.phi, 0.0}].push_back({joint_x(r.mass_g, r.v_m_s), bounce});
    }
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& [k, d] : per_v) {
      nlohmann::json row = {{"phi", k.first}, {"quantity", k.second > 0 ? "m_crit" : "m_v1"},
                            {"v_m_per_s", k.second > 0 ? nlohmann::json(k.second) : nlohmann::json(nullptr)}};
      nlohmann::json lg = logistic_json(d);
      lg["bootstrap_g"] = interval(boot_log[i][k], opt.bootstrap);
      const auto ip = point[i].interpolation_g.find(k);
      nlohmann::json in = {{"value_g", num(ip == point[i].interpolation_g.end() ? kNaN : ip->second)},
                           {"bootstrap_g", interval(boot_int[i][k], opt.bootstrap)}};
      row["logistic"] = lg;
      row["interpolation"] = in;
      if (i > 0) {
        // A copy of the binding: clang 14 (the fuzzing build) does not capture structured bindings.
        const Key key = k;
        auto ratio = [&key](const std::map<Key, double>& v, const std::map<Key, double>& b) {
          const auto a = v.find(key), c = b.find(key);
          return (a == v.end() || c == b.end()) ? kNaN : a->second / c->second;
        };
        auto value = [&key](const std::map<Key, double>& v) {
          const auto a = v.find(key);
          return num(a == v.end() ? kNaN : a->second);
        };
        const Estimates& pv = point_var_common[i];
        const Estimates& pb = point_base_common[i];
        row["shift"] = {{"logistic", {{"ratio", num(ratio(pv.logistic_g, pb.logistic_g))},
                                      {"variant_g", value(pv.logistic_g)}, {"baseline_g", value(pb.logistic_g)},
                                      {"bootstrap", interval(shift_log[i][k], opt.bootstrap)}}},
                        {"interpolation", {{"ratio", num(ratio(pv.interpolation_g, pb.interpolation_g))},
                                           {"variant_g", value(pv.interpolation_g)}, {"baseline_g", value(pb.interpolation_g)},
                                           {"bootstrap", interval(shift_int[i][k], opt.bootstrap)}}}};
      }
      rows.push_back(row);
    }
    out_studies.push_back({{"name", s.name}, {"changed", s.changed}, {"shares", to_string(s.shares)},
                           {"paired", i > 0 && s.shares == VariantShares::Spheres},
                           {"resampling", i == 0 || s.samples == base.samples ? "joint sample ids" : "independent"},
                           {"samples", s.samples}, {"collisions", s.runs.size()},
                           {"common_collisions", i == 0 ? s.runs.size() : var_common[i].runs.size()}, {"rows", rows}});
    if (!s.grid.empty()) out_studies.back()["grid"] = s.grid;
  }
  return {{"threshold_f", opt.f_threshold},
          {"fit_v_max_m_per_s", opt.fit_v_max_m_s},
          {"estimators",
           {{"logistic", "maximum-likelihood fit of P(bounce) = 1/(1+exp(-(ln m - ln m_crit)/w)) to single runs; m_v1 "
                         "jointly over v < fit_v_max with ln m_crit(v) = ln m_v1 - 4/3 ln v; profile-likelihood 68.3% "
                         "interval (log-likelihood drop 0.5)"},
            {"interpolation", "docs/physics.md 8.2-8.3: first downward crossing of the sample-mean f_gro, linear in log m; "
                              "m_v1 by the fixed-slope fit"},
            {"bootstrap", "16-84% over sample ids drawn with replacement, one draw for the baseline and each variant "
                          "with as many samples (paired where the variant shares the spheres)"},
            {"shift", "variant / baseline, both estimated on the cells (phi, R, v, sample) that both ran"}}},
          {"bootstrap_replicates", opt.bootstrap},
          {"seed", opt.seed},
          {"studies", out_studies}};
}

namespace {
std::string g(const nlohmann::json& x) { return x.is_number() ? fmt::format("{:.4e}", x.get<double>()) : ""; }
std::string r3(const nlohmann::json& x) { return x.is_number() ? fmt::format("{:.3f}", x.get<double>()) : ""; }
// A value as the study file's author wrote it: toml++ records doubles with all their digits
// (0.050000000000000003), which the shortest form that reads back the same shows as 0.05.
std::string value_shown(const std::string& v) {
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  return (!v.empty() && end == v.c_str() + v.size()) ? fmt::format("{}", x) : v;
}
std::string changed_text(const nlohmann::json& c) {
  std::string s;
  for (const auto& [k, v] : c.items()) s += (s.empty() ? "" : "; ") + k + " = " + value_shown(v.get<std::string>());
  return s.empty() ? "(baseline)" : s;
}
}  // namespace

std::string sensitivity_csv(const nlohmann::json& s) {
  std::string out = "study,changed,shares,phi,quantity,v_m_per_s,estimator,value_g,lo_g,hi_g,interval,shift,shift_lo,shift_hi,note\n";
  if (!s.contains("studies")) return out;
  for (const auto& st : s["studies"]) {
    for (const auto& row : st["rows"]) {
      const std::string v = row["v_m_per_s"].is_number() ? fmt::format("{}", row["v_m_per_s"].get<double>()) : "";
      for (const char* est : {"logistic", "interpolation"}) {
        const auto& e = row[est];
        const bool lg = std::string(est) == "logistic";
        const auto& lo = lg ? e.value("profile_lo_g", nlohmann::json()) : e["bootstrap_g"]["lo"];
        const auto& hi = lg ? e.value("profile_hi_g", nlohmann::json()) : e["bootstrap_g"]["hi"];
        std::string sh, shl, shh;
        if (row.contains("shift")) {
          const auto& x = row["shift"][est];
          sh = r3(x["ratio"]); shl = r3(x["bootstrap"]["lo"]); shh = r3(x["bootstrap"]["hi"]);
        }
        std::string note = e.value("note", "");
        for (char& c : note) if (c == ',') c = ';';
        std::string ch = changed_text(st["changed"]);
        for (char& c : ch) if (c == ',') c = ';';
        out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", st["name"].get<std::string>(), ch,
                           st["shares"].get<std::string>(), row["phi"].get<double>(), row["quantity"].get<std::string>(), v,
                           est, g(e.value("value_g", nlohmann::json())), g(lo), g(hi),
                           lg ? "profile 68%" : "bootstrap 16-84%", sh, shl, shh, note);
      }
    }
  }
  return out;
}

std::string sensitivity_table(const nlohmann::json& s) {
  std::string out;
  if (!s.contains("studies")) return out;
  out += "  sensitivity (masses in g; logistic: MLE [profile 68%]; interpolation: [bootstrap 16-84%]; shift: variant / "
         "baseline [bootstrap 16-84%])\n";
  auto iv = [](const nlohmann::json& v, const nlohmann::json& lo, const nlohmann::json& hi) {
    if (!v.is_number()) return std::string("-");
    return fmt::format("{:.3e} [{}, {}]", v.get<double>(), lo.is_number() ? fmt::format("{:.2e}", lo.get<double>()) : "open",
                       hi.is_number() ? fmt::format("{:.2e}", hi.get<double>()) : "open");
  };
  auto sh = [](const nlohmann::json& x) {
    if (!x["ratio"].is_number()) return std::string("-");
    const auto& b = x["bootstrap"];
    return fmt::format("x{:.2f} [{}, {}]", x["ratio"].get<double>(), b["lo"].is_number() ? fmt::format("{:.2f}", b["lo"].get<double>()) : "?",
                       b["hi"].is_number() ? fmt::format("{:.2f}", b["hi"].get<double>()) : "?");
  };
  for (const auto& st : s["studies"]) {
    const std::string grid = st.contains("grid") ? "; on " + st["grid"].get<std::string>() : "";
    const std::string common = st["name"] == "baseline" ? ""
        : fmt::format(", {} on cells the baseline ran", st.value("common_collisions", std::size_t{0}));
    out += fmt::format("  {} ({}{}; shares {}, {} collisions{})\n", st["name"].get<std::string>(), changed_text(st["changed"]),
                       grid, st["shares"].get<std::string>(), st["collisions"].get<std::size_t>(), common);
    for (const auto& row : st["rows"]) {
      const auto& lg = row["logistic"];
      const auto& in = row["interpolation"];
      std::string what = row["quantity"] == "m_v1" ? fmt::format("phi {} m_v1", row["phi"].get<double>())
                                                   : fmt::format("phi {} v {:.3g}", row["phi"].get<double>(), row["v_m_per_s"].get<double>());
      std::string l = iv(lg.value("value_g", nlohmann::json()), lg.value("profile_lo_g", nlohmann::json()),
                         lg.value("profile_hi_g", nlohmann::json()));
      if (lg.contains("lower_bound_g")) l = fmt::format("> {:.3e}", lg["lower_bound_g"].get<double>());
      if (lg.contains("upper_bound_g")) l = fmt::format("< {:.3e}", lg["upper_bound_g"].get<double>());
      if (lg.value("separable", false)) l += " (separable)";
      out += fmt::format("    {:<18} logistic {:<40} interpolation {:<36}", what, l,
                         iv(in["value_g"], in["bootstrap_g"]["lo"], in["bootstrap_g"]["hi"]));
      if (row.contains("shift"))
        out += fmt::format(" shift {} / {}", sh(row["shift"]["logistic"]), sh(row["shift"]["interpolation"]));
      out += "\n";
    }
  }
  return out;
}

}  // namespace dustagg
