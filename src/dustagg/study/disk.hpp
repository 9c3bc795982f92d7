#pragma once
// The disk application (docs/physics.md Section 9): gas of a protoplanetary disk at one radius, the
// collision velocity of aggregates (Brownian motion + Ormel & Cuzzi 2007 turbulence), and the
// largest aggregate that still sticks, v_imp(R) < v_bounce(m(R)).
//
// cgs inside and at this interface, as the spec writes Section 9: names carry the unit (_cm,
// _g, _cm_s, _s). The CLI converts to um and m/s for output.
#include <string>
#include <vector>

namespace dustagg::study {

// A16: the continuous form follows dustpy's regimes including OC07 eq. 16 just above the
// cut-off; the sharp form jumps from the tightly coupled to the intermediate regime at t_s = t_eta.
enum class TurbulenceCutoff { Continuous, Sharp };
const char* to_string(TurbulenceCutoff c);

struct DiskParams {
  std::string name = "IM Lup, 30 au (placeholder)";
  double M_star_Msun = 1.1;
  double r_au = 30.0;
  double T_K = 25.0;
  double Sigma_g_g_cm2 = 80.0;
  double alpha = 3e-3;
  double mu = 2.34;                // mean molecular weight
  double sigma_H2_cm2 = 2e-15;     // H2 collision cross-section (dustpy)
  double vg2_factor = 1.0;         // V_g^2 = vg2_factor alpha c_s^2: 1 (OC07) or 1.5 (dustpy) (A16)
  double y_a = 1.6;                // OC07 St* = y_a St
  TurbulenceCutoff cutoff = TurbulenceCutoff::Continuous;
  // A17: the IM Lup values of Ueda et al. 2024 were not available; these defaults only satisfy
  // Sigma_g / alpha ~ 2.6e4 g cm^-2 (R_cut ~ 0.1 mm). Output must say so while this is true.
  bool placeholder = true;

  static DiskParams imlup_placeholder() { return {}; }
};

// Whether p has the placeholder's physical values (so the output is flagged even if a copied file
// dropped the flag).
bool has_placeholder_values(const DiskParams& p);

// Reads a disk TOML file (keys carry units; see docs/disk.md). Throws InputError naming the file
// and the key for unknown, missing, non-numeric, non-positive or non-finite values.
DiskParams read_disk_file(const std::string& path);
DiskParams parse_disk_text(const std::string& toml_text, const std::string& where);

// Gas quantities at the midplane (docs/physics.md 9.2).
struct GasState {
  double c_s_cm_s;        // sqrt(k_B T / mu m_H)
  double Omega_K_s;       // sqrt(G M_* / r^3), 1/s
  double H_cm;            // c_s / Omega_K
  double rho_g_g_cm3;     // Sigma_g / (sqrt(2 pi) H)
  double lambda_mfp_cm;   // mu m_H / (rho_g sigma_H2)
  double V_g_cm_s;        // large-eddy velocity, V_g^2 = vg2_factor alpha c_s^2
  double Re;              // alpha Sigma_g sigma_H2 / (2 mu m_H)
  double St_eta;          // s = Re^-1/2 = t_eta / t_L
  double y_a;
  double Sigma_g_g_cm2;
  double T_K;
  TurbulenceCutoff cutoff;
};
GasState gas_state(const DiskParams& p);

// m = (4 pi / 3) R^3 phi rho1 for a compact aggregate (9.1).
double aggregate_mass_g(double R_cm, double phi, double rho1_g_cm3);
// Epstein drag, St = t_s Omega_K = (pi/2) rho_int R / Sigma_g with rho_int = phi rho1 (9.2).
double stokes_number(const GasState& g, double R_cm, double rho_int_g_cm3);
// Epstein holds for R < (9/4) lambda_mfp.
bool epstein_valid(const GasState& g, double R_cm);

// sqrt(8 k_B T (m_a + m_b) / (pi m_a m_b)) (9.2).
double dv_brownian_cm_s(double T_K, double m_a_g, double m_b_g);

// Which OC07 closed form applies (dustpy's regime boundaries in units of t_eta and t_L).
enum class TurbulenceRegime { TightlyCoupled, SmallSt, Eq16, Intermediate, IntermediateLarge, Heavy };
const char* to_string(TurbulenceRegime r);
TurbulenceRegime turbulence_regime(const GasState& g, double St1);

// Ormel & Cuzzi 2007 relative velocity for any pair (the order of St_a, St_b does not matter).
double dv_turbulent_cm_s(const GasState& g, double St_a, double St_b);
// The equal-size specialisation (9.2): zero up to the cut-off St = s / y_a (continuous form).
double dv_turbulent_equal_cm_s(const GasState& g, double St);

// Equal-size aggregates of radius R and filling factor phi.
struct ImpactVelocity {
  double R_cm, m_g, St, dv_BM_cm_s, dv_t_cm_s, v_imp_cm_s;
};
// v_imp = sqrt(dv_BM^2 + dv_t^2) (9.2, quadrature sum).
ImpactVelocity impact_velocity(const GasState& g, double R_cm, double phi, double rho1_g_cm3);

// Radius where turbulence starts to drive collisions: St = s / y_a (continuous), St = s (sharp).
double cutoff_radius_cm(const GasState& g, double phi, double rho1_g_cm3);

inline constexpr double kRmin_cm = 1e-4;  // 1 um
inline constexpr double kRmax_cm = 1.0;   // 1 cm

enum class MaxSizeStatus { Found, BelowGrid, AboveGrid };
const char* to_string(MaxSizeStatus s);

struct MaxSize {
  MaxSizeStatus status = MaxSizeStatus::AboveGrid;
  double R_max_cm = 0;           // smallest R with v_imp >= v_bounce (9.4); kRmin_cm if BelowGrid
  double v_imp_cm_s = 0;         // at R_max
  double v_bounce_cm_s = 0;      // at R_max
  double R_cut_cm = 0;
};

// Scans the log grid [1 um, 1 cm] at points_per_decade (>= 1000, docs/physics.md 9.4) for the first R
// with v_imp(R) >= v_bounce(m(R)) = (m / m_v1)^-3/4 m/s, then bisects to rel 1e-12 in R.
MaxSize max_size(const GasState& g, double phi, double rho1_g_cm3, double m_v1_g, int points_per_decade = 1000);

struct CurvePoint {
  ImpactVelocity v;
  double v_bounce_cm_s;  // NaN when no m_v1 is known
};
// v_imp and v_bounce on a log grid [1 um, 1 cm] for plotting.
std::vector<CurvePoint> velocity_curve(const GasState& g, double phi, double rho1_g_cm3, double m_v1_g,
                                       int points_per_decade);

}  // namespace dustagg::study
