#include "dustagg/study/analysis.hpp"

#include <cmath>
#include <cstdio>
#include <string>
#include <map>
#include <tuple>

#include <fmt/format.h>

#include <algorithm>
#include <set>

#include "dustagg/engine/random.hpp"
#include "dustagg/study/logistic.hpp"
#include "dustagg/study/logistic_random_effect.hpp"
#include "dustagg/study/thresholds.hpp"

namespace dustagg {

namespace {
nlohmann::json finite_or_null(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }
std::string fmt_phi(double phi) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", phi);
  return buf;
}
nlohmann::json interval_json(const study::Interval& i, double scale) {
  return {{"lo", finite_or_null(i.lo * scale)}, {"median", finite_or_null(i.median * scale)},
          {"hi", finite_or_null(i.hi * scale)}, {"n_valid", i.n_valid}};
}

// The logistic m_v1 of one filling factor, its intervals, the cell variance and the cost.
nlohmann::json logistic_block(const StudySpec& spec, double phi, const std::vector<CollisionRecord>& records,
                              const StudyCosts& costs, std::size_t runs_in_study) {
  std::vector<study::ClusteredOutcome> d;
  double steps = 0;
  std::set<int> cells;
  std::set<std::tuple<int, int, double>> spheres;
  for (const auto& r : records) {
    if (r.phi != phi) continue;
    steps += r.particle_steps;
    if (!(r.v_m_s < spec.fit_v_max_m_s)) continue;
    d.push_back({std::log(r.mass_g) - study::kBounceSlope * std::log(r.v_m_s), r.f_gro < spec.threshold, r.sample});
    cells.insert(r.sample);
    spheres.insert({r.sample, r.cut, r.radius_r1});
  }
  std::vector<study::Outcome> plain;
  for (const auto& o : d) plain.push_back({o.x, o.bounce});
  const study::LogisticFit f = study::fit_logistic(plain);
  nlohmann::json j = {{"phi", phi}, {"runs", f.n}, {"bounces", f.n_bounce}, {"cells", cells.size()},
                      {"spheres", spheres.size()}, {"collision_particle_steps", steps}};
  if (f.all_stick) j["m_v1_lower_bound_g"] = finite_or_null(std::exp(f.x_max));
  if (f.all_bounce) j["m_v1_upper_bound_g"] = finite_or_null(std::exp(f.x_min));
  if (!f.ok) return j;
  const double half = std::max(f.mu_hi - f.mu, f.mu - f.mu_lo);
  j["m_v1_g"] = std::exp(f.mu);
  j["profile_lo_g"] = finite_or_null(std::exp(f.mu_lo));
  j["profile_hi_g"] = finite_or_null(std::exp(f.mu_hi));
  j["factor_1sigma"] = finite_or_null(std::exp(half));
  j["w_ln_m"] = f.w;
  j["separable"] = f.separable;
  // Variance x cost: the same for two designs that buy precision equally well; lower is better.
  j["variance_x_particle_steps"] = finite_or_null(half * half * steps);
  // The bootstrap over cells: a drawn cell brings every run made on it (all its cuts, radii and
  // velocities), since runs of one cell share its structure; the profile interval treats every
  // run as independent.
  if (spec.bootstrap > 0 && cells.size() >= 2) {
    const std::vector<int> ids(cells.begin(), cells.end());
    std::map<int, std::vector<study::Outcome>> of;
    for (const auto& o : d) of[o.cluster].push_back({o.x, o.bounce});
    Rng rng(spec.seed);
    std::vector<double> m;
    for (int rep = 0; rep < spec.bootstrap; ++rep) {
      std::vector<study::Outcome> draw;
      for (std::size_t i = 0; i < ids.size(); ++i) {
        const auto& runs = of[ids[static_cast<std::size_t>(rng.below(ids.size()))]];
        draw.insert(draw.end(), runs.begin(), runs.end());
      }
      const study::LogisticFit b = study::fit_logistic_point(draw);
      if (b.ok) m.push_back(std::exp(b.mu));
    }
    j["cell_bootstrap_g"] = {{"lo", finite_or_null(study::percentile(m, 16))}, {"median", finite_or_null(study::percentile(m, 50))},
                             {"hi", finite_or_null(study::percentile(m, 84))}, {"n_valid", m.size()}, {"replicates", spec.bootstrap}};
  }
  const study::RandomCellFit re = study::fit_logistic_random_cell(d);
  if (re.ok) {
    nlohmann::json v = {{"estimator", "logistic with a normal random shift per cell (latent scale), maximum marginal likelihood, "
                                      "profile interval of tau (drop 0.5)"},
                        {"tau", re.tau}, {"tau_lo", finite_or_null(re.tau_lo)}, {"tau_hi", finite_or_null(re.tau_hi)},
                        {"rho", re.rho}, {"rho_lo", finite_or_null(re.rho_lo)}, {"rho_hi", finite_or_null(re.rho_hi)},
                        {"cell_sd_ln_m", re.cell_sd_ln_m}, {"run_sd_ln_m", re.run_sd_ln_m},
                        {"likelihood_ratio", 2 * (re.loglik - re.loglik_tau0)},
                        {"runs_per_cell_now", static_cast<double>(re.runs) / re.cells}};
    const double run_cost = (steps + costs.spheres_particle_steps * static_cast<double>(d.size()) /
                                         std::max<std::size_t>(1, runs_in_study)) / std::max<std::size_t>(1, d.size());
    if (costs.compression_per_cell > 0 && run_cost > 0) {
      const double m_opt = study::optimal_runs_per_cell(re.rho, costs.compression_per_cell, run_cost);
      const double m_hi = study::optimal_runs_per_cell(re.rho_hi, costs.compression_per_cell, run_cost);
      v["cost_per_cell"] = costs.compression_per_cell;
      v["cost_per_run"] = run_cost;
      v["runs_per_cell_optimal"] = finite_or_null(m_opt);
      v["runs_per_cell_optimal_at_rho_hi"] = finite_or_null(m_hi);
      // Cuts scale the runs per cell: the cuts that bring the runs per cell to the optimum at the
      // upper 1-sigma rho (the cautious reading), between 1 and 16.
      const double now = static_cast<double>(re.runs) / re.cells;
      const double m_use = std::isfinite(m_hi) ? m_hi : (std::isfinite(m_opt) ? m_opt : 16 * now);
      v["cuts_per_cell_suggested"] =
          std::clamp(static_cast<int>(std::lround(spec.cuts_per_cell * m_use / now)), 1, 16);
    }
    j["cell_variance"] = v;
  }
  return j;
}

}  // namespace

