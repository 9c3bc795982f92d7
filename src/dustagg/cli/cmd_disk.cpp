// `dustagg disk`: the disk application of docs/physics.md Section 9. Collision velocity of equal-sized
// aggregates (Brownian + Ormel & Cuzzi 2007) against the bouncing threshold v_bounce = (m/m_v1)^-3/4
// m/s, and the largest size that still sticks, per filling factor. See docs/disk.md.
#include <fmt/core.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "dustagg/cli/commands.hpp"
#include "dustagg/cli/common.hpp"
#include "dustagg/io/atomic_file.hpp"
#include "dustagg/io/input_error.hpp"
#include "dustagg/io/manifest.hpp"
#include "dustagg/study/disk.hpp"
#include "dustagg/study/thresholds.hpp"

namespace dustagg::cli {

namespace {

using namespace dustagg::study;
using nlohmann::json;

constexpr double kUmPerCm = 1e4;
constexpr double kCmPerM = 100.0;
constexpr double kCmPerAu = 1.495978707e13;
constexpr double kReferencePhi = 0.4;  // A18: the paper's single dashed v_imp curve
constexpr const char* kPlaceholderWarning =
    "the disk parameters are PLACEHOLDERS, not the IM Lup model of Ueda et al. 2024 (its values were not "
    "available): they only reproduce the paper's turbulence cut-off near R = 0.1 mm, so R_max values are "
    "illustrative (give the real ones with --disk FILE; docs/disk.md)";

struct Args {
  std::string disk_file, results_file, curve_csv, cutoff;
  std::vector<std::string> m_v1;
  std::vector<double> phi;
  int curve_ppd = 50;
  bool json = false;
  MaterialChoice material;
};

double parse_number(const std::string& s, const std::string& where) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v))
    throw InputError(where, "'" + s + "' is not a finite number");
  return v;
}

void check_phi(double phi, const std::string& where) {
  if (!(phi > 0 && phi < 1)) throw InputError(where, "filling factor must lie in (0, 1)");
}

void add_m_v1(std::map<double, double>& m, double phi, double m_g, const std::string& where) {
  check_phi(phi, where);
  if (!(m_g > 0)) throw InputError(where, "m_v1 must be positive (grams)");
  if (!m.emplace(phi, m_g).second) throw InputError(where, fmt::format("filling factor {} given twice", phi));
}

std::map<double, double> m_v1_from_pairs(const std::vector<std::string>& pairs) {
  std::map<double, double> m;
  for (const std::string& p : pairs) {
    const std::string where = "--m-v1 '" + p + "'";
    const auto eq = p.find('=');
    if (eq == std::string::npos) throw InputError(where, "expected PHI=MASS_G, e.g. 0.4=1.7e-8");
    add_m_v1(m, parse_number(p.substr(0, eq), where), parse_number(p.substr(eq + 1), where), where);
  }
  return m;
}

// Accepts {"m_v1_g": {"0.4": 1.7e-8, "0.45": null, ...}, ...}: other top-level keys are ignored,
// null marks a filling factor without a fitted m_v1 and is skipped with a note.
std::map<double, double> m_v1_from_results(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot open");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::parse_error& e) {
    throw InputError(path, std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object() || !j.contains("m_v1_g") || !j["m_v1_g"].is_object())
    throw InputError(path, "expected an object with an object field 'm_v1_g' ({\"0.4\": mass in grams, ...})");
  std::map<double, double> m;
  for (const auto& [key, val] : j["m_v1_g"].items()) {
    const std::string where = path + ": field 'm_v1_g." + key + "'";
    const double phi = parse_number(key, where);
    if (val.is_null()) {
      fmt::print(stderr, "dustagg: note: {}: no m_v1 for phi = {}; skipped\n", path, key);
      continue;
    }
    if (!val.is_number()) throw InputError(where, "must be a number (grams) or null");
    add_m_v1(m, phi, val.get<double>(), where);
  }
  return m;
}

struct PhiInput {
  double phi;
  double m_v1_g;  // NaN when unknown
  std::string source;
};

std::vector<PhiInput> resolve_phis(const Args& a, const std::map<double, double>& given, PhiPowerLaw& law) {
  std::vector<PhiPoint> pts;
  for (const auto& [phi, m] : given) pts.push_back({phi, m / kGramsPerKg});
  law = fit_m_v1_phi(pts);
  std::vector<double> phis = a.phi;
  if (phis.empty())
    for (const auto& [phi, m] : given) phis.push_back(phi);
  if (phis.empty()) throw InputError("--phi", "no filling factor: give --m-v1, --results or --phi");
  std::vector<PhiInput> out;
  for (double phi : phis) {
    check_phi(phi, "--phi");
    if (auto it = given.find(phi); it != given.end()) out.push_back({phi, it->second, "given"});
    else if (law.ok()) out.push_back({phi, law.m_v1_kg(phi) * kGramsPerKg, "power_law_fit"});  // 9.4 extrapolation
    else if (given.empty()) out.push_back({phi, std::nan(""), "none"});
    else throw InputError("--phi", fmt::format("no m_v1 for phi = {} and fewer than two values to fit m_v1(phi)", phi));
  }
  return out;
}

