#include "dustagg/study/thresholds.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>

#include "dustagg/prepare/compress.hpp"
#include "dustagg/engine/random.hpp"

namespace dustagg::study {

// ---- 8.2 ---------------------------------------------------------------------------------

ThresholdResult critical_mass(const std::vector<GridPoint>& points, double f_threshold) {
  if (points.empty()) throw std::invalid_argument("critical_mass: empty radius grid");
  for (std::size_t j = 0; j < points.size(); ++j) {
    if (!(points[j].mass_kg > 0) || !std::isfinite(points[j].mass_kg))
      throw std::invalid_argument("critical_mass: mass must be positive and finite");
    if (!std::isfinite(points[j].f_mean)) throw std::invalid_argument("critical_mass: f_mean is not finite");
    if (j > 0 && !(points[j].mass_kg > points[j - 1].mass_kg))
      throw std::invalid_argument("critical_mass: masses must be strictly increasing");
  }
  ThresholdResult r;
  r.m_min_kg = points.front().mass_kg;
  r.m_max_kg = points.back().mass_kg;
  // 8.2 step 4: bouncing already at the smallest mass means the threshold lies below the grid,
  // whatever happens further up.
  if (points.front().f_mean < f_threshold) {
    r.below_grid = true;
    return r;
  }
  for (std::size_t j = 0; j + 1 < points.size(); ++j) {
    const double fj = points[j].f_mean, fk = points[j + 1].f_mean;
    if (fj >= f_threshold && f_threshold > fk) {
      // 8.2 step 3: linear in log10 m between the bracketing radii.
      const double lj = std::log10(points[j].mass_kg), lk = std::log10(points[j + 1].mass_kg);
      r.m_crit_kg = std::pow(10.0, lj + (fj - f_threshold) / (fj - fk) * (lk - lj));
      return r;
    }
  }
  r.above_grid = true;  // sticking at every mass of the grid
  return r;
}

// ---- 8.3 ---------------------------------------------------------------------------------

SlopeFit fit_fixed_slope(const std::vector<VelocityThreshold>& thresholds, double slope, double v_max_m_s) {
  SlopeFit fit;
  fit.slope = slope;
  std::vector<std::pair<double, double>> used;  // (log10 v, log10 m_crit)
  for (const VelocityThreshold& t : thresholds) {
    if (!(t.v_m_s > 0) || !(t.v_m_s < v_max_m_s)) continue;
    const double scale = std::pow(t.v_m_s, -slope);  // m_v1 = m_bounce(v) v^-slope
    if (t.threshold.above_grid && std::isfinite(t.threshold.m_max_kg)) {
      const double lo = t.threshold.m_max_kg * scale;
      if (!(fit.m_v1_lower_kg >= lo)) fit.m_v1_lower_kg = lo;  // NaN-safe max
    }
    if (t.threshold.below_grid && std::isfinite(t.threshold.m_min_kg)) {
      const double hi = t.threshold.m_min_kg * scale;
      if (!(fit.m_v1_upper_kg <= hi)) fit.m_v1_upper_kg = hi;  // NaN-safe min
    }
    if (!t.threshold.defined()) continue;
    used.emplace_back(std::log10(t.v_m_s), std::log10(t.threshold.m_crit_kg));
  }
  fit.n_used = static_cast<int>(used.size());
  if (used.empty()) return fit;
  // Fixed slope: the least-squares intercept is the mean offset (8.3).
  double b = 0;
  for (const auto& [lv, lm] : used) b += lm - slope * lv;
  b /= static_cast<double>(used.size());
  fit.b_log10_kg = b;
  fit.m_v1_kg = std::pow(10.0, b);
  double ss = 0;
  for (const auto& [lv, lm] : used) {
    const double r = lm - (b + slope * lv);
    fit.residuals.push_back({std::pow(10.0, lv), r});
    ss += r * r;
  }
  if (used.size() >= 2) {
    fit.sigma_log_dex = std::sqrt(ss / static_cast<double>(used.size() - 1));  // A13: n - 1
    fit.sigma_m_kg = fit.m_v1_kg * (std::pow(10.0, fit.sigma_log_dex) - 1.0);
  }
  return fit;
}

double v_bounce_m_s(double m, double m_v1, double slope) {
  // Inverse of log10 m = log10 m_v1 + slope log10 v (8.3, 9.1).
  return std::pow(m / m_v1, 1.0 / slope);
}

// ---- 8.4 ---------------------------------------------------------------------------------

LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size()) throw std::invalid_argument("fit_line: x and y differ in length");
  LineFit f;
  const std::size_t n = x.size();
  if (n < 2) return f;
  double xm = 0, ym = 0;
  for (std::size_t i = 0; i < n; ++i) { xm += x[i]; ym += y[i]; }
  xm /= static_cast<double>(n);
  ym /= static_cast<double>(n);
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < n; ++i) { sxx += (x[i] - xm) * (x[i] - xm); sxy += (x[i] - xm) * (y[i] - ym); }
  if (!(sxx > 0)) return f;  // all x equal: no slope
  f.n = static_cast<int>(n);
  f.slope = sxy / sxx;
  f.intercept = ym - f.slope * xm;
  if (n > 2) {
    double ssr = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double r = y[i] - (f.intercept + f.slope * x[i]);
      ssr += r * r;
    }
    const double s2 = ssr / static_cast<double>(n - 2);
    f.slope_err = std::sqrt(s2 / sxx);
    f.intercept_err = std::sqrt(s2 * (1.0 / static_cast<double>(n) + xm * xm / sxx));
  }
  return f;
}

