#pragma once
// The threshold as a maximum-likelihood logistic fit of single outcomes (docs/sensitivity.md):
// P(bounce | x) = 1 / (1 + exp(-(x - mu) / w)), x = ln m (per velocity) or ln m + (4/3) ln v (the
// joint fit with the v^-4/3 law, whose mu is ln m_v1). Each run counts as one outcome, so a
// scattered column (the same radius sticking in one sample and bouncing in the next) informs the
// width w instead of breaking a sample-mean interpolation. Intervals by profile likelihood.
// Pure functions on plain values.
#include <limits>
#include <vector>

namespace dustagg::study {

struct Outcome {
  double x;     // ln m (or the joint fit's transformed mass)
  bool bounce;  // f_gro < the study's threshold
};

struct LogisticOptions {
  // Drop of the log-likelihood that bounds the profile interval: 0.5 for 68.3% (the bootstrap's
  // 16-84%), 1.92 for 95%.
  double delta_loglik = 0.5;
  // The narrowest width considered, in ln m: the bound where the data are separable (below).
  double w_min = 1e-3;
};

struct LogisticFit {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  int n = 0, n_bounce = 0;
  // No fit where every run has the same outcome (then only a bound: mu > x_max or mu < x_min) or
  // where bouncing does not grow with mass (the best slope is <= 0).
  bool ok = false;
  bool all_stick = false, all_bounce = false, no_trend = false;
  // Separable: every stick lies below every bounce. The likelihood then grows without bound as
  // w -> 0 for any mu inside the gap, so there is no MLE: mu is reported as the gap's midpoint,
  // w at its lower bound w_min, and the intervals are the profile's at w >= w_min (for mu about the
  // gap [x_stick_max, x_bounce_min], for w from w_min up).
  bool separable = false;
  double mu = kNaN, w = kNaN;
  double mu_lo = kNaN, mu_hi = kNaN;  // NaN where the profile does not fall by delta on that side
  double w_lo = kNaN, w_hi = kNaN;
  double loglik = kNaN;
  double x_min = kNaN, x_max = kNaN;               // the data's range
  double x_stick_max = kNaN, x_bounce_min = kNaN;  // the overlap (or the gap when separable)
};

// Maximum-likelihood fit with profile-likelihood intervals for mu and w.
LogisticFit fit_logistic(const std::vector<Outcome>& data, const LogisticOptions& opt = {});

// The point estimates only (Newton's method; the gap's midpoint when separable): for bootstrap
// replicates. Returns ok = false (and NaN) where fit_logistic would.
LogisticFit fit_logistic_point(const std::vector<Outcome>& data, const LogisticOptions& opt = {});

// Log-likelihood of the data under (mu, w).
double logistic_loglik(const std::vector<Outcome>& data, double mu, double w);

}  // namespace dustagg::study
