// docs/physics.md Section 10 item 20 (Ormel & Cuzzi 2007 equal-size limits, Brownian motion, the
// placeholder disk's cut-off) and the rest of Section 9: gas, maximum size, disk files.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "dustagg/io/input_error.hpp"
#include "dustagg/study/disk.hpp"
#include "dustagg/study/thresholds.hpp"

namespace {

using namespace dustagg::study;

constexpr double um = 1e-4;  // cm
constexpr double rho1 = 1.0;  // g/cm^3, ice (Table 1)

GasState placeholder_gas(TurbulenceCutoff c = TurbulenceCutoff::Continuous) {
  DiskParams p = DiskParams::imlup_placeholder();
  p.cutoff = c;
  return gas_state(p);
}

double vg2(const GasState& g) { return g.V_g_cm_s * g.V_g_cm_s; }

TEST(DiskGas, PlaceholderValues) {
  const GasState g = placeholder_gas();
  EXPECT_NEAR(g.c_s_cm_s / 100, 297, 0.5);  // 9.3 table
  EXPECT_NEAR(g.Re, 6.1e7, 0.05e7);          // 9.3
  EXPECT_NEAR(g.St_eta, 1.28e-4, 0.005e-4);
  EXPECT_NEAR(g.V_g_cm_s * g.V_g_cm_s, 3e-3 * g.c_s_cm_s * g.c_s_cm_s, 1e-6 * vg2(g));  // vg2_factor 1 (A16)
  EXPECT_GT(g.lambda_mfp_cm, 1e2);  // "lambda ~ 10^3 cm, so Epstein always holds" (9.2)
  EXPECT_TRUE(epstein_valid(g, 1.0));
  EXPECT_TRUE(DiskParams::imlup_placeholder().placeholder);
  EXPECT_TRUE(has_placeholder_values(DiskParams::imlup_placeholder()));
}

TEST(DiskGas, StokesNumberEpstein) {
  const GasState g = placeholder_gas();
  // St = (pi/2) rho_int R / Sigma_g.
  EXPECT_NEAR(stokes_number(g, 100 * um, 0.4), std::numbers::pi / 2 * 0.4 * 0.01 / 80, 1e-18);
}

TEST(OrmelCuzzi, EqualSizesZeroBelowCutoff) {
  const GasState g = placeholder_gas();
  const double s = g.St_eta;
  for (double St : {1e-3 * s, 0.1 * s, 0.2 * s, 0.5 * s, s / 1.6}) {
    EXPECT_EQ(dv_turbulent_equal_cm_s(g, St), 0.0) << "St/s = " << St / s;
    EXPECT_EQ(dv_turbulent_cm_s(g, St, St), 0.0) << "St/s = " << St / s;
  }
  EXPECT_GT(dv_turbulent_equal_cm_s(g, s / 1.6 * (1 + 1e-6)), 0.0);
}

TEST(OrmelCuzzi, EqualSizesIntermediateAndCutoffSlope) {
  const GasState g = placeholder_gas();
  const double s = g.St_eta;
  for (double St : {5 * s, 10 * s, 1e-2, 0.1, 0.19}) {
    const double dv = dv_turbulent_equal_cm_s(g, St);
    EXPECT_NEAR(dv * dv / (vg2(g) * St), 1.96923, 1e-5) << "St = " << St;
  }
  // Continuous rise from the cut-off with slope 2.727 V_g^2 per unit St (9.2).
  const double St0 = s / 1.6, dSt = 1e-6 * St0;
  const double dv = dv_turbulent_equal_cm_s(g, St0 + dSt);
  EXPECT_NEAR(dv * dv / (vg2(g) * dSt), 2.727, 1e-3);
  // The piecewise form mismatches by 1.7% at St = 5 s (9.2).
  const double below = dv_turbulent_equal_cm_s(g, 5 * s * (1 - 1e-12)), above = dv_turbulent_equal_cm_s(g, 5 * s);
  EXPECT_NEAR(above / below - 1, 0.017, 0.001);
}

TEST(OrmelCuzzi, GeneralFormReducesToEqualSizes) {
  for (TurbulenceCutoff c : {TurbulenceCutoff::Continuous, TurbulenceCutoff::Sharp}) {
    const GasState g = placeholder_gas(c);
    for (double St : {1e-6, 1e-5, 5e-5, 1e-4, 2e-4, 6e-4, 1e-3, 0.05, 0.3, 0.9, 1.0, 3.0, 30.0}) {
      EXPECT_NEAR(dv_turbulent_cm_s(g, St, St), dv_turbulent_equal_cm_s(g, St), 1e-9 * g.V_g_cm_s)
          << to_string(c) << " St = " << St << " regime " << to_string(turbulence_regime(g, St));
    }
  }
}

TEST(OrmelCuzzi, GeneralFormLimits) {
  const GasState g = placeholder_gas();
  const double s = g.St_eta;
  // Tightly coupled: Re^1/2 (St1 - St2)^2 V_g^2; symmetric in its arguments.
  const double a = dv_turbulent_cm_s(g, 0.1 * s, 0.01 * s);
  EXPECT_NEAR(a * a, vg2(g) * (0.09 * s) * (0.09 * s) / s, 1e-12 * vg2(g) * s);
  EXPECT_DOUBLE_EQ(a, dv_turbulent_cm_s(g, 0.01 * s, 0.1 * s));
  // Intermediate with St2 -> 0: 2 y_a - 1 + 2/(1 + y_a).
  const double b = dv_turbulent_cm_s(g, 0.01, 0.0);
  EXPECT_NEAR(b * b / (vg2(g) * 0.01), 3.2 - 1 + 2 / 2.6, 1e-12);
  // Heavy: 1/(1 + St1) + 1/(1 + St2).
  const double c = dv_turbulent_cm_s(g, 10.0, 2.0);
  EXPECT_NEAR(c * c / vg2(g), 1.0 / 11 + 1.0 / 3, 1e-12);
  // The continuous form is continuous at the cut-off St1 = s/y_a for unequal sizes too. (At
  // St1 = 0.2 s, the tightly coupled / small-St boundary, it is not: ~20% in dv^2 for St2 = 0.3 St1.)
  const double edge = s / 1.6;
  const double lo = dv_turbulent_cm_s(g, edge * (1 - 1e-9), 0.3 * edge), hi = dv_turbulent_cm_s(g, edge, 0.3 * edge);
  EXPECT_NEAR(lo / hi, 1.0, 1e-6);
}

TEST(Brownian, HundredMicronAggregate) {
  const double m = aggregate_mass_g(100 * um, 0.4, rho1);
  EXPECT_NEAR(m, 1.676e-6, 0.0005e-6);  // 9.1
  EXPECT_NEAR(dv_brownian_cm_s(25.0, m, m), 1.02e-4, 0.005e-4);  // item 20
  // Equal masses: sqrt(16 k_B T / (pi m)).
  EXPECT_NEAR(dv_brownian_cm_s(25.0, m, m), std::sqrt(16 * 1.380649e-16 * 25 / (std::numbers::pi * m)), 1e-15);
  // 9.1: the paper's example, with the m_v1 it implies (see test_thresholds).
  EXPECT_NEAR(v_bounce_m_s(m, 1.676e-8), 0.0316, 5e-5);
}

TEST(DiskApplication, PlaceholderCutoffRadius) {
  const GasState g = placeholder_gas();
  EXPECT_NEAR(cutoff_radius_cm(g, 0.4, rho1) / um, 102, 0.5);  // item 20
  // R_cut is where St = s / y_a, and scales as 1/phi (9.3).
  EXPECT_NEAR(stokes_number(g, cutoff_radius_cm(g, 0.4, rho1), 0.4), g.St_eta / 1.6, 1e-15);
  EXPECT_NEAR(cutoff_radius_cm(g, 0.5, rho1) / cutoff_radius_cm(g, 0.4, rho1), 0.8, 1e-12);
  // The sharp form's cut-off sits at t_s = t_eta, y_a times further out.
  EXPECT_NEAR(cutoff_radius_cm(placeholder_gas(TurbulenceCutoff::Sharp), 0.4, rho1) / cutoff_radius_cm(g, 0.4, rho1),
              1.6, 1e-12);
}

TEST(DiskApplication, ImpactVelocityProfile) {
  // 9.3, placeholder disk, phi = 0.4: 0.044, 0.10, 0.23, 0.43, 0.64 m/s at 105, 120, 200, 500, 1000 um.
  const GasState g = placeholder_gas();
  const struct { double R_um, v_m_s, tol; } table[] = {
      {105, 0.044, 0.0005}, {120, 0.10, 0.005}, {200, 0.23, 0.005}, {500, 0.43, 0.005}, {1000, 0.64, 0.005}};
  for (const auto& t : table)
    EXPECT_NEAR(impact_velocity(g, t.R_um * um, 0.4, rho1).v_imp_cm_s / 100, t.v_m_s, t.tol) << t.R_um << " um";
  // Below the cut-off only Brownian motion remains (~1e-6 m/s).
  const ImpactVelocity below = impact_velocity(g, 100 * um, 0.4, rho1);
  EXPECT_EQ(below.dv_t_cm_s, 0.0);
  EXPECT_NEAR(below.v_imp_cm_s, below.dv_BM_cm_s, 0.0);
  // The sharp form jumps to ~1.4 v_eta = 1.4 V_g s^1/2 at t_s = t_eta (9.3 note).
  const GasState sh = placeholder_gas(TurbulenceCutoff::Sharp);
  const double R_sharp = cutoff_radius_cm(sh, 0.4, rho1);
  EXPECT_EQ(impact_velocity(sh, R_sharp * (1 - 1e-9), 0.4, rho1).dv_t_cm_s, 0.0);
  EXPECT_NEAR(impact_velocity(sh, R_sharp * (1 + 1e-12), 0.4, rho1).dv_t_cm_s / (sh.V_g_cm_s * std::sqrt(sh.St_eta)),
              std::sqrt(1.96923), 1e-5);
}

TEST(DiskApplication, MaximumSize) {
  const GasState g = placeholder_gas();
  // With the m_v1 implied by 9.1 (1.676e-8 g): v_bounce(100 um) = 0.0316 m/s while v_imp(105 um)
  // = 0.044 m/s, so R_max lies just above the cut-off.
  const MaxSize r = max_size(g, 0.4, rho1, 1.676e-8);
  ASSERT_EQ(r.status, MaxSizeStatus::Found);
  EXPECT_GT(r.R_max_cm, r.R_cut_cm);
  EXPECT_LT(r.R_max_cm, 105 * um);
  EXPECT_GE(r.v_imp_cm_s, r.v_bounce_cm_s);
  EXPECT_NEAR(r.v_imp_cm_s / r.v_bounce_cm_s, 1.0, 1e-8);  // continuous: the curves cross
  const ImpactVelocity just_below = impact_velocity(g, r.R_max_cm * (1 - 1e-9), 0.4, rho1);
  EXPECT_LT(just_below.v_imp_cm_s, 100 * v_bounce_m_s(just_below.m_g, 1.676e-8));
  // A larger m_v1 lets aggregates grow further; the sharp form stops them at its jump.
  EXPECT_GT(max_size(g, 0.4, rho1, 1e-6).R_max_cm, r.R_max_cm);
  const GasState sh = placeholder_gas(TurbulenceCutoff::Sharp);
  const MaxSize rs = max_size(sh, 0.4, rho1, 1.676e-8);
  EXPECT_NEAR(rs.R_max_cm / rs.R_cut_cm, 1.0, 1e-9);
  // Off the grid either way.
  EXPECT_EQ(max_size(g, 0.4, rho1, 1e-40).status, MaxSizeStatus::BelowGrid);
  EXPECT_EQ(max_size(g, 0.4, rho1, 1e6).status, MaxSizeStatus::AboveGrid);
}

TEST(DiskApplication, CurveGrid) {
  const std::vector<CurvePoint> c = velocity_curve(placeholder_gas(), 0.4, rho1, 1.676e-8, 10);
  ASSERT_EQ(c.size(), 41u);
  EXPECT_NEAR(c.front().v.R_cm, 1e-4, 1e-16);
  EXPECT_NEAR(c.back().v.R_cm, 1.0, 1e-12);
  EXPECT_TRUE(std::isnan(velocity_curve(placeholder_gas(), 0.4, rho1, kNaN, 10)[3].v_bounce_cm_s));
}

TEST(DiskFile, PlaceholderFileMatchesBuiltIn) {
  const DiskParams f = read_disk_file(std::string(DUSTAGG_SOURCE_DIR) + "/studies/disk_imlup_placeholder.toml");
  const DiskParams b = DiskParams::imlup_placeholder();
  EXPECT_TRUE(f.placeholder);
  EXPECT_EQ(f.M_star_Msun, b.M_star_Msun);
  EXPECT_EQ(f.r_au, b.r_au);
  EXPECT_EQ(f.T_K, b.T_K);
  EXPECT_EQ(f.Sigma_g_g_cm2, b.Sigma_g_g_cm2);
  EXPECT_EQ(f.alpha, b.alpha);
  EXPECT_EQ(f.mu, b.mu);
  EXPECT_EQ(f.sigma_H2_cm2, b.sigma_H2_cm2);
  EXPECT_EQ(f.vg2_factor, b.vg2_factor);
  EXPECT_EQ(f.y_a, b.y_a);
  EXPECT_EQ(f.cutoff, b.cutoff);
}

TEST(DiskFile, ParsesAndFlags) {
  const std::string real = "M_star_Msun = 1\nr_au = 30\nT_K = 20\nSigma_g_g_cm2 = 27\nalpha = 1e-3\n";
  const DiskParams p = parse_disk_text(real + "cutoff = \"sharp\"\nvg2_factor = 1.5\n", "t.toml");
  EXPECT_FALSE(p.placeholder);
  EXPECT_EQ(p.cutoff, TurbulenceCutoff::Sharp);
  EXPECT_EQ(p.vg2_factor, 1.5);
  EXPECT_EQ(p.T_K, 20.0);
  EXPECT_TRUE(parse_disk_text(real + "placeholder = true\n", "t.toml").placeholder);
  EXPECT_TRUE(parse_disk_text("[disk]\n" + real, "t.toml").M_star_Msun == 1.0);
  // The placeholder's values stay flagged even without the flag (A17).
  const std::string ph = "M_star_Msun = 1.1\nr_au = 30\nT_K = 25\nSigma_g_g_cm2 = 80\nalpha = 3e-3\n";
  EXPECT_TRUE(parse_disk_text(ph + "placeholder = false\n", "t.toml").placeholder);
}

std::string error_of(const std::string& text) {
  try {
    parse_disk_text(text, "bad.toml");
  } catch (const dustagg::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(DiskFile, BadInputNamesFileAndKey) {
  const std::string base = "M_star_Msun = 1.1\nr_au = 30\nT_K = 25\nSigma_g_g_cm2 = 80\n";
  EXPECT_EQ(error_of(base), "bad.toml: missing field 'alpha'");
  EXPECT_NE(error_of(base + "alpha = 3e-3\nalfa = 1\n").find("bad.toml: field 'alfa': unknown key"), std::string::npos);
  EXPECT_EQ(error_of(base + "alpha = -3e-3\n"), "bad.toml: field 'alpha': must be positive");
  EXPECT_EQ(error_of(base + "alpha = \"small\"\n"), "bad.toml: field 'alpha': must be a number");
  EXPECT_EQ(error_of(base + "alpha = nan\n"), "bad.toml: field 'alpha': must be finite");
  EXPECT_NE(error_of(base + "alpha = 3e-3\ncutoff = \"soft\"\n").find("field 'cutoff': unknown value"), std::string::npos);
  EXPECT_EQ(error_of(base + "alpha = 3e-3\nplaceholder = 1\n"), "bad.toml: field 'placeholder': must be true or false");
  EXPECT_NE(error_of("alpha = [").find("bad.toml:1: not valid TOML"), std::string::npos);
}

}  // namespace