std::string precision_table(const nlohmann::json& results) {
  std::string out;
  if (!results.contains("precision_per_cost")) return out;
  const auto& p = results["precision_per_cost"];
  auto g = [](const nlohmann::json& x) { return x.is_number() ? fmt::format("{:.3e}", x.get<double>()) : std::string("open"); };
  for (const auto& r : p["per_phi"]) {
    std::string m = "no fit";
    if (r.contains("m_v1_g"))
      m = fmt::format("{} g [{}, {}] (x/{:.2f} at 1 sigma{})", g(r["m_v1_g"]), g(r["profile_lo_g"]), g(r["profile_hi_g"]),
                      r["factor_1sigma"].is_number() ? r["factor_1sigma"].get<double>() : NAN,
                      r.value("separable", false) ? ", separable" : "");
    else if (r.contains("m_v1_lower_bound_g")) m = "> " + g(r["m_v1_lower_bound_g"]) + " g (every run stuck)";
    else if (r.contains("m_v1_upper_bound_g")) m = "< " + g(r["m_v1_upper_bound_g"]) + " g (every run bounced)";
    out += fmt::format("  phi {}: logistic m_v1 = {}; {} runs on {} cells, {:.3e} particle-steps of collisions\n",
                       r["phi"].get<double>(), m, r["runs"].get<int>(), r["cells"].get<std::size_t>(),
                       r["collision_particle_steps"].get<double>());
    if (r.contains("cell_bootstrap_g"))
      out += fmt::format("    bootstrap over cells (16-84%): [{}, {}] g\n", g(r["cell_bootstrap_g"]["lo"]), g(r["cell_bootstrap_g"]["hi"]));
    if (r.contains("cell_variance")) {
      const auto& v = r["cell_variance"];
      out += fmt::format("    between cells: tau = {:.2f} [{}, {}], rho = {:.2f}; cell threshold sd {:.2f} in ln m, run sd {:.2f}",
                         v["tau"].get<double>(), v["tau_lo"].is_number() ? fmt::format("{:.2f}", v["tau_lo"].get<double>()) : "?",
                         v["tau_hi"].is_number() ? fmt::format("{:.2f}", v["tau_hi"].get<double>()) : "open",
                         v["rho"].get<double>(), v["cell_sd_ln_m"].get<double>(), v["run_sd_ln_m"].get<double>());
      if (v.contains("cuts_per_cell_suggested"))
        out += fmt::format("; suggested cuts_per_cell = {}", v["cuts_per_cell_suggested"].get<int>());
      out += "\n";
    }
  }
  out += fmt::format("  particle-steps: collisions {:.3e}, sphere relaxations {:.3e} ({} spheres), compressions {:.3e}\n",
                     p["collision_particle_steps"].get<double>(), p["sphere_particle_steps"].get<double>(),
                     p["spheres"].get<std::size_t>(), p["compression_particle_steps"].get<double>());
  return out;
}