double phi_max() { return std::numbers::sqrt2 * std::numbers::pi / 6.0; }

double pressure_scale_Pa(const Material& m) {
  const MaterialConstants c = derive_constants(m);
  return c.E_roll_J / (m.r1_m * m.r1_m * m.r1_m);  // A25: E_roll with r1, over r1^3
}

double P_comp_Pa(double phi, double pressure_scale) {
  if (!(phi > 0 && phi < phi_max())) throw std::invalid_argument("P_comp_Pa: phi must lie in (0, phi_max)");
  // The formula lives with the compression that measures against it (prepare/compress.hpp); with
  // r1 = 1 its E_roll / r1^3 is the pressure scale itself.
  return compressive_strength(phi, pressure_scale, 1.0);
}

double PhiPowerLaw::m_v1_kg(double phi) const { return std::pow(10.0, c_log10_kg + k * std::log10(phi)); }

PhiPowerLaw fit_m_v1_phi(const std::vector<PhiPoint>& points) {
  std::vector<double> x, y;
  for (const PhiPoint& p : points) { x.push_back(std::log10(p.phi)); y.push_back(std::log10(p.m_v1_kg)); }
  const LineFit f = fit_line(x, y);
  PhiPowerLaw law;
  if (!f.ok()) return law;
  law.c_log10_kg = f.intercept;
  law.c_err = f.intercept_err;
  law.k = f.slope;
  law.k_err = f.slope_err;
  law.n = f.n;
  return law;
}

double PcompPowerLaw::A_kg() const { return std::pow(10.0, log10_A_kg); }

double PcompPowerLaw::m_v1_kg(double P) const {
  return std::pow(10.0, log10_A_kg + k_prime * std::log10(P / kPcompReference_Pa));
}

double PcompPowerLaw::P_comp_implied_Pa(double m_v1) const {
  return kPcompReference_Pa * std::pow(10.0, (std::log10(m_v1) - log10_A_kg) / k_prime);
}

PcompPowerLaw fit_m_v1_pcomp(const std::vector<PhiPoint>& points, double pressure_scale) {
  std::vector<double> x, y;
  for (const PhiPoint& p : points) {
    x.push_back(std::log10(P_comp_Pa(p.phi, pressure_scale) / kPcompReference_Pa));
    y.push_back(std::log10(p.m_v1_kg));
  }
  const LineFit f = fit_line(x, y);
  PcompPowerLaw law;
  if (!f.ok()) return law;
  law.log10_A_kg = f.intercept;
  law.log10_A_err = f.intercept_err;
  law.k_prime = f.slope;
  law.k_prime_err = f.slope_err;
  law.n = f.n;
  return law;
}

// ---- Whole analysis ------------------------------------------------------------------------

namespace {

// Cells grouped once into phi -> velocity column -> radii (cell indices sorted by mass), so that
// bootstrap replicates only recompute means.
struct Column {
  double v_m_s;
  std::vector<std::size_t> cells;  // ascending mass
};
struct PhiGroup {
  double phi;
  std::vector<Column> columns;  // ascending v
};

std::vector<PhiGroup> group_cells(const std::vector<CellSamples>& cells) {
  std::map<double, std::map<double, std::vector<std::size_t>>> by;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const CellSamples& c = cells[i];
    if (c.f_gro.empty()) throw std::invalid_argument("analyse_thresholds: a cell has no samples");
    if (!(c.phi > 0) || !(c.v_m_s > 0)) throw std::invalid_argument("analyse_thresholds: phi and v must be positive");
    by[c.phi][c.v_m_s].push_back(i);
  }
  std::vector<PhiGroup> groups;
  for (auto& [phi, cols] : by) {
    PhiGroup g{phi, {}};
    for (auto& [v, idx] : cols) {
      std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return cells[a].mass_kg < cells[b].mass_kg; });
      g.columns.push_back({v, idx});
    }
    groups.push_back(std::move(g));
  }
  return groups;
}

StudyAnalysis analyse_grouped(const std::vector<PhiGroup>& groups, const std::vector<CellSamples>& cells,
                              const std::vector<double>& f_mean, const AnalysisOptions& opt) {
  StudyAnalysis out;
  std::vector<PhiPoint> fitted;
  for (const PhiGroup& g : groups) {
    PhiAnalysis pa{g.phi, {}, {}};
    for (const Column& col : g.columns) {
      std::vector<GridPoint> pts;
      for (std::size_t i : col.cells) pts.push_back({cells[i].mass_kg, f_mean[i]});
      pa.thresholds.push_back({col.v_m_s, critical_mass(pts, opt.f_threshold)});
    }
    pa.fit = fit_fixed_slope(pa.thresholds, opt.slope, opt.v_max_m_s);
    if (pa.fit.ok()) fitted.push_back({g.phi, pa.fit.m_v1_kg});
    out.per_phi.push_back(std::move(pa));
  }
  out.phi_law = fit_m_v1_phi(fitted);
  out.pcomp_law = fit_m_v1_pcomp(fitted, opt.pressure_scale_Pa);
  return out;
}

