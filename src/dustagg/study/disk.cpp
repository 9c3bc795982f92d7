#include "dustagg/study/disk.hpp"

#include <toml++/toml.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>

#include "dustagg/io/input_error.hpp"
#include "dustagg/study/thresholds.hpp"

namespace dustagg::study {

namespace {
// cgs constants (CODATA 2018; IAU 2015 nominal solar GM; IAU 2012 au).
constexpr double kB_erg_K = 1.380649e-16;
// The "m_H" of mu m_H: the proton mass, as dustpy (the spec's [C] source for 9.2) uses it. The
// hydrogen atom (1.6735575e-24 g) differs by 0.05%, which moves v_imp just above the cut-off by 1%.
constexpr double mH_g = 1.67262192e-24;
constexpr double GMsun_cm3_s2 = 1.3271244e26;
constexpr double au_cm = 1.495978707e13;
constexpr double pi = std::numbers::pi;
constexpr double kCmPerM = 100.0;
}  // namespace

const char* to_string(TurbulenceCutoff c) { return c == TurbulenceCutoff::Sharp ? "sharp" : "continuous"; }

const char* to_string(TurbulenceRegime r) {
  switch (r) {
    case TurbulenceRegime::TightlyCoupled: return "tightly_coupled";
    case TurbulenceRegime::SmallSt: return "small_st";
    case TurbulenceRegime::Eq16: return "eq16";
    case TurbulenceRegime::Intermediate: return "intermediate";
    case TurbulenceRegime::IntermediateLarge: return "intermediate_large";
    case TurbulenceRegime::Heavy: return "heavy";
  }
  return "?";
}

const char* to_string(MaxSizeStatus s) {
  switch (s) {
    case MaxSizeStatus::Found: return "found";
    case MaxSizeStatus::BelowGrid: return "below_grid";
    case MaxSizeStatus::AboveGrid: return "above_grid";
  }
  return "?";
}

bool has_placeholder_values(const DiskParams& p) {
  const DiskParams q = DiskParams::imlup_placeholder();
  auto same = [](double a, double b) { return std::abs(a - b) <= 1e-9 * std::abs(b); };
  return same(p.M_star_Msun, q.M_star_Msun) && same(p.r_au, q.r_au) && same(p.T_K, q.T_K) &&
         same(p.Sigma_g_g_cm2, q.Sigma_g_g_cm2) && same(p.alpha, q.alpha);
}

// ---- Disk files ----------------------------------------------------------------------------

namespace {

struct NumberKey {
  const char* key;
  double DiskParams::*field;
  bool required;
};

const std::vector<NumberKey>& number_keys() {
  static const std::vector<NumberKey> k = {
      {"M_star_Msun", &DiskParams::M_star_Msun, true}, {"r_au", &DiskParams::r_au, true},
      {"T_K", &DiskParams::T_K, true},                 {"Sigma_g_g_cm2", &DiskParams::Sigma_g_g_cm2, true},
      {"alpha", &DiskParams::alpha, true},             {"mu", &DiskParams::mu, false},
      {"sigma_H2_cm2", &DiskParams::sigma_H2_cm2, false}, {"vg2_factor", &DiskParams::vg2_factor, false},
      {"y_a", &DiskParams::y_a, false},
  };
  return k;
}

constexpr const char* kKnownKeys =
    "name, M_star_Msun, r_au, T_K, Sigma_g_g_cm2, alpha, mu, sigma_H2_cm2, vg2_factor, y_a, cutoff, placeholder";

DiskParams parse_disk_table(const toml::table& t, const std::string& where) {
  DiskParams p;
  p.name = "custom";
  bool flagged = false;
  std::map<std::string, bool> seen;
  for (const auto& [k, node] : t) {
    const std::string key(k.str());
    const std::string at = where + ": field '" + key + "'";
    if (key == "name") {
      if (!node.is_string()) throw InputError(at, "must be a string");
      p.name = *node.value<std::string>();
      continue;
    }
    if (key == "cutoff") {
      const auto v = node.value<std::string>();
      if (!node.is_string() || !v) throw InputError(at, "must be a string (continuous or sharp)");
      if (*v == "continuous") p.cutoff = TurbulenceCutoff::Continuous;
      else if (*v == "sharp") p.cutoff = TurbulenceCutoff::Sharp;
      else throw InputError(at, "unknown value '" + *v + "' (continuous or sharp)");
      continue;
    }
    if (key == "placeholder") {
      if (!node.is_boolean()) throw InputError(at, "must be true or false");
      flagged = *node.value<bool>();
      continue;
    }
    const NumberKey* match = nullptr;
    for (const NumberKey& nk : number_keys())
      if (key == nk.key) match = &nk;
    if (!match) throw InputError(at, std::string("unknown key (known: ") + kKnownKeys + ")");
    if (!node.is_number()) throw InputError(at, "must be a number");
    const double v = *node.value<double>();
    if (!std::isfinite(v)) throw InputError(at, "must be finite");
    if (!(v > 0)) throw InputError(at, "must be positive");
    p.*(match->field) = v;
    seen[key] = true;
  }
  for (const NumberKey& nk : number_keys())
    if (nk.required && !seen[nk.key]) throw InputError(where, std::string("missing field '") + nk.key + "'");
  // A17: the placeholder values stay flagged even if a copy of the file lost the flag.
  p.placeholder = flagged || has_placeholder_values(p);
  return p;
}

DiskParams parse_disk_root(const toml::table& t, const std::string& where) {
  if (const auto* sub = t["disk"].as_table()) {
    for (const auto& [k, node] : t) {
      (void)node;
      if (k.str() != "disk")
        throw InputError(where + ": field '" + std::string(k.str()) + "'", "unknown key (a disk file holds one [disk] table)");
    }
    return parse_disk_table(*sub, where + ": [disk]");
  }
  return parse_disk_table(t, where);
}

toml::table parse_toml(const std::string& text, const std::string& where, bool is_path) {
  try {
    return is_path ? toml::parse_file(text) : toml::parse(text, where);
  } catch (const toml::parse_error& e) {
    throw InputError(where + ":" + std::to_string(e.source().begin.line), std::string("not valid TOML: ") + std::string(e.description()));
  }
}

}  // namespace

DiskParams read_disk_file(const std::string& path) {
  if (!std::ifstream(path)) throw InputError(path, "cannot open the disk file");
  return parse_disk_root(parse_toml(path, path, true), path);
}

DiskParams parse_disk_text(const std::string& toml_text, const std::string& where) {
  return parse_disk_root(parse_toml(toml_text, where, false), where);
}

// ---- Gas and drag (9.2) ----------------------------------------------------------------------

GasState gas_state(const DiskParams& p) {
  GasState g{};
  const double r_cm = p.r_au * au_cm;
  g.c_s_cm_s = std::sqrt(kB_erg_K * p.T_K / (p.mu * mH_g));
  g.Omega_K_s = std::sqrt(p.M_star_Msun * GMsun_cm3_s2 / (r_cm * r_cm * r_cm));
  g.H_cm = g.c_s_cm_s / g.Omega_K_s;
  g.rho_g_g_cm3 = p.Sigma_g_g_cm2 / (std::sqrt(2 * pi) * g.H_cm);
  g.lambda_mfp_cm = p.mu * mH_g / (g.rho_g_g_cm3 * p.sigma_H2_cm2);
  g.V_g_cm_s = std::sqrt(p.vg2_factor * p.alpha) * g.c_s_cm_s;      // A16
  g.Re = p.alpha * p.Sigma_g_g_cm2 * p.sigma_H2_cm2 / (2 * p.mu * mH_g);
  g.St_eta = 1.0 / std::sqrt(g.Re);                                 // t_eta = Re^-1/2 t_L, t_L = 1/Omega_K
  g.y_a = p.y_a;
  g.Sigma_g_g_cm2 = p.Sigma_g_g_cm2;
  g.T_K = p.T_K;
  g.cutoff = p.cutoff;
  return g;
}

double aggregate_mass_g(double R_cm, double phi, double rho1_g_cm3) {
  return 4.0 * pi / 3.0 * R_cm * R_cm * R_cm * phi * rho1_g_cm3;
}

double stokes_number(const GasState& g, double R_cm, double rho_int_g_cm3) {
  // t_s = rho_int R / (rho_g v_th), v_th = sqrt(8/pi) c_s; with rho_g = Sigma/(sqrt(2 pi) H) the
  // product t_s Omega_K reduces to (pi/2) rho_int R / Sigma_g (9.2).
  return pi / 2 * rho_int_g_cm3 * R_cm / g.Sigma_g_g_cm2;
}

bool epstein_valid(const GasState& g, double R_cm) { return R_cm < 2.25 * g.lambda_mfp_cm; }

double dv_brownian_cm_s(double T_K, double m_a_g, double m_b_g) {
  return std::sqrt(8 * kB_erg_K * T_K * (m_a_g + m_b_g) / (pi * m_a_g * m_b_g));
}

// ---- Ormel & Cuzzi 2007 (9.2) ------------------------------------------------------------------

TurbulenceRegime turbulence_regime(const GasState& g, double St1) {
  const double s = g.St_eta;  // t_eta in units of t_L; St = t_s / t_L
  if (g.cutoff == TurbulenceCutoff::Sharp) {
    if (St1 < s) return TurbulenceRegime::TightlyCoupled;
    if (St1 < 1.0) return TurbulenceRegime::Intermediate;
    return TurbulenceRegime::Heavy;
  }
  if (St1 < 0.2 * s) return TurbulenceRegime::TightlyCoupled;
  if (St1 < s / g.y_a) return TurbulenceRegime::SmallSt;
  if (St1 < 5 * s) return TurbulenceRegime::Eq16;
  if (St1 < 0.2) return TurbulenceRegime::Intermediate;
  if (St1 < 1.0) return TurbulenceRegime::IntermediateLarge;
  return TurbulenceRegime::Heavy;
}

namespace {
// OC07 eq. 28 bracket, with y_a also for 0.2 <= St1 < 1 where OC07 use a fitted y_s(St1): the
// spec gives no fit and St << 0.2 in this application (9.2 item 5).
double intermediate_factor(double y_a, double eps) {
  return 2 * y_a - (1 + eps) + 2 / (1 + eps) * (1 / (1 + y_a) + eps * eps * eps / (y_a + eps));
}
}  // namespace

double dv_turbulent_cm_s(const GasState& g, double St_a, double St_b) {
  const double St1 = std::max(St_a, St_b), St2 = std::min(St_a, St_b);
  if (!(St1 > 0)) return 0.0;
  const double s = g.St_eta, ya = g.y_a, Vg2 = g.V_g_cm_s * g.V_g_cm_s;
  double dv2 = 0;
  switch (turbulence_regime(g, St1)) {
    case TurbulenceRegime::TightlyCoupled:  // OC07 eq. 27: Re^1/2 (St1 - St2)^2
      dv2 = Vg2 * (St1 - St2) * (St1 - St2) / s;
      break;
    case TurbulenceRegime::SmallSt:
      dv2 = Vg2 * (St1 - St2) / (St1 + St2) * (St1 * St1 / (St1 + s) - St2 * St2 / (St2 + s));
      break;
    case TurbulenceRegime::Eq16: {  // OC07 eq. 16 with St* = y_a St1 (St << 1)
      const double h1 = (St1 - St2) / (St1 + St2) * (St1 / (1 + ya) - St2 * St2 / (St2 + ya * St1));
      const double h2 = 2 * (ya * St1 - s) + St1 / (1 + ya) - St1 * St1 / (St1 + s) + St2 * St2 / (ya * St1 + St2) -
                        St2 * St2 / (St2 + s);
      dv2 = Vg2 * (h1 + h2);
      break;
    }
    case TurbulenceRegime::Intermediate:
    case TurbulenceRegime::IntermediateLarge:  // OC07 eq. 28
      dv2 = Vg2 * St1 * intermediate_factor(ya, St2 / St1);
      break;
    case TurbulenceRegime::Heavy:  // OC07 eq. 29
      dv2 = Vg2 * (1 / (1 + St1) + 1 / (1 + St2));
      break;
  }
  return std::sqrt(std::max(dv2, 0.0));
}

double dv_turbulent_equal_cm_s(const GasState& g, double St) {
  if (!(St > 0)) return 0.0;
  const double s = g.St_eta, ya = g.y_a, Vg2 = g.V_g_cm_s * g.V_g_cm_s;
  double dv2 = 0;
  switch (turbulence_regime(g, St)) {
    case TurbulenceRegime::TightlyCoupled:
    case TurbulenceRegime::SmallSt:
      dv2 = 0;  // both factors carry St1 - St2: "coupled to eddies of all scales" (9.2)
      break;
    case TurbulenceRegime::Eq16:  // rises from 0 at St = s/y_a, slope 2.727 V_g^2
      dv2 = Vg2 * (2 * (ya * St - s) + 2 * St / (1 + ya) - 2 * St * St / (St + s));
      break;
    case TurbulenceRegime::Intermediate:
    case TurbulenceRegime::IntermediateLarge:  // 2 y_a - 2 + 2/(1 + y_a) = 1.96923 for y_a = 1.6
      dv2 = Vg2 * St * (2 * ya - 2 + 2 / (1 + ya));
      break;
    case TurbulenceRegime::Heavy:
      dv2 = Vg2 * 2 / (1 + St);
      break;
  }
  return std::sqrt(std::max(dv2, 0.0));
}

ImpactVelocity impact_velocity(const GasState& g, double R_cm, double phi, double rho1_g_cm3) {
  ImpactVelocity v{};
  v.R_cm = R_cm;
  v.m_g = aggregate_mass_g(R_cm, phi, rho1_g_cm3);
  v.St = stokes_number(g, R_cm, phi * rho1_g_cm3);
  v.dv_BM_cm_s = dv_brownian_cm_s(g.T_K, v.m_g, v.m_g);
  v.dv_t_cm_s = dv_turbulent_equal_cm_s(g, v.St);
  // Quadrature sum; radial drift and settling cancel for equal sizes (9.2).
  v.v_imp_cm_s = std::hypot(v.dv_BM_cm_s, v.dv_t_cm_s);
  return v;
}

double cutoff_radius_cm(const GasState& g, double phi, double rho1_g_cm3) {
  const double St_cut = g.cutoff == TurbulenceCutoff::Sharp ? g.St_eta : g.St_eta / g.y_a;
  return St_cut * 2 * g.Sigma_g_g_cm2 / (pi * phi * rho1_g_cm3);  // inverse of stokes_number
}

// ---- Maximum size (9.4) ----------------------------------------------------------------------

namespace {
double v_bounce_cm_s_at(double m_g, double m_v1_g) { return kCmPerM * v_bounce_m_s(m_g, m_v1_g); }

std::vector<double> log_grid(int points_per_decade) {
  const int decades = static_cast<int>(std::lround(std::log10(kRmax_cm / kRmin_cm)));
  std::vector<double> R(static_cast<std::size_t>(decades * points_per_decade + 1));
  for (std::size_t i = 0; i < R.size(); ++i) R[i] = kRmin_cm * std::pow(10.0, static_cast<double>(i) / points_per_decade);
  return R;
}
}  // namespace

MaxSize max_size(const GasState& g, double phi, double rho1_g_cm3, double m_v1_g, int points_per_decade) {
  MaxSize out;
  out.R_cut_cm = cutoff_radius_cm(g, phi, rho1_g_cm3);
  auto excess = [&](double R) {
    const ImpactVelocity v = impact_velocity(g, R, phi, rho1_g_cm3);
    return v.v_imp_cm_s - v_bounce_cm_s_at(v.m_g, m_v1_g);
  };
  auto finish = [&](double R) {
    const ImpactVelocity v = impact_velocity(g, R, phi, rho1_g_cm3);
    out.R_max_cm = R;
    out.v_imp_cm_s = v.v_imp_cm_s;
    out.v_bounce_cm_s = v_bounce_cm_s_at(v.m_g, m_v1_g);
  };
  const std::vector<double> R = log_grid(std::max(points_per_decade, 1));
  for (std::size_t i = 0; i < R.size(); ++i) {
    if (excess(R[i]) < 0) continue;
    if (i == 0) {
      out.status = MaxSizeStatus::BelowGrid;
      finish(R[0]);
      return out;
    }
    // Bisection in log R keeps hi on the bouncing side, so v_imp(R_max) >= v_bounce holds even
    // where the sharp cut-off makes v_imp jump.
    double lo = R[i - 1], hi = R[i];
    for (int it = 0; it < 200 && hi / lo - 1 > 1e-12; ++it) {
      const double mid = std::sqrt(lo * hi);
      (excess(mid) >= 0 ? hi : lo) = mid;
    }
    out.status = MaxSizeStatus::Found;
    finish(hi);
    return out;
  }
  out.status = MaxSizeStatus::AboveGrid;
  return out;
}

std::vector<CurvePoint> velocity_curve(const GasState& g, double phi, double rho1_g_cm3, double m_v1_g,
                                       int points_per_decade) {
  std::vector<CurvePoint> c;
  for (double R : log_grid(std::max(points_per_decade, 1))) {
    const ImpactVelocity v = impact_velocity(g, R, phi, rho1_g_cm3);
    const double vb = std::isfinite(m_v1_g) && m_v1_g > 0 ? v_bounce_cm_s_at(v.m_g, m_v1_g)
                                                         : std::numeric_limits<double>::quiet_NaN();
    c.push_back({v, vb});
  }
  return c;
}

}  // namespace dustagg::study
