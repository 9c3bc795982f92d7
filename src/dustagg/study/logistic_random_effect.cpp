#include "dustagg/study/logistic_random_effect.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

namespace dustagg::study {

namespace {

double log_sigmoid(double t) { return t >= 0 ? -std::log1p(std::exp(-t)) : t - std::log1p(std::exp(t)); }

struct Clustered {
  std::vector<std::vector<std::pair<double, bool>>> cells;
};

// Marginal log-likelihood: per cell, the likelihood of its runs averaged over the cell's shift.
double marginal_loglik(const Clustered& d, double mu, double lnw, double tau, const std::vector<double>& t,
                       const std::vector<double>& wt) {
  const double b = std::exp(-lnw);
  double L = 0;
  std::vector<double> terms(t.size());
  for (const auto& cell : d.cells) {
    double top = -INFINITY;
    for (std::size_t q = 0; q < t.size(); ++q) {
      const double u = std::sqrt(2.0) * tau * t[q];
      double s = std::log(wt[q] / std::sqrt(M_PI));
      for (const auto& [x, bounce] : cell) {
        const double z = b * (x - mu) + u;
        s += bounce ? log_sigmoid(z) : log_sigmoid(-z);
      }
      terms[q] = s;
      top = std::max(top, s);
    }
    double sum = 0;
    for (double s : terms) sum += std::exp(s - top);
    L += top + std::log(sum);
  }
  return L;
}

// Nelder-Mead on two parameters, from `start` with initial steps `step`; returns the best value.
template <class F>
double maximise2(F f, std::array<double, 2>& p, std::array<double, 2> step) {
  std::array<std::array<double, 2>, 3> s{p, p, p};
  s[1][0] += step[0];
  s[2][1] += step[1];
  std::array<double, 3> v{f(s[0]), f(s[1]), f(s[2])};
  for (int it = 0; it < 400; ++it) {
    std::array<int, 3> o{0, 1, 2};
    std::sort(o.begin(), o.end(), [&](int a, int b) { return v[a] > v[b]; });
    const auto best = s[o[0]], mid = s[o[1]], worst = s[o[2]];
    const double vb = v[o[0]], vm = v[o[1]], vw = v[o[2]];
    if (std::abs(vb - vw) < 1e-10 * (1 + std::abs(vb)) &&
        std::max(std::abs(best[0] - worst[0]), std::abs(best[1] - worst[1])) < 1e-7) break;
    const std::array<double, 2> c{0.5 * (best[0] + mid[0]), 0.5 * (best[1] + mid[1])};
    auto at = [&](double k) { return std::array<double, 2>{c[0] + k * (worst[0] - c[0]), c[1] + k * (worst[1] - c[1])}; };
    const auto r = at(-1);
    const double vr = f(r);
    std::array<std::array<double, 2>, 3> ns{best, mid, worst};
    std::array<double, 3> nv{vb, vm, vw};
    if (vr > vb) {
      const auto e = at(-2);
      const double ve = f(e);
      if (ve > vr) { ns[2] = e; nv[2] = ve; } else { ns[2] = r; nv[2] = vr; }
    } else if (vr > vm) {
      ns[2] = r; nv[2] = vr;
    } else {
      const auto k = vr > vw ? at(-0.5) : at(0.5);
      const double vk = f(k);
      if (vk > std::max(vr, vw)) { ns[2] = k; nv[2] = vk; }
      else {
        for (int i = 1; i < 3; ++i) {
          ns[i] = {0.5 * (best[0] + ns[i][0]), 0.5 * (best[1] + ns[i][1])};
          nv[i] = f(ns[i]);
        }
      }
    }
    s = ns;
    v = nv;
  }
  int b = 0;
  for (int i = 1; i < 3; ++i) if (v[i] > v[b]) b = i;
  p = s[b];
  return v[b];
}

}  // namespace

void gauss_hermite(int n, std::vector<double>& x, std::vector<double>& w) {
  // Roots of the orthonormal Hermite polynomial by Newton's method from the usual asymptotic
  // first guesses (largest root first), symmetric pairs.
  x.assign(n, 0);
  w.assign(n, 0);
  const int m = (n + 1) / 2;
  double z = 0;
  for (int i = 0; i < m; ++i) {
    if (i == 0) z = std::sqrt(2.0 * n + 1) - 1.85575 * std::pow(2.0 * n + 1, -1.0 / 6);
    else if (i == 1) z -= 1.14 * std::pow(n, 0.426) / z;
    else if (i == 2) z = 1.86 * z - 0.86 * x[0];
    else if (i == 3) z = 1.91 * z - 0.91 * x[1];
    else z = 2 * z - x[i - 2];
    double pp = 0;
    for (int it = 0; it < 100; ++it) {
      double p1 = std::pow(M_PI, -0.25), p2 = 0;
      for (int j = 1; j <= n; ++j) {
        const double p3 = p2;
        p2 = p1;
        p1 = z * std::sqrt(2.0 / j) * p2 - std::sqrt((j - 1.0) / j) * p3;
      }
      pp = std::sqrt(2.0 * n) * p2;
      const double dz = p1 / pp;
      z -= dz;
      if (std::abs(dz) < 1e-14) break;
    }
    x[i] = z;
    x[n - 1 - i] = -z;
    w[i] = w[n - 1 - i] = 2 / (pp * pp);
  }
}

RandomCellFit fit_logistic_random_cell(const std::vector<ClusteredOutcome>& data, const RandomCellOptions& opt) {
  RandomCellFit f;
  f.runs = static_cast<int>(data.size());
  std::map<int, std::vector<std::pair<double, bool>>> by_cell;
  std::vector<Outcome> plain;
  for (const auto& o : data) {
    by_cell[o.cluster].emplace_back(o.x, o.bounce);
    plain.push_back({o.x, o.bounce});
  }
  f.cells = static_cast<int>(by_cell.size());
  const LogisticFit start = fit_logistic_point(plain);
  if (!start.ok || start.separable || f.cells < 2) return f;
  Clustered d;
  for (auto& [k, runs] : by_cell) d.cells.push_back(std::move(runs));
  std::vector<double> t, wt;
  gauss_hermite(opt.quadrature_nodes, t, wt);
  std::array<double, 2> p{start.mu, std::log(start.w)};
  std::vector<double> taus, prof;
  std::vector<std::array<double, 2>> at;
  for (double tau = 0; tau <= opt.tau_max + 1e-12; tau += opt.tau_step) {
    const double v = maximise2([&](const std::array<double, 2>& q) { return marginal_loglik(d, q[0], q[1], tau, t, wt); }, p,
                               {0.2 * std::exp(p[1]), 0.2});
    taus.push_back(tau);
    prof.push_back(v);
    at.push_back(p);
  }
  const std::size_t best = static_cast<std::size_t>(std::max_element(prof.begin(), prof.end()) - prof.begin());
  f.ok = true;
  f.tau = taus[best];
  f.mu = at[best][0];
  f.w = std::exp(at[best][1]);
  f.loglik = prof[best];
  f.loglik_tau0 = prof[0];
  const double target = f.loglik - opt.delta_loglik;
  auto cross = [&](std::size_t i, std::size_t j) {  // linear between neighbouring nodes
    return taus[i] + (taus[j] - taus[i]) * (prof[i] - target) / (prof[i] - prof[j]);
  };
  f.tau_lo = 0;
  for (std::size_t i = best; i-- > 0;)
    if (prof[i] < target) { f.tau_lo = cross(i + 1, i); break; }
  for (std::size_t i = best + 1; i < prof.size(); ++i)
    if (prof[i] < target) { f.tau_hi = cross(i - 1, i); break; }
  auto rho = [](double tau) { return tau * tau / (tau * tau + M_PI * M_PI / 3); };
  f.rho = rho(f.tau);
  f.rho_lo = rho(f.tau_lo);
  f.rho_hi = std::isfinite(f.tau_hi) ? rho(f.tau_hi) : RandomCellFit::kNaN;
  f.cell_sd_ln_m = f.tau * f.w;
  f.run_sd_ln_m = M_PI * f.w / std::sqrt(3.0);
  return f;
}

double optimal_runs_per_cell(double rho, double cost_cell, double cost_run) {
  if (!(rho > 0)) return INFINITY;
  return std::sqrt(cost_cell / cost_run * (1 - rho) / rho);
}

}  // namespace dustagg::study
