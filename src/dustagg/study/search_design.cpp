#include "dustagg/study/search_design.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <map>
#include <set>
#include <tuple>

namespace dustagg::study {

namespace {

double sigmoid(double t) { return t >= 0 ? 1.0 / (1.0 + std::exp(-t)) : std::exp(t) / (1.0 + std::exp(t)); }
double softplus(double t) { return t > 0 ? t + std::log1p(std::exp(-t)) : std::log1p(std::exp(t)); }

// The design's belief before any outcome: mu somewhere in the candidates' range (a normal prior
// of the range's width about its middle), w near a quarter of the range (a log-normal prior of
// sd 1, i.e. a factor e). Weak: a few outcomes outweigh it; it keeps the fit finite where the
// outcomes alone have none (all stick, all bounce, separable, no trend).
struct Prior {
  double mu0, mu_sd, lnw0, lnw_sd = 1.0;
};

struct DesignFit {
  double mu, b;
};

double log_posterior(const std::vector<Outcome>& d, const Prior& p, double mu, double lnw) {
  const double b = std::exp(-lnw);
  double L = 0;
  for (const Outcome& o : d) {
    const double z = b * (o.x - mu);
    L -= o.bounce ? softplus(-z) : softplus(z);
  }
  const double a = (mu - p.mu0) / p.mu_sd, c = (lnw - p.lnw0) / p.lnw_sd;
  return L - 0.5 * (a * a + c * c);
}

// For fixed w the log-posterior is concave in mu: the root of its derivative, by bisection.
double best_mu(const std::vector<Outcome>& d, const Prior& p, double b) {
  auto slope = [&](double mu) {
    double h = 0;
    for (const Outcome& o : d) h += (o.bounce ? 1.0 : 0.0) - sigmoid(b * (o.x - mu));
    return -b * h - (mu - p.mu0) / (p.mu_sd * p.mu_sd);
  };
  double lo = p.mu0 - 20 * p.mu_sd - 60 / b, hi = p.mu0 + 20 * p.mu_sd + 60 / b;
  for (const Outcome& o : d) { lo = std::min(lo, o.x - 60 / b); hi = std::max(hi, o.x + 60 / b); }
  for (int it = 0; it < 200 && hi - lo > 1e-12 * (1 + std::abs(hi)); ++it) {
    const double mid = 0.5 * (lo + hi);
    (slope(mid) > 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// The maximum of the posterior with w >= w_floor: a scan of ln w, then golden-section refinement
// about the best node (the profile in ln w is smooth and in practice unimodal).
DesignFit design_fit(const std::vector<Outcome>& d, const Prior& p, double w_floor) {
  const double lo = std::log(w_floor), hi = std::max(lo + 1e-9, p.lnw0 + 4 * p.lnw_sd);
  auto profile = [&](double lnw) { return log_posterior(d, p, best_mu(d, p, std::exp(-lnw)), lnw); };
  const int n = 48;
  int best = 0;
  double best_val = -INFINITY;
  for (int i = 0; i <= n; ++i) {
    const double v = profile(lo + (hi - lo) * i / n);
    if (v > best_val) { best_val = v; best = i; }
  }
  double a = lo + (hi - lo) * std::max(0, best - 1) / n, c = lo + (hi - lo) * std::min(n, best + 1) / n;
  const double g = 0.5 * (std::sqrt(5.0) - 1);
  double x1 = c - g * (c - a), x2 = a + g * (c - a), f1 = profile(x1), f2 = profile(x2);
  for (int it = 0; it < 60; ++it) {
    if (f1 < f2) { a = x1; x1 = x2; f1 = f2; x2 = a + g * (c - a); f2 = profile(x2); }
    else { c = x2; x2 = x1; f2 = f1; x1 = c - g * (c - a); f1 = profile(x1); }
  }
  const double lnw = 0.5 * (a + c), b = std::exp(-lnw);
  return {best_mu(d, p, b), b};
}

// Fisher information of (mu, b), as [mm, mb, bb].
struct Info {
  double mm = 0, mb = 0, bb = 0;
  void add(const DesignFit& f, double x) {
    const double p = sigmoid(f.b * (x - f.mu)), q = p * (1 - p), u = x - f.mu;
    mm += q * f.b * f.b;
    mb -= q * f.b * u;
    bb += q * u * u;
  }
  double var_mu() const {
    const double det = mm * bb - mb * mb;
    return det > 0 ? bb / det : INFINITY;
  }
};

using SphereKey = std::tuple<double, int, int>;

}  // namespace

bool reaches_precision(const LogisticFit& f, double precision) {
  if (!f.ok || f.separable || !std::isfinite(f.mu_lo) || !std::isfinite(f.mu_hi)) return false;
  const double half = std::max(f.mu_hi - f.mu, f.mu - f.mu_lo);
  return half <= std::log(precision);
}

std::vector<double> design_radii(const std::vector<double>& ladder_in, double step) {
  std::vector<double> ladder = ladder_in;
  std::sort(ladder.begin(), ladder.end());
  ladder.erase(std::unique(ladder.begin(), ladder.end()), ladder.end());
  std::vector<double> out;
  for (std::size_t i = 0; i < ladder.size(); ++i) {
    out.push_back(ladder[i]);
    if (i + 1 == ladder.size()) break;
    const double ratio = ladder[i + 1] / ladder[i];
    const int parts = static_cast<int>(std::ceil(std::log(ratio) / std::log1p(step) - 1e-9));
    for (int k = 1; k < parts; ++k) {
      const double R = std::round(ladder[i] * std::pow(ratio, static_cast<double>(k) / parts) * 10) / 10;
      if (R > out.back() && R < ladder[i + 1]) out.push_back(R);
    }
  }
  return out;
}

DesignPlan plan_design(const DesignSpace& space, const DesignOptions& opt, const DesignResult& result) {
  std::vector<DesignPoint> candidates;
  double x_lo = INFINITY, x_hi = -INFINITY;
  for (double R : space.radii_r1)
    for (double v : space.velocities) {
      const double x = space.x_of(R, v);
      x_lo = std::min(x_lo, x);
      x_hi = std::max(x_hi, x);
      for (int k = 1; k <= space.cells; ++k)
        for (int c = 1; c <= space.cuts; ++c) candidates.push_back({R, v, k, c});
    }
  DesignPlan plan;
  if (candidates.empty()) { plan.settled = true; plan.why = "candidates"; return plan; }
  const double span = std::max(x_hi - x_lo, 4 * opt.w_floor);
  const Prior prior{0.5 * (x_lo + x_hi), span, std::log(std::max(opt.w_floor, span / 4))};

  // Outcomes of the batches 0..last (all finished where this is asked).
  std::vector<std::vector<std::optional<Outcome>>> outcome;
  auto outcomes_upto = [&](int last) {
    std::vector<Outcome> d;
    for (int j = 0; j <= last; ++j)
      for (const auto& o : outcome[static_cast<std::size_t>(j)]) d.push_back(*o);
    return d;
  };
  auto complete = [&](int j) {
    for (const auto& o : outcome[static_cast<std::size_t>(j)]) if (!o) return false;
    return true;
  };
  auto all_complete_upto = [&](int last) {
    for (int j = 0; j <= last; ++j) if (!complete(j)) return false;
    return true;
  };

  std::set<std::size_t> planned_idx;
  std::set<SphereKey> spheres;
  std::map<int, int> on_cell;
  std::map<std::pair<int, int>, int> on_cut;
  std::map<double, int> on_velocity;
  for (double v : space.velocities) on_velocity[v] = 0;
  int planned = 0;
  for (int j = 0;; ++j) {
    int used = j - 2;  // the last batch whose outcomes inform batch j
    if (used >= 0 && !all_complete_upto(used)) break;  // waiting for results
    if (used >= 0 && reaches_precision(fit_logistic(outcomes_upto(used), opt.logistic), opt.precision)) {
      // Already precise from 0..j-2: decide only once batch j-1 is in (nothing was planned here
      // before, so planning later keeps every earlier plan a prefix of this one).
      if (!complete(j - 1)) break;
      if (reaches_precision(fit_logistic(outcomes_upto(j - 1), opt.logistic), opt.precision)) {
        plan.settled = true;
        plan.why = "precision";
        break;
      }
      used = j - 1;
    }
    if (opt.budget > 0 && planned >= opt.budget) { plan.settled = true; plan.why = "budget"; break; }
    const DesignFit fit = design_fit(used >= 0 ? outcomes_upto(used) : std::vector<Outcome>{}, prior, opt.w_floor);
    Info info;
    info.mm = 1 / (prior.mu_sd * prior.mu_sd);
    info.bb = 1 / (prior.lnw_sd * prior.lnw_sd * fit.b * fit.b);  // the prior on ln w, carried to b
    for (std::size_t i : planned_idx) info.add(fit, space.x_of(candidates[i].radius_r1, candidates[i].v_m_s));
    std::vector<DesignPoint> batch;
    const int room = opt.budget > 0 ? std::min(opt.batch, opt.budget - planned) : opt.batch;
    for (int slot = 0; slot < room; ++slot) {
      const double v0 = info.var_mu();
      long best = -1;
      double best_score = -INFINITY;
      int fewest = INT32_MAX;
      for (const auto& [v, n] : on_velocity) fewest = std::min(fewest, n);
      // Only where every candidate of the least-run velocities is used up may another lead.
      bool fewest_left = false;
      for (std::size_t k = 0; k < candidates.size() && !fewest_left; ++k)
        fewest_left = !planned_idx.count(k) && on_velocity[candidates[k].v_m_s] == fewest;
      for (std::size_t i = 0; i < candidates.size(); ++i) {
        if (planned_idx.count(i)) continue;
        const DesignPoint& c = candidates[i];
        if (opt.balance_velocities && fewest_left && on_velocity[c.v_m_s] > fewest) continue;
        Info with = info;
        with.add(fit, space.x_of(c.radius_r1, c.v_m_s));
        const bool new_sphere = !spheres.count({c.radius_r1, c.cell, c.cut});
        const double cost = space.collision_cost(c.radius_r1, c.v_m_s) + (new_sphere ? space.sphere_cost(c.radius_r1) : 0.0);
        const double score = (v0 - with.var_mu()) / cost;
        bool better = score > best_score * (1 + 1e-9) + 1e-300;
        if (!better && best >= 0 && std::abs(score - best_score) <= 1e-9 * std::abs(best_score)) {
          // Equal value: spread over cells first, then over cuts, so that the cell bootstrap and
          // the between-cell variance have as many units as the runs allow.
          const DesignPoint& b = candidates[static_cast<std::size_t>(best)];
          better = std::make_pair(on_cell[c.cell], on_cut[{c.cell, c.cut}]) < std::make_pair(on_cell[b.cell], on_cut[{b.cell, b.cut}]);
        }
        if (better) { best = static_cast<long>(i); best_score = score; }
      }
      if (best < 0) break;
      const DesignPoint& c = candidates[static_cast<std::size_t>(best)];
      planned_idx.insert(static_cast<std::size_t>(best));
      info.add(fit, space.x_of(c.radius_r1, c.v_m_s));
      spheres.insert({c.radius_r1, c.cell, c.cut});
      ++on_cell[c.cell];
      ++on_cut[{c.cell, c.cut}];
      ++on_velocity[c.v_m_s];
      batch.push_back(c);
    }
    if (batch.empty()) { plan.settled = true; plan.why = "candidates"; break; }
    planned += static_cast<int>(batch.size());
    std::vector<std::optional<Outcome>> got;
    for (const DesignPoint& p : batch) got.push_back(result(p));
    outcome.push_back(std::move(got));
    plan.batches.push_back(std::move(batch));
  }
  std::vector<Outcome> all;
  for (const auto& b : outcome)
    for (const auto& o : b)
      if (o) { all.push_back(*o); ++plan.finished; }
  plan.fit = fit_logistic(all, opt.logistic);
  return plan;
}

}  // namespace dustagg::study