json disk_json(const DiskParams& d, const GasState& g, const std::string& file) {
  return {{"name", d.name}, {"file", file.empty() ? "(built-in IM Lup placeholder)" : file},
          {"M_star_Msun", d.M_star_Msun}, {"r_au", d.r_au}, {"T_K", d.T_K}, {"Sigma_g_g_cm2", d.Sigma_g_g_cm2},
          {"alpha", d.alpha}, {"mu", d.mu}, {"sigma_H2_cm2", d.sigma_H2_cm2}, {"vg2_factor", d.vg2_factor},
          {"y_a", d.y_a}, {"cutoff", to_string(d.cutoff)},
          {"gas", {{"c_s_m_s", g.c_s_cm_s / kCmPerM}, {"Omega_K_s", g.Omega_K_s}, {"H_au", g.H_cm / kCmPerAu},
                   {"rho_g_g_cm3", g.rho_g_g_cm3}, {"lambda_mfp_cm", g.lambda_mfp_cm}, {"V_g_m_s", g.V_g_cm_s / kCmPerM},
                   {"Re", g.Re}, {"St_eta", g.St_eta}}}};
}

json max_size_json(const MaxSize& s) {
  const bool found = s.status != MaxSizeStatus::AboveGrid;
  return {{"status", to_string(s.status)}, {"R_cut_um", s.R_cut_cm * kUmPerCm},
          {"R_max_um", found ? json(s.R_max_cm * kUmPerCm) : json(nullptr)},
          {"v_imp_at_R_max_m_s", found ? json(s.v_imp_cm_s / kCmPerM) : json(nullptr)},
          {"v_bounce_at_R_max_m_s", found ? json(s.v_bounce_cm_s / kCmPerM) : json(nullptr)}};
}

json curve_json(const std::vector<CurvePoint>& c) {
  json j = {{"R_um", json::array()}, {"m_g", json::array()}, {"St", json::array()}, {"v_BM_m_s", json::array()},
            {"v_t_m_s", json::array()}, {"v_imp_m_s", json::array()}, {"v_bounce_m_s", json::array()}};
  for (const CurvePoint& p : c) {
    j["R_um"].push_back(p.v.R_cm * kUmPerCm);
    j["m_g"].push_back(p.v.m_g);
    j["St"].push_back(p.v.St);
    j["v_BM_m_s"].push_back(p.v.dv_BM_cm_s / kCmPerM);
    j["v_t_m_s"].push_back(p.v.dv_t_cm_s / kCmPerM);
    j["v_imp_m_s"].push_back(p.v.v_imp_cm_s / kCmPerM);
    j["v_bounce_m_s"].push_back(std::isfinite(p.v_bounce_cm_s) ? json(p.v_bounce_cm_s / kCmPerM) : json(nullptr));
  }
  return j;
}

struct PhiResult {
  PhiInput in;
  MaxSize main, alt;  // selected cut-off form, and the other one (9.3: "report both")
  bool have_m_v1;
  std::vector<CurvePoint> curve;
};

std::string csv_number(double x) { return std::isfinite(x) ? fmt::format("{:.8e}", x) : ""; }

void write_curve_csv(const std::string& path, const std::vector<PhiResult>& rs, const std::vector<CurvePoint>& ref) {
  std::ostringstream o;
  o << "phi,R_um,m_g,St,v_BM_m_s,v_t_m_s,v_imp_m_s,v_bounce_m_s,v_imp_ref_m_s\n";
  for (const PhiResult& r : rs)
    for (std::size_t i = 0; i < r.curve.size(); ++i) {
      const CurvePoint& p = r.curve[i];
      o << r.in.phi << ',' << csv_number(p.v.R_cm * kUmPerCm) << ',' << csv_number(p.v.m_g) << ',' << csv_number(p.v.St)
        << ',' << csv_number(p.v.dv_BM_cm_s / kCmPerM) << ',' << csv_number(p.v.dv_t_cm_s / kCmPerM) << ','
        << csv_number(p.v.v_imp_cm_s / kCmPerM) << ',' << csv_number(p.v_bounce_cm_s / kCmPerM) << ','
        << csv_number(ref[i].v.v_imp_cm_s / kCmPerM) << '\n';
    }
  write_text_atomically(path, o.str());
}

