#pragma once
// Is a new cell worth more than another run on a cell already made? The logistic threshold law
// of study/logistic.hpp with a random shift per cell (a random intercept):
//   P(bounce | x, cell k) = 1 / (1 + exp(-((x - mu) / w + u_k))),  u_k ~ N(0, tau^2),
// fitted by maximum marginal likelihood (u integrated out by Gauss-Hermite quadrature), with the
// profile-likelihood interval of tau. tau = 0: runs of one cell (its cuts, radii, orientations,
// velocities) are as informative as runs on new cells; tau > 0: each cell's own threshold is
// shifted by tau w in ln m (sd), which more runs on that cell do not average away.
// On the latent scale the intraclass correlation is rho = tau^2 / (tau^2 + pi^2 / 3) (the
// logistic distribution's variance), and the cost-optimal number of runs per cell of two-stage
// sampling (Cochran 1977, 10.6) is sqrt((C_cell / C_run) (1 - rho) / rho).
// Pure functions on plain values.
#include <limits>
#include <vector>

#include "dustagg/study/logistic.hpp"

namespace dustagg::study {

struct ClusteredOutcome {
  double x;
  bool bounce;
  int cluster;  // the cell
};

struct RandomCellFit {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  bool ok = false;
  int runs = 0, cells = 0;
  double mu = kNaN, w = kNaN;        // at the best tau
  double tau = kNaN;                 // sd of the cell shift on the latent (logit) scale
  double tau_lo = kNaN, tau_hi = kNaN;  // profile interval (0 where it reaches tau = 0; NaN: open above the scan)
  double loglik = kNaN, loglik_tau0 = kNaN;  // at the best tau and at tau = 0 (the plain logistic)
  double rho = kNaN, rho_lo = kNaN, rho_hi = kNaN;  // intraclass correlation, latent scale
  double cell_sd_ln_m = kNaN;   // tau w: the scatter of the cells' own thresholds
  double run_sd_ln_m = kNaN;    // pi w / sqrt(3): the scatter of single runs about their cell's
};

struct RandomCellOptions {
  double delta_loglik = 0.5;  // 68.3%
  double tau_max = 6.0;       // the scan's end (latent units): rho = 0.92
  double tau_step = 0.1;
  int quadrature_nodes = 24;
};

RandomCellFit fit_logistic_random_cell(const std::vector<ClusteredOutcome>& data, const RandomCellOptions& opt = {});

// Two-stage sampling: the runs per cell that minimise the variance of the threshold at a given
// cost, with C_cell the cost of a new cell and C_run the cost of one more run (its collision and
// its share of a sphere). Infinite where rho = 0.
double optimal_runs_per_cell(double rho, double cost_cell, double cost_run);

// Nodes and weights of Gauss-Hermite quadrature (weight exp(-t^2)), n nodes.
void gauss_hermite(int n, std::vector<double>& nodes, std::vector<double>& weights);

}  // namespace dustagg::study
