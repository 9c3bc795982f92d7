#pragma once
// Bouncing thresholds and their fits (docs/physics.md 8.2-8.4, 9.1): the threshold mass m_crit(v) per
// filling factor, the fixed-slope fit giving m_v1, the power laws of m_v1 against phi and P_comp,
// and bootstrap intervals over samples. Pure functions on plain values; no I/O.
//
// Units: masses in kg (names end in _kg), velocities in m/s, pressures in Pa. Only ratios of
// masses enter the fits' slopes; intercepts (b, c, A) are for masses in kg. The paper tabulates
// grams: multiply by kGramsPerKg.
#include <cstdint>
#include <limits>
#include <vector>

#include "dustagg/physics/material.hpp"

namespace dustagg::study {

inline constexpr double kGramsPerKg = 1e3;
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Paper's fixed slope of log m_crit against log v (docs/physics.md 8.3).
inline constexpr double kBounceSlope = -4.0 / 3.0;

// ---- 8.2: threshold mass along one velocity column ---------------------------------------

struct GridPoint {
  double mass_kg;  // m_j = m_1 <N_agg>_j (mean actual monomer count times m_1)
  double f_mean;   // mean growth efficiency over samples
};

struct ThresholdResult {
  double m_crit_kg = kNaN;  // NaN unless defined()
  bool above_grid = false;  // f >= 0.5 at every mass: no threshold inside the grid
  bool below_grid = false;  // f < 0.5 already at the smallest mass
  double m_min_kg = kNaN, m_max_kg = kNaN;  // the column's mass range (bounds when undefined)
  bool defined() const { return !above_grid && !below_grid; }
};

// First downward crossing of f = f_threshold scanning upward in mass, linear in log10 m (8.2, A12).
// `points` must be sorted by strictly increasing positive mass; throws std::invalid_argument if
// not, or if empty.
ThresholdResult critical_mass(const std::vector<GridPoint>& points, double f_threshold = 0.5);

// ---- 8.3: fixed-slope fit log10 m = b + slope log10 v ------------------------------------

struct VelocityThreshold {
  double v_m_s;
  ThresholdResult threshold;
};

struct Residual {
  double v_m_s;
  double r_dex;  // log10 m_crit - (b + slope log10 v)
};

struct SlopeFit {
  double slope = kBounceSlope;
  double b_log10_kg = kNaN;  // log10 of m_v1 in kg
  double m_v1_kg = kNaN;     // mass whose threshold velocity is 1 m/s
  std::vector<Residual> residuals;
  double sigma_log_dex = kNaN;  // sqrt(sum r^2 / (n-1)) (A13); NaN for n < 2
  double sigma_m_kg = kNaN;     // m_v1 (10^sigma_log - 1) (A13)
  int n_used = 0;
  // Where no column has a threshold inside the grid the data still bound m_v1 under the same
  // fixed-slope law: sticking up to m_max at v means m_v1 > m_max v^-slope; bouncing already at
  // m_min means m_v1 < m_min v^-slope. Tightest bounds over the same columns as the fit (v < v_max);
  // NaN where no column gives one.
  double m_v1_lower_kg = kNaN, m_v1_upper_kg = kNaN;
  bool ok() const { return n_used > 0; }
};

// Uses only v < v_max_m_s with a defined m_crit (8.3: i = 0..6 of the study grid). With a fixed
// slope the least-squares intercept is the mean of log10 m_crit - slope log10 v.
SlopeFit fit_fixed_slope(const std::vector<VelocityThreshold>& thresholds, double slope = kBounceSlope,
                         double v_max_m_s = 10.0);

// v_bounce = (m / m_v1)^(1/slope) m/s: -3/4 for the paper's slope (8.3, 9.1). m and m_v1 in the
// same unit.
double v_bounce_m_s(double m, double m_v1, double slope = kBounceSlope);

// ---- 8.4: power laws of m_v1 ---------------------------------------------------------------

// Ordinary least squares y = intercept + slope x with standard errors (n - 2 degrees of freedom;
// the errors are NaN for n = 2, the fit itself needs n >= 2 distinct x).
struct LineFit {
  double intercept = kNaN, slope = kNaN;
  double intercept_err = kNaN, slope_err = kNaN;
  int n = 0;
  bool ok() const { return n >= 2; }
};
LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y);