std::string r_max_text(const MaxSize& s, bool have) {
  if (!have) return "-";
  if (s.status == MaxSizeStatus::AboveGrid) return ">1e4";
  return fmt::format("{}{:.2f}", s.status == MaxSizeStatus::BelowGrid ? "<=" : "", s.R_max_cm * kUmPerCm);
}

std::string v_text(const MaxSize& s, bool have) {
  return have && s.status != MaxSizeStatus::AboveGrid ? fmt::format("{:.4f}", s.v_imp_cm_s / kCmPerM) : "-";
}

void print_table(const DiskParams& d, const GasState& g, const std::vector<PhiResult>& rs, const PhiPowerLaw& law) {
  if (d.placeholder) fmt::print("*** PLACEHOLDER DISK: {} ***\n", kPlaceholderWarning);
  fmt::print("disk {}: M_* = {} Msun, r = {} au, T = {} K, Sigma_g = {} g/cm2, alpha = {}\n", d.name, d.M_star_Msun,
             d.r_au, d.T_K, d.Sigma_g_g_cm2, d.alpha);
  fmt::print("gas: c_s = {:.1f} m/s, H = {:.3f} au, rho_g = {:.3e} g/cm3, lambda_mfp = {:.3e} cm, V_g = {:.2f} m/s, "
             "Re = {:.3e}, St_eta = {:.3e}\n",
             g.c_s_cm_s / kCmPerM, g.H_cm / kCmPerAu, g.rho_g_g_cm3, g.lambda_mfp_cm, g.V_g_cm_s / kCmPerM, g.Re,
             g.St_eta);
  fmt::print("turbulence: Ormel & Cuzzi 2007, {} cut-off, V_g^2 = {} alpha c_s^2, y_a = {}\n", to_string(d.cutoff),
             d.vg2_factor, d.y_a);
  if (law.ok())
    fmt::print("m_v1(phi) fit: log10 m_v1[g] = {:.4f} + {:.4f} log10 phi ({} points)\n", law.c_log10_kg + 3, law.k, law.n);
  const char* other = to_string(d.cutoff == TurbulenceCutoff::Sharp ? TurbulenceCutoff::Continuous : TurbulenceCutoff::Sharp);
  fmt::print("{:>6} {:>11} {:>13} | {:>10} {:>10} {:>14} | {} cut-off: {:>9} {:>10} {:>14}\n", "phi", "m_v1[g]", "source",
             "R_cut[um]", "R_max[um]", "v_imp(R_max)", other, "R_cut[um]", "R_max[um]", "v_imp(R_max)");
  for (const PhiResult& r : rs) {
    fmt::print("{:>6} {:>11} {:>13} | {:>10.2f} {:>10} {:>14} | {:{}} {:>9.2f} {:>10} {:>14}\n", r.in.phi,
               r.have_m_v1 ? fmt::format("{:.4e}", r.in.m_v1_g) : "-", r.in.source, r.main.R_cut_cm * kUmPerCm,
               r_max_text(r.main, r.have_m_v1), v_text(r.main, r.have_m_v1), "", std::string(other).size() + 9,
               r.alt.R_cut_cm * kUmPerCm, r_max_text(r.alt, r.have_m_v1), v_text(r.alt, r.have_m_v1));
  }
  fmt::print("velocities in m/s; R_max: smallest R with v_imp >= v_bounce (docs/physics.md 9.4)\n");
}

json result_json(const PhiResult& r, const char* cutoff, const char* alt_cutoff) {
  auto sizes = [&](const MaxSize& s, const char* c) {
    json j = max_size_json(s);
    j["cutoff"] = c;
    if (!r.have_m_v1)
      for (const char* k : {"R_max_um", "v_imp_at_R_max_m_s", "v_bounce_at_R_max_m_s"}) j[k] = nullptr;
    if (!r.have_m_v1) j["status"] = "no_m_v1";
    return j;
  };
  json j = {{"phi", r.in.phi}, {"m_v1_g", r.have_m_v1 ? json(r.in.m_v1_g) : json(nullptr)}, {"m_v1_source", r.in.source}};
  j.update(sizes(r.main, cutoff));
  j["alternate_cutoff"] = sizes(r.alt, alt_cutoff);
  j["curve"] = curve_json(r.curve);
  return j;
}

