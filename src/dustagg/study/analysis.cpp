#include "dustagg/study/analysis.hpp"

#include <cmath>
#include <cstdio>
#include <string>
#include <map>
#include <tuple>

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
}  // namespace

nlohmann::json analyse_study(const StudySpec& spec, const std::vector<CollisionRecord>& records) {
  // Group samples per (phi, R, v); the mass of a grid point is m_1 <N_agg> over its samples.
  std::map<std::tuple<double, double, double>, std::vector<const CollisionRecord*>> groups;
  for (const auto& r : records) groups[{r.phi, r.radius_r1, r.v_m_s}].push_back(&r);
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
    const study::BootstrapResult br = study::bootstrap_thresholds(cells, bo, opt);
    nlohmann::json per = nlohmann::json::array();
    for (std::size_t i = 0; i < br.phi.size(); ++i) per.push_back({{"phi", br.phi[i]}, {"m_v1_g", interval_json(br.m_v1_kg[i], 1e3)}});
    out["bootstrap"] = {{"replicates", br.replicates}, {"resampling", bo.joint_samples ? "joint sample ids" : "each cell"},
                        {"m_v1", per}, {"k", interval_json(br.k, 1)},
                        {"A_g", interval_json(br.A_kg, 1e3)}, {"k_prime", interval_json(br.k_prime, 1)}};
  }
  return out;
}

}  // namespace dustagg