// Closest random packing of equal spheres, phi_max = sqrt(2) pi / 6 (docs/physics.md 6.4).
double phi_max();
// E_roll / r1^3 with E_roll = 6 pi^2 gamma r1 xi_crit (A25): 4.73741e5 Pa for ice.
double pressure_scale_Pa(const Material& m);
// Tatsuuma et al. 2023 (docs/physics.md 6.4), from the pressure scale E_roll / r1^3: the formula is
// prepare/compress.hpp compressive_strength, the one definition.
double P_comp_Pa(double phi, double pressure_scale_Pa);

struct PhiPoint {
  double phi;
  double m_v1_kg;
};

// log10 m_v1 = c + k log10 phi.
struct PhiPowerLaw {
  double c_log10_kg = kNaN, k = kNaN, k_err = kNaN, c_err = kNaN;
  int n = 0;
  bool ok() const { return n >= 2; }
  double m_v1_kg(double phi) const;  // the fitted law, also to extrapolate (9.4)
};
PhiPowerLaw fit_m_v1_phi(const std::vector<PhiPoint>& points);

// log10 m_v1 = log10 A + k' log10(P_comp(phi) / 1e5 Pa).
inline constexpr double kPcompReference_Pa = 1e5;
struct PcompPowerLaw {
  double log10_A_kg = kNaN, k_prime = kNaN, k_prime_err = kNaN, log10_A_err = kNaN;
  int n = 0;
  bool ok() const { return n >= 2; }
  double A_kg() const;
  double m_v1_kg(double P_comp_Pa) const;
  // Inverse, for the Kothe et al. 2013 comparison (8.4): the P_comp at which the law gives m_v1.
  double P_comp_implied_Pa(double m_v1_kg) const;
};
PcompPowerLaw fit_m_v1_pcomp(const std::vector<PhiPoint>& points, double pressure_scale_Pa);

// ---- The whole analysis from per-cell means ------------------------------------------------

struct AnalysisOptions {
  double slope = kBounceSlope;
  double v_max_m_s = 10.0;
  double f_threshold = 0.5;
  double pressure_scale_Pa = 4.73741e5;  // ice; use pressure_scale_Pa(material)
};

// One (phi, R, v) cell: the growth efficiency of each sample, indexed by sample id (docs/physics.md
// A8: sample k collides with a copy of itself). Cells with the same phi and the same v (compared
// exactly: pass the study's grid values) form one velocity column; their order does not matter.
struct CellSamples {
  double phi;
  double mass_kg;  // m_1 <N_agg> of this (phi, R)
  double v_m_s;
  std::vector<double> f_gro;
};

struct PhiAnalysis {
  double phi;
  std::vector<VelocityThreshold> thresholds;  // ascending v
  SlopeFit fit;
};

struct StudyAnalysis {
  std::vector<PhiAnalysis> per_phi;  // ascending phi
  PhiPowerLaw phi_law;               // over the phi with a fitted m_v1
  PcompPowerLaw pcomp_law;
};

// Means over samples -> m_crit per column -> m_v1 per phi -> the two power laws.
StudyAnalysis analyse_thresholds(const std::vector<CellSamples>& cells, const AnalysisOptions& opt = {});

// ---- Bootstrap over samples ----------------------------------------------------------------

struct BootstrapOptions {
  int replicates = 1000;
  uint64_t seed = 1;
  // true: one draw of sample ids per replicate, applied to every cell (sample k is the same
  // aggregate at every v and, being one compression, at every phi); all cells must then have the
  // same number of samples. false: each cell resampled independently.
  bool joint_samples = true;
  // With joint draws: consecutive entries of a cell's f_gro that are one unit (the cuts of one
  // compressed cell, [grid] cuts_per_cell), drawn together; 1: every entry its own unit.
  std::size_t cluster = 1;
  double lo_percentile = 16.0, hi_percentile = 84.0;
};

struct Interval {
  double lo = kNaN, median = kNaN, hi = kNaN;
  int n_valid = 0;  // replicates in which the quantity was defined
};

struct BootstrapResult {
  std::vector<double> phi;               // ascending
  std::vector<Interval> m_v1_kg;         // per phi
  Interval k, A_kg, k_prime;
  int replicates = 0;
};

// Deterministic for a given seed (dustagg::Rng). Percentiles interpolate linearly between order
// statistics; replicates where a quantity is undefined are left out of its interval.
BootstrapResult bootstrap_thresholds(const std::vector<CellSamples>& cells, const BootstrapOptions& bopt = {},
                                     const AnalysisOptions& opt = {});

// Percentile p in [0, 100] of values (linear interpolation between order statistics); NaN if empty.
double percentile(std::vector<double> values, double p);

}  // namespace dustagg::study