nlohmann::json analyse_study(const StudySpec& spec, const std::vector<CollisionRecord>& records, const StudyCosts& costs) {
  // Group samples per (phi, R, v); the mass of a grid point is m_1 <N_agg> over its samples.
  // Within a grid point the runs in (cell, cut) order, so that a cell's cuts are consecutive (the
  // bootstrap draws them together).
  std::vector<const CollisionRecord*> sorted;
  for (const auto& r : records) sorted.push_back(&r);
  std::stable_sort(sorted.begin(), sorted.end(), [](const CollisionRecord* a, const CollisionRecord* b) {
    return std::tie(a->sample, a->cut) < std::tie(b->sample, b->cut);
  });
  std::map<std::tuple<double, double, double>, std::vector<const CollisionRecord*>> groups;
  for (const auto* r : sorted) groups[{r->phi, r->radius_r1, r->v_m_s}].push_back(r);
  std::vector<study::CellSamples> cells;
  nlohmann::json means = nlohmann::json::array();
  for (const auto& [key, rs] : groups) {
    study::CellSamples c;
    c.phi = std::get<0>(key);
    c.v_m_s = std::get<2>(key);
    double m = 0, f = 0;
    for (const auto* r : rs) { m += r->mass_g; f += r->f_gro; c.f_gro.push_back(r->f_gro); }
    c.mass_kg = m / rs.size() * 1e-3;
    cells.push_back(c);
    means.push_back({{"phi", c.phi}, {"radius_r1", std::get<1>(key)}, {"v_m_per_s", c.v_m_s}, {"mass_g", c.mass_kg * 1e3},
                     {"f_gro_mean", f / rs.size()}, {"samples", rs.size()}});
  }
  study::AnalysisOptions opt;
  opt.v_max_m_s = spec.fit_v_max_m_s;
  opt.f_threshold = spec.threshold;
  opt.pressure_scale_Pa = study::pressure_scale_Pa(spec.material);
  const study::StudyAnalysis an = study::analyse_thresholds(cells, opt);
  nlohmann::json per_phi = nlohmann::json::array();
  for (const auto& pa : an.per_phi) {
    nlohmann::json th = nlohmann::json::array();
    for (const auto& t : pa.thresholds)
      th.push_back({{"v_m_per_s", t.v_m_s}, {"m_crit_g", finite_or_null(t.threshold.m_crit_kg * 1e3)},
                    {"above_grid", t.threshold.above_grid}, {"below_grid", t.threshold.below_grid},
                    {"m_min_g", finite_or_null(t.threshold.m_min_kg * 1e3)}, {"m_max_g", finite_or_null(t.threshold.m_max_kg * 1e3)}});
    per_phi.push_back({{"phi", pa.phi},
                       {"P_comp_Pa", study::P_comp_Pa(pa.phi, opt.pressure_scale_Pa)},
                       {"thresholds", th},
                       {"fit", {{"slope", pa.fit.slope}, {"m_v1_g", finite_or_null(pa.fit.m_v1_kg * 1e3)},
                                {"sigma_log_dex", finite_or_null(pa.fit.sigma_log_dex)},
                                {"sigma_m_g", finite_or_null(pa.fit.sigma_m_kg * 1e3)}, {"n_used", pa.fit.n_used},
                                {"m_v1_lower_g", finite_or_null(pa.fit.m_v1_lower_kg * 1e3)},
                                {"m_v1_upper_g", finite_or_null(pa.fit.m_v1_upper_kg * 1e3)}}}});
  }
  nlohmann::json out = {{"threshold_f", spec.threshold},
                        {"fit_v_max_m_per_s", spec.fit_v_max_m_s},
                        {"mean_growth_efficiency", means},
                        {"per_phi", per_phi},
                        {"m_v1_vs_phi", {{"k", finite_or_null(an.phi_law.k)}, {"k_err", finite_or_null(an.phi_law.k_err)},
                                         {"c_log10_g", finite_or_null(an.phi_law.c_log10_kg + 3)}, {"n", an.phi_law.n}}},
                        {"m_v1_vs_P_comp", {{"A_g", finite_or_null(an.pcomp_law.A_kg() * 1e3)},
                                            {"k_prime", finite_or_null(an.pcomp_law.k_prime)},
                                            {"k_prime_err", finite_or_null(an.pcomp_law.k_prime_err)}, {"n", an.pcomp_law.n},
                                            {"P_comp_implied_by_Kothe_1e-7_g_Pa",
                                             an.pcomp_law.ok() ? finite_or_null(an.pcomp_law.P_comp_implied_Pa(1e-10)) : nullptr}}}};
  nlohmann::json m_v1 = nlohmann::json::object();
  for (const auto& pa : an.per_phi)
    if (pa.fit.ok()) m_v1[fmt_phi(pa.phi)] = pa.fit.m_v1_kg * 1e3;
  out["m_v1_g"] = m_v1;
  // Where no threshold lies inside the grid, the bounds that the grid's outcomes still put on m_v1.
  nlohmann::json lower = nlohmann::json::object(), upper = nlohmann::json::object();
  for (const auto& pa : an.per_phi) {
    if (pa.fit.ok()) continue;
    if (std::isfinite(pa.fit.m_v1_lower_kg)) lower[fmt_phi(pa.phi)] = pa.fit.m_v1_lower_kg * 1e3;
    if (std::isfinite(pa.fit.m_v1_upper_kg)) upper[fmt_phi(pa.phi)] = pa.fit.m_v1_upper_kg * 1e3;
  }
  out["m_v1_lower_g"] = lower;
  out["m_v1_upper_g"] = upper;
  if (spec.bootstrap > 0 && !cells.empty()) {
    study::BootstrapOptions bo;
    bo.replicates = spec.bootstrap;
    bo.seed = spec.seed;
    // Joint draws of sample ids need every cell complete; a study still running (or one whose
    // runs failed) has cells with fewer samples, resampled each on its own.
    for (const auto& c : cells) bo.joint_samples = bo.joint_samples && c.f_gro.size() == cells.front().f_gro.size();
    // Cuts of one cell are drawn together: the cell is the unit that is independent.
    const std::size_t cuts = static_cast<std::size_t>(spec.cuts_per_cell);
    if (bo.joint_samples && cells.front().f_gro.size() % cuts == 0) bo.cluster = cuts;
    else bo.joint_samples = false;
    const study::BootstrapResult br = study::bootstrap_thresholds(cells, bo, opt);
    nlohmann::json per = nlohmann::json::array();
    for (std::size_t i = 0; i < br.phi.size(); ++i) per.push_back({{"phi", br.phi[i]}, {"m_v1_g", interval_json(br.m_v1_kg[i], 1e3)}});
    out["bootstrap"] = {{"replicates", br.replicates}, {"resampling", bo.joint_samples ? (bo.cluster > 1 ? "joint cell ids (each with its cuts)" : "joint sample ids") : "each cell"},
                        {"m_v1", per}, {"k", interval_json(br.k, 1)},
                        {"A_g", interval_json(br.A_kg, 1e3)}, {"k_prime", interval_json(br.k_prime, 1)}};
  }
  nlohmann::json per = nlohmann::json::array();
  double steps = 0;
  std::set<double> phis;
  for (const auto& r : records) { steps += r.particle_steps; phis.insert(r.phi); }
  for (double phi : phis) per.push_back(logistic_block(spec, phi, records, costs, records.size()));
  out["precision_per_cost"] = {{"estimator", "joint logistic fit of single outcomes below fit_v_max (docs/sensitivity.md), "
                                             "68.3% profile interval; bootstrap 16-84% over cells"},
                               {"per_phi", per},
                               {"collision_particle_steps", steps},
                               {"sphere_particle_steps", costs.spheres_particle_steps},
                               {"spheres", costs.spheres},
                               {"compression_particle_steps", costs.compression_per_cell * spec.samples}};
  return out;
}

}  // namespace dustagg
