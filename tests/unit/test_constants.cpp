// docs/physics.md Section 10 item 1: every entry of the Section 1.2 table (SI and code units), rel 1e-6.
//
// The table prints most values to six significant digits, a few to fewer (e.g. k_n = 55.42 N/m,
// F_roll = 0.0320 F_c). A printed value cannot be matched closer than half a unit of its last digit,
// so the tolerance is max(1e-6 |ref|, half a unit in the last printed digit): 1e-6 wherever the
// table is precise enough to carry it, the table's own precision where it is not.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <numbers>
#include <string>

#include "dustagg/physics/jkr.hpp"
#include "dustagg/physics/material.hpp"

namespace {

using dustagg::Material;
using dustagg::MaterialConstants;

// Half a unit in the last digit of a printed decimal ("1.23712e-8", "0.0320", "55.42").
double half_unit_last_digit(const std::string& printed) {
  const auto e = printed.find_first_of("eE");
  const std::string mant = printed.substr(0, e);
  const int exponent = e == std::string::npos ? 0 : std::atoi(printed.c_str() + e + 1);
  const auto dot = mant.find('.');
  const int decimals = dot == std::string::npos ? 0 : static_cast<int>(mant.size() - dot - 1);
  return 0.5 * std::pow(10.0, exponent - decimals);
}

void expect_table(double actual, const std::string& printed, const char* what) {
  const double ref = std::strtod(printed.c_str(), nullptr);
  const double tol = std::max(1e-6 * std::abs(ref), half_unit_last_digit(printed));
  EXPECT_NEAR(actual, ref, tol) << what << " (table: " << printed << ")";
}

const MaterialConstants& ice() {
  static const MaterialConstants c = dustagg::derive_constants(Material::ice());
  return c;
}

TEST(Constants, ToleranceHelperReadsPrintedPrecision) {
  EXPECT_DOUBLE_EQ(half_unit_last_digit("1.23712e-8"), 0.5e-13);
  EXPECT_DOUBLE_EQ(half_unit_last_digit("0.0320"), 0.5e-4);
  EXPECT_DOUBLE_EQ(half_unit_last_digit("55.42"), 0.5e-2);
}

TEST(Constants, Table1InputsAreThePapersIce) {
  const Material m = Material::ice();
  EXPECT_EQ(m.r1_m, 1.0e-7);
  EXPECT_EQ(m.rho_kg_m3, 1.0e3);
  EXPECT_EQ(m.gamma_J_m2, 0.100);
  EXPECT_EQ(m.poisson, 0.25);
  EXPECT_EQ(m.young_Pa, 7.0e9);
  EXPECT_EQ(m.xi_crit_m, 8.0e-10);
  EXPECT_EQ(m.twist, dustagg::TwistStiffness::TwoBody);  // A1 default
}

TEST(Constants, DerivedSI) {
  const auto& c = ice();
  expect_table(c.R_m, "5.0e-8", "R");
  expect_table(c.Estar_Pa, "3.73333e9", "E*");
  expect_table(c.G_Pa, "2.8e9", "G");
  expect_table(c.Gstar_Pa, "8.0e8", "G*");
  expect_table(c.a0_m, "1.23712e-8", "a0");
  expect_table(c.a0_m / c.R_m / 2, "0.12371", "a0 / r1");
  expect_table(c.delta0_m, "1.02031e-9", "delta0");
  expect_table(c.delta_c_m, "8.42248e-10", "delta_c");
  expect_table(c.F_c_N, "4.71239e-8", "F_c");
  expect_table(c.m1_kg, "4.18879e-18", "m1");
  expect_table(c.I1_kg_m2, "1.67552e-32", "I1");
  expect_table(c.t_c_s, "2.73617e-10", "t_c");
  expect_table(c.v_unit_m_s, "3.07820", "velocity unit");
  expect_table(1.0 / c.v_unit_m_s, "0.324866", "1 m/s in code units");
  expect_table(c.E_unit_J, "3.96900e-17", "energy unit");
  expect_table(c.stress_unit_Pa, "6.64295e10", "stress unit");
  expect_table(c.E_break_J, "6.12252e-17", "E_break");
  expect_table(c.E_roll_J, "4.73741e-16", "E_roll");
  expect_table(c.E_roll_J / c.E_break_J, "7.738", "E_roll / E_break");
  expect_table(c.k_n_N_m, "55.42", "k_n");
  expect_table(c.k_s_N_m, "79.1757", "k_s");
  expect_table(c.k_r_N_m, "3.76991", "k_r");
  expect_table(c.k_r_N_m * c.R_m * c.R_m, "9.42478e-15", "k_r R^2");
  expect_table(c.k_t_N_m, "1.41372e-14", "k_t (two-body, default)");
  expect_table(c.xi_s_crit_m, "4.30705e-10", "xi_s_crit");
  expect_table(c.xi_crit_m, "8.0e-10", "xi_crit");
  expect_table(c.phi_t_crit_rad, "0.0198944", "phi_crit");
  expect_table(c.F_slide_N, "3.41014e-8", "F_slide");
  expect_table(c.M_roll_N_m, "1.50796e-16", "M_roll");
  expect_table(c.M_roll_N_m / c.R_m / 2, "1.50796e-9", "F_roll = M_roll / r1");
  expect_table(c.M_twist_N_m, "2.8125e-16", "M_twist");
  expect_table(c.E_roll_J / std::pow(2 * c.R_m, 3), "4.73741e5", "E_roll / r1^3");
}

TEST(Constants, DerivedCodeUnits) {
  const auto& c = ice();
  expect_table(c.r1, "118.7299", "r1");
  expect_table(c.R, "59.3649", "R");
  expect_table(c.a0, "14.6883", "a0");
  expect_table(c.delta0, "1.211414", "delta0");
  expect_table(c.I1, "5638.71", "I1");
  expect_table(c.E_break, "1.542585", "E_break");
  expect_table(c.E_roll, "11.93603", "E_roll");
  expect_table(c.k_n, "0.990578", "k_n");
  expect_table(c.k_s, "1.415112", "k_s");
  expect_table(c.k_r, "0.0673798", "k_r");
  expect_table(c.k_r * c.R * c.R, "237.460", "k_r R^2");
  expect_table(c.k_t, "356.190", "k_t (two-body, default)");
  expect_table(c.xi_s_crit, "0.511376", "xi_s_crit");
  expect_table(c.xi_crit, "0.949839", "xi_crit");
  expect_table(c.phi_crit, "0.0198944", "phi_crit");
  expect_table(c.k_s * c.xi_s_crit, "0.723654", "F_slide / F_c");
  expect_table(c.k_r * c.R * c.xi_crit / c.r1, "0.0320", "F_roll / F_c");
  expect_table(c.k_t * c.phi_crit, "7.0862", "M_twist");
  // The table prints M_roll = 3.79935, but k_r R xi_crit = 4 F_c xi_crit exactly (k_r = 4 F_c/R) and
  // the table's own xi_crit = 0.949839 gives 3.799356; 3.79935 (and item 8's 3.7993) truncate
  // that, 3.79935 being off by 1.6e-6 relative. The correctly rounded value is the oracle here (reported to the spec owner).
  expect_table(c.k_r * c.R * c.xi_crit, "3.799356", "M_roll");
}

TEST(Constants, JkrUniversalRatios) {
  // delta0 / delta_c = (16/9)^(1/3) and delta_c = (9/16)^(1/3) delta0 for any material (1.2).
  const auto& c = ice();
  EXPECT_NEAR(c.delta0_m / c.delta_c_m, std::cbrt(16.0 / 9.0), 1e-12);
  EXPECT_NEAR(dustagg::jkr::kDelta0, 1.211414, 0.5e-6);
  // F_slide = G a0^2 / (4 pi) and M_twist = G a0^3 / (6 pi): the closed forms of the table.
  EXPECT_NEAR(c.F_slide_N, c.G_Pa * c.a0_m * c.a0_m / (4 * std::numbers::pi), 1e-6 * c.F_slide_N);
  EXPECT_NEAR(c.M_twist_N_m, c.G_Pa * std::pow(c.a0_m, 3) / (6 * std::numbers::pi), 1e-6 * c.M_twist_N_m);
  // E_roll = 6 pi^2 gamma r1 xi_crit (A25: r1, not the reduced radius).
  EXPECT_NEAR(c.E_roll_J, 6 * std::numbers::pi * std::numbers::pi * 0.1 * 1e-7 * 8e-10, 1e-6 * c.E_roll_J);
}

TEST(Constants, TwistStiffnessVariants) {
  // A1: the alternative k_t = (16/3) G a0^3 is twice the default; Seizinger's uses G*.
  Material m = Material::ice();
  m.twist = dustagg::TwistStiffness::MaterialShear;
  const auto alt = dustagg::derive_constants(m);
  expect_table(alt.k_t_N_m, "2.82743e-14", "k_t (alternative)");
  expect_table(alt.k_t, "712.379", "k_t (alternative)");
  m.twist = dustagg::TwistStiffness::Seizinger;
  const auto sz = dustagg::derive_constants(m);
  expect_table(sz.k_t, "203.5", "k_t (Seizinger G*, 2.11)");
}

TEST(Constants, StickingVelocity) {
  // Item 7: v_stick = sqrt(4 E_hys / m1) = 1.934428 delta_c/t_c = 5.9545 m/s, E_hys = U_n(-delta_c).
  const auto& c = ice();
  const double e_hys = dustagg::jkr::energy(-1.0);
  expect_table(std::sqrt(4 * e_hys), "1.934428", "v_stick (code)");
  expect_table(std::sqrt(4 * e_hys) * c.v_unit_m_s, "5.9545", "v_stick (m/s)");
}

}  // namespace