double mean(const std::vector<double>& f) {
  double s = 0;
  for (double x : f) s += x;
  return s / static_cast<double>(f.size());
}

}  // namespace

StudyAnalysis analyse_thresholds(const std::vector<CellSamples>& cells, const AnalysisOptions& opt) {
  const std::vector<PhiGroup> groups = group_cells(cells);
  std::vector<double> f_mean;
  for (const CellSamples& c : cells) f_mean.push_back(mean(c.f_gro));  // 8.1 step 4
  return analyse_grouped(groups, cells, f_mean, opt);
}

// ---- Bootstrap ---------------------------------------------------------------------------

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return kNaN;
  std::sort(values.begin(), values.end());
  const double h = (static_cast<double>(values.size()) - 1.0) * std::clamp(p, 0.0, 100.0) / 100.0;
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= values.size()) return values.back();
  return values[lo] + (h - static_cast<double>(lo)) * (values[lo + 1] - values[lo]);
}

namespace {

Interval make_interval(const std::vector<double>& v, const BootstrapOptions& b) {
  Interval iv;
  iv.n_valid = static_cast<int>(v.size());
  iv.lo = percentile(v, b.lo_percentile);
  iv.median = percentile(v, 50.0);
  iv.hi = percentile(v, b.hi_percentile);
  return iv;
}

double resampled_mean(const std::vector<double>& f, const std::vector<std::size_t>& draw) {
  double s = 0;
  for (std::size_t k : draw) s += f[k];
  return s / static_cast<double>(draw.size());
}

std::vector<std::size_t> draw_ids(Rng& rng, std::size_t n) {
  std::vector<std::size_t> d(n);
  for (std::size_t& k : d) k = static_cast<std::size_t>(rng.below(n));
  return d;
}

}  // namespace

BootstrapResult bootstrap_thresholds(const std::vector<CellSamples>& cells, const BootstrapOptions& bopt,
                                     const AnalysisOptions& opt) {
  if (bopt.replicates < 1) throw std::invalid_argument("bootstrap_thresholds: replicates must be >= 1");
  const std::vector<PhiGroup> groups = group_cells(cells);
  const std::size_t K = cells.empty() ? 0 : cells.front().f_gro.size();
  if (bopt.joint_samples)
    for (const CellSamples& c : cells)
      if (c.f_gro.size() != K)
        throw std::invalid_argument("bootstrap_thresholds: joint resampling needs the same number of samples in every cell (" +
                                    std::to_string(c.f_gro.size()) + " vs " + std::to_string(K) + ")");
  if (bopt.cluster < 1 || (bopt.joint_samples && K % bopt.cluster != 0))
    throw std::invalid_argument("bootstrap_thresholds: the samples of a cell are not whole clusters");
  BootstrapResult res;
  res.replicates = bopt.replicates;
  for (const PhiGroup& g : groups) res.phi.push_back(g.phi);
  std::vector<std::vector<double>> m_v1(groups.size());
  std::vector<double> k, A, kp;
  Rng rng(bopt.seed);
  std::vector<double> f_mean(cells.size());
  for (int rep = 0; rep < bopt.replicates; ++rep) {
    if (bopt.joint_samples) {
      std::vector<std::size_t> draw;
      for (std::size_t u : draw_ids(rng, K / bopt.cluster))
        for (std::size_t c = 0; c < bopt.cluster; ++c) draw.push_back(u * bopt.cluster + c);
      for (std::size_t i = 0; i < cells.size(); ++i) f_mean[i] = resampled_mean(cells[i].f_gro, draw);
    } else {
      for (std::size_t i = 0; i < cells.size(); ++i)
        f_mean[i] = resampled_mean(cells[i].f_gro, draw_ids(rng, cells[i].f_gro.size()));
    }
    const StudyAnalysis a = analyse_grouped(groups, cells, f_mean, opt);
    for (std::size_t p = 0; p < a.per_phi.size(); ++p)
      if (a.per_phi[p].fit.ok()) m_v1[p].push_back(a.per_phi[p].fit.m_v1_kg);
    if (a.phi_law.ok()) k.push_back(a.phi_law.k);
    if (a.pcomp_law.ok()) { A.push_back(a.pcomp_law.A_kg()); kp.push_back(a.pcomp_law.k_prime); }
  }
  for (const auto& v : m_v1) res.m_v1_kg.push_back(make_interval(v, bopt));
  res.k = make_interval(k, bopt);
  res.A_kg = make_interval(A, bopt);
  res.k_prime = make_interval(kp, bopt);
  return res;
}

}  // namespace dustagg::study
