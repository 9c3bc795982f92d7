#include "dustagg/study/logistic.hpp"

#include <algorithm>
#include <cmath>

namespace dustagg::study {

namespace {

// ln(1 + e^t) without overflow.
double softplus(double t) { return t > 0 ? t + std::log1p(std::exp(-t)) : std::log1p(std::exp(t)); }
double sigmoid(double t) { return t >= 0 ? 1.0 / (1.0 + std::exp(-t)) : std::exp(t) / (1.0 + std::exp(t)); }

// Log-likelihood with slope b = 1/w (b = 0: no dependence on mass).
double loglik_b(const std::vector<Outcome>& d, double mu, double b) {
  double L = 0;
  for (const Outcome& o : d) {
    const double z = b * (o.x - mu);
    L -= o.bounce ? softplus(-z) : softplus(z);
  }
  return L;
}

// For fixed mu the log-likelihood is concave in b (z is linear in b): the best b in [0, b_max] is
// where its derivative, decreasing in b, changes sign.
double best_b(const std::vector<Outcome>& d, double mu, double b_max) {
  auto slope = [&](double b) {
    double g = 0;
    for (const Outcome& o : d) g += ((o.bounce ? 1.0 : 0.0) - sigmoid(b * (o.x - mu))) * (o.x - mu);
    return g;
  };
  if (slope(0) <= 0) return 0;
  if (slope(b_max) >= 0) return b_max;
  double lo = 0, hi = b_max;
  for (int it = 0; it < 100 && hi - lo > 1e-12 * (1 + hi); ++it) {
    const double mid = 0.5 * (lo + hi);
    (slope(mid) > 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// For fixed b > 0 the log-likelihood is concave in mu; its derivative's sign is that of
// sum(y - sigma), which increases with mu. Needs both outcomes in the data.
double best_mu(const std::vector<Outcome>& d, double b, double x_min, double x_max) {
  auto excess = [&](double mu) {
    double h = 0;
    for (const Outcome& o : d) h += (o.bounce ? 1.0 : 0.0) - sigmoid(b * (o.x - mu));
    return h;
  };
  double lo = x_min - 50.0 / b, hi = x_max + 50.0 / b;
  for (int it = 0; it < 200 && hi - lo > 1e-13 * (1 + std::abs(hi)); ++it) {
    const double mid = 0.5 * (lo + hi);
    (excess(mid) < 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double profile_mu(const std::vector<Outcome>& d, double mu, double b_max) { return loglik_b(d, mu, best_b(d, mu, b_max)); }

// Newton's method on z = a + b x; false if it does not converge to a finite b below b_max
// (quasi-separated data), or the best slope is not positive.
bool newton(const std::vector<Outcome>& d, double b_max, double& mu, double& b) {
  double xm = 0;
  for (const Outcome& o : d) xm += o.x;
  xm /= static_cast<double>(d.size());
  double a = 0, s = 0;  // z = a + s (x - xm): centred for conditioning
  double L = loglik_b(d, xm, 0);
  for (int it = 0; it < 200; ++it) {
    double ga = 0, gs = 0, haa = 0, has = 0, hss = 0;
    for (const Outcome& o : d) {
      const double u = o.x - xm, p = sigmoid(a + s * u), r = (o.bounce ? 1.0 : 0.0) - p, q = p * (1 - p);
      ga += r; gs += r * u; haa += q; has += q * u; hss += q * u * u;
    }
    const double det = haa * hss - has * has;
    if (!(det > 1e-300)) return false;
    double da = (hss * ga - has * gs) / det, ds = (haa * gs - has * ga) / det;
    double step = 1, Ln = -INFINITY;
    for (int h = 0; h < 60; ++h, step *= 0.5) {
      Ln = loglik_b(d, xm - (a + step * da) / (s + step * ds), s + step * ds);
      if (s + step * ds != 0 && Ln >= L - 1e-12) break;
    }
    a += step * da;
    s += step * ds;
    const bool done = std::abs(Ln - L) < 1e-12 * (1 + std::abs(L)) && std::abs(step * ds) < 1e-9 * (1 + std::abs(s));
    L = Ln;
    if (!(std::abs(s) < b_max)) return false;
    if (done) break;
  }
  if (!(s > 0)) return false;
  b = s;
  mu = xm - a / s;
  return true;
}

// Where f falls below `target` scanning from x0 in steps of `step` (signed), up to `limit` steps:
// the crossing refined by bisection, or NaN if f stays above.
template <class F>
double crossing(F f, double x0, double step, int limit, double target) {
  double inside = x0;
  for (int i = 1; i <= limit; ++i) {
    const double x = x0 + step * i;
    if (f(x) < target) {
      double lo = inside, hi = x;
      for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo + hi);
        (f(mid) < target ? hi : lo) = mid;
      }
      return 0.5 * (lo + hi);
    }
    inside = x;
  }
  return NAN;
}

// Outcome counts, range and overlap; returns false where every run has the same outcome.
bool describe(const std::vector<Outcome>& d, LogisticFit& f) {
  f.n = static_cast<int>(d.size());
  f.x_min = INFINITY; f.x_max = -INFINITY;
  double stick_max = -INFINITY, bounce_min = INFINITY;
  for (const Outcome& o : d) {
    f.x_min = std::min(f.x_min, o.x);
    f.x_max = std::max(f.x_max, o.x);
    if (o.bounce) { ++f.n_bounce; bounce_min = std::min(bounce_min, o.x); }
    else stick_max = std::max(stick_max, o.x);
  }
  if (d.empty()) { f.x_min = f.x_max = NAN; return false; }
  f.all_stick = f.n_bounce == 0;
  f.all_bounce = f.n_bounce == f.n;
  if (f.all_stick || f.all_bounce) return false;
  f.x_stick_max = stick_max;
  f.x_bounce_min = bounce_min;
  f.separable = stick_max < bounce_min;
  return true;
}

// The point estimate into f (describe() first); false where there is none (no trend).
bool point(const std::vector<Outcome>& d, const LogisticOptions& opt, LogisticFit& f) {
  const double b_max = 1.0 / opt.w_min;
  double mu = NAN, b = NAN;
  if (f.separable) {
    mu = 0.5 * (f.x_stick_max + f.x_bounce_min);
    b = b_max;
  } else if (!newton(d, b_max, mu, b)) {
    // Quasi-separated (ties at the edge of the overlap) or no trend: maximise the profile on a scan.
    const int n = 400;
    double best = -INFINITY;
    for (int i = 0; i <= n; ++i) {
      const double m = f.x_min + (f.x_max - f.x_min) * i / n, L = profile_mu(d, m, b_max);
      if (L > best) { best = L; mu = m; }
    }
    b = best_b(d, mu, b_max);
  }
  if (!(b > 0)) { f.no_trend = true; return false; }
  f.ok = true;
  f.mu = mu;
  f.w = 1.0 / b;
  f.loglik = loglik_b(d, mu, b);
  return true;
}

}  // namespace

double logistic_loglik(const std::vector<Outcome>& data, double mu, double w) { return loglik_b(data, mu, 1.0 / w); }

LogisticFit fit_logistic_point(const std::vector<Outcome>& data, const LogisticOptions& opt) {
  LogisticFit f;
  if (describe(data, f)) point(data, opt, f);
  return f;
}

LogisticFit fit_logistic(const std::vector<Outcome>& data, const LogisticOptions& opt) {
  LogisticFit f;
  if (!describe(data, f) || !point(data, opt, f)) return f;
  const double b_max = 1.0 / opt.w_min, target = f.loglik - opt.delta_loglik;
  const double span = std::max(f.x_max - f.x_min, 1.0);
  const int steps = 400;
  auto pm = [&](double mu) { return profile_mu(data, mu, b_max); };
  f.mu_lo = crossing(pm, f.mu, -span / 100, steps, target);
  f.mu_hi = crossing(pm, f.mu, span / 100, steps, target);
  // The width's profile in ln w (b = 1/w); 0 below where it stays within delta down to w_min.
  auto pw = [&](double lnw) {
    const double b = std::exp(-lnw);
    return loglik_b(data, best_mu(data, b, f.x_min, f.x_max), b);
  };
  const double lnw = std::log(f.w), lnw_min = std::log(opt.w_min);
  const double lo = lnw > lnw_min ? crossing(pw, lnw, -(lnw - lnw_min) / 200, 200, target) : NAN;
  f.w_lo = std::isfinite(lo) ? std::exp(lo) : 0.0;
  const double hi = crossing(pw, lnw, 0.02, 600, target);
  f.w_hi = std::isfinite(hi) ? std::exp(hi) : NAN;
  return f;
}

}  // namespace dustagg::study
