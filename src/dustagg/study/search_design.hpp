#pragma once
// Sequential design of a threshold search (docs/studies.md, "Sequential design"): instead of a
// ladder of radii with every sample at each, the collisions of one filling factor below
// fit_v_max are placed a few at a time where they shrink the interval of ln m_v1 most per
// particle-step, under the study's estimator (study/logistic.hpp: the joint logistic fit of
// single outcomes on x = ln m + (4/3) ln v), and the search stops when m_v1's profile interval
// reaches the requested factor (or the budget, or the candidates, run out).
//
// The criterion: the variance of mu = ln m_v1 from the Fisher information of the logistic model
// at the current (regularised) fit, I = sum p(1-p) g g^T with g = (-b, x - mu), b = 1/w. A run's
// information does not depend on its outcome, so the runs planned but not finished count with
// their positions only, and the design can run ahead of its results.
//
// Determinism with a scheduler that plans again whenever a task finishes (study/runner.cpp):
// batch j is designed from the outcomes of batches 0..j-2 only (all finished) and the positions
// of every earlier batch, so once planned it is the same in every later plan, whichever of the
// runs finished first; the plan only grows, and a pool, an MPI farm or a serial run give the
// same collisions. The one exception keeps that property: where the outcomes of 0..j-2 already
// reach the precision the design waits for batch j-1 before deciding (then from 0..j-1).
// Pure: the caller says which runs finished and how they came out.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "dustagg/study/logistic.hpp"

namespace dustagg::study {

// One collision the design may place: a radius and velocity on cut `cut` of cell (sample) `cell`.
struct DesignPoint {
  double radius_r1 = 0, v_m_s = 0;
  int cell = 1, cut = 1;
  bool operator==(const DesignPoint& o) const {
    return radius_r1 == o.radius_r1 && v_m_s == o.v_m_s && cell == o.cell && cut == o.cut;
  }
};

struct DesignSpace {
  std::vector<double> radii_r1;     // the candidate radii (ascending)
  std::vector<double> velocities;   // the candidate velocities (all below fit_v_max)
  int cells = 1, cuts = 1;
  // x = ln m + (4/3) ln v of a point before it runs (m from phi R^3), in the units of the outcomes.
  std::function<double(double radius_r1, double v_m_s)> x_of;
  // Particle-steps of one collision, and of a new sphere (cut and relaxed) of a radius.
  std::function<double(double radius_r1, double v_m_s)> collision_cost;
  std::function<double(double radius_r1)> sphere_cost;
};

struct DesignOptions {
  double precision = 1.3;  // stop when m_v1's 1-sigma profile interval is within x/ this factor
  int batch = 2;           // points placed at a time
  int budget = 0;          // at most this many points in all (0: no cap but the candidates)
  // The design's fit never takes the width below this (ln m): separable early data would
  // otherwise put all the information on one point. The widths measured: 0.1-1.1 (docs/sensitivity.md).
  double w_floor = 0.2;
  // Keep the velocities' run counts within one of each other. The cheapest information is at the
  // fastest velocity (at equal x a collision at 10 m/s costs half one at 7.96), and a design left
  // to cost alone would measure m_crit at one velocity and carry it by the v^-4/3 law; the
  // estimator is the joint fit over the velocities, so the design samples them alike.
  bool balance_velocities = true;
  LogisticOptions logistic;  // the study's estimator for the stop
};

struct DesignPlan {
  std::vector<std::vector<DesignPoint>> batches;
  bool settled = false;  // nothing more will be asked for (why says what stopped it)
  std::string why;       // "precision", "budget", "candidates", or "" while it goes on
  int finished = 0;      // points of the plan with an outcome
  LogisticFit fit;       // the estimator on every finished point of the plan
};

// The outcome of a point if it has finished (x from its actual mass), else nullopt.
using DesignResult = std::function<std::optional<Outcome>(const DesignPoint&)>;

DesignPlan plan_design(const DesignSpace& space, const DesignOptions& opt, const DesignResult& result);

// The candidate radii of a ladder: its rungs and, between neighbours, a geometric subdivision
// in steps of at most a factor (1 + step), rounded to 0.1 r1 (the resolution of sphere names).
std::vector<double> design_radii(const std::vector<double>& ladder, double step);

// Whether a fit gives m_v1 to `precision` at 1 sigma: a proper fit (not separable) with both
// profile limits within ln(precision) of the estimate.
bool reaches_precision(const LogisticFit& f, double precision);

}  // namespace dustagg::study