void run_disk(const Args& a) {
  DiskParams d = a.disk_file.empty() ? DiskParams::imlup_placeholder() : read_disk_file(a.disk_file);
  if (!a.cutoff.empty()) d.cutoff = a.cutoff == "sharp" ? TurbulenceCutoff::Sharp : TurbulenceCutoff::Continuous;
  if (a.curve_ppd < 1) throw InputError("--curve-points-per-decade", "must be at least 1");
  const Material mat = a.material.resolve();
  const double rho1_g_cm3 = mat.rho_kg_m3 * 1e-3;
  const std::map<double, double> given =
      a.results_file.empty() ? m_v1_from_pairs(a.m_v1) : m_v1_from_results(a.results_file);
  PhiPowerLaw law;
  const std::vector<PhiInput> phis = resolve_phis(a, given, law);
  if (d.placeholder) fmt::print(stderr, "dustagg: warning: {}\n", kPlaceholderWarning);

  DiskParams d_alt = d;
  d_alt.cutoff = d.cutoff == TurbulenceCutoff::Sharp ? TurbulenceCutoff::Continuous : TurbulenceCutoff::Sharp;
  const GasState g = gas_state(d), g_alt = gas_state(d_alt);
  std::vector<PhiResult> rs;
  for (const PhiInput& p : phis) {
    PhiResult r{p, {}, {}, std::isfinite(p.m_v1_g), velocity_curve(g, p.phi, rho1_g_cm3, p.m_v1_g, a.curve_ppd)};
    if (r.have_m_v1) {
      r.main = max_size(g, p.phi, rho1_g_cm3, p.m_v1_g);
      r.alt = max_size(g_alt, p.phi, rho1_g_cm3, p.m_v1_g);
    } else {  // no bouncing law: only the cut-off radius is meaningful
      r.main.R_cut_cm = cutoff_radius_cm(g, p.phi, rho1_g_cm3);
      r.alt.R_cut_cm = cutoff_radius_cm(g_alt, p.phi, rho1_g_cm3);
    }
    rs.push_back(std::move(r));
  }
  const std::vector<CurvePoint> ref = velocity_curve(g, kReferencePhi, rho1_g_cm3, std::nan(""), a.curve_ppd);
  if (!a.curve_csv.empty()) write_curve_csv(a.curve_csv, rs, ref);
  if (!a.json) { print_table(d, g, rs, law); return; }

  json out = {{"placeholder_disk", d.placeholder}, {"disk", disk_json(d, g, a.disk_file)},
              {"material", {{"name", mat.name}, {"rho1_g_cm3", rho1_g_cm3}}},
              {"bounce_law", "v_bounce = (m / m_v1)^(-3/4) m/s, m = (4 pi/3) R^3 phi rho1 (docs/physics.md 8.3, 9.1)"},
              {"v_imp", "sqrt(dv_BM^2 + dv_t^2), equal sizes, Ormel & Cuzzi 2007 (docs/physics.md 9.2)"},
              {"results", json::array()}};
  if (d.placeholder) out["warning"] = kPlaceholderWarning;
  if (law.ok()) out["m_v1_phi_fit"] = {{"k", law.k}, {"k_err", law.k_err}, {"c_log10_g", law.c_log10_kg + 3}, {"n", law.n}};
  for (const PhiResult& r : rs) out["results"].push_back(result_json(r, to_string(d.cutoff), to_string(d_alt.cutoff)));
  json rc = curve_json(ref);
  out["reference_curve"] = {{"phi", kReferencePhi}, {"R_um", rc["R_um"]}, {"v_imp_m_s", rc["v_imp_m_s"]}};
  out["code"] = code_json();
  out["command"] = command_line();
  fmt::print("{}\n", out.dump(2));
}

}  // namespace

void add_disk_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("disk", "maximum aggregate size in a disk: v_imp (Brownian + Ormel & Cuzzi 2007) "
                                         "against the bouncing threshold (docs/physics.md 9)");
  auto a = std::make_shared<Args>();
  cmd->add_option("--disk", a->disk_file, "disk parameters (TOML, see docs/disk.md); default: the IM Lup placeholder");
  auto* mv = cmd->add_option("--m-v1", a->m_v1, "PHI=MASS_G: m_v1 in grams for a filling factor (repeatable)")
                 ->delimiter(',');
  auto* res = cmd->add_option("--results", a->results_file, "study results JSON with {\"m_v1_g\": {\"0.4\": ...}}");
  mv->excludes(res);
  cmd->add_option("--phi", a->phi, "filling factors (comma separated); default: those with m_v1. Others use the "
                                   "fitted m_v1(phi) power law")->delimiter(',');
  cmd->add_option("--cutoff", a->cutoff, "override the disk file's cut-off form")->check(CLI::IsMember({"continuous", "sharp"}));
  cmd->add_option("--curve-csv", a->curve_csv, "write the (R, v_imp, v_bounce) curves as CSV");
  cmd->add_option("--curve-points-per-decade", a->curve_ppd, "points per decade of R in the curves")->capture_default_str();
  cmd->add_flag("--json", a->json, "print one JSON object");
  a->material.add_to(*cmd);
  cmd->callback([a] { run_disk(*a); });
}

}  // namespace dustagg::cli
