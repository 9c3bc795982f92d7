#include "dustagg/physics/material.hpp"

#include <cmath>
#include <numbers>

namespace dustagg {

Material Material::ice() { return Material{}; }

const char* to_string(TwistStiffness t) {
  switch (t) {
    case TwistStiffness::TwoBody: return "two_body";
    case TwistStiffness::MaterialShear: return "material_shear";
    case TwistStiffness::Seizinger: return "seizinger";
  }
  return "?";
}

MaterialConstants derive_constants(const Material& mat) {
  using std::numbers::pi;
  MaterialConstants c{};
  const double r1 = mat.r1_m, nu = mat.poisson, E = mat.young_Pa, g = mat.gamma_J_m2;
  c.R_m = r1 / 2;
  c.Estar_Pa = E / (2 * (1 - nu * nu));
  c.G_Pa = E / (2 * (1 + nu));
  c.Gstar_Pa = c.G_Pa / (2 * (2 - nu));
  c.a0_m = std::cbrt(9 * pi * g * c.R_m * c.R_m / c.Estar_Pa);
  c.delta0_m = c.a0_m * c.a0_m / (3 * c.R_m);
  c.delta_c_m = c.a0_m * c.a0_m / (2 * std::cbrt(6.0) * c.R_m);
  c.F_c_N = 3 * pi * g * c.R_m;
  c.m1_kg = 4 * pi / 3 * mat.rho_kg_m3 * r1 * r1 * r1;
  c.I1_kg_m2 = 0.4 * c.m1_kg * r1 * r1;
  c.t_c_s = std::sqrt(c.m1_kg * c.delta_c_m / c.F_c_N);
  c.v_unit_m_s = c.delta_c_m / c.t_c_s;
  c.E_unit_J = c.F_c_N * c.delta_c_m;
  c.stress_unit_Pa = c.F_c_N / (c.delta_c_m * c.delta_c_m);
  c.E_break_J = (0.8 * std::cbrt(6.0) + 4.0 / 45.0) * c.E_unit_J;
  c.E_roll_J = 6 * pi * pi * g * r1 * mat.xi_crit_m;
  c.k_n_N_m = 1.8 / std::cbrt(6.0) * c.F_c_N / c.delta_c_m;
  c.k_s_N_m = 8 * c.a0_m * c.Gstar_Pa;
  c.k_r_N_m = 4 * c.F_c_N / c.R_m;
  // Twisting stiffness (16/3) G_eff a0^3; G_eff per docs/physics.md A1.
  double g_eff = c.G_Pa / 2;
  if (mat.twist == TwistStiffness::MaterialShear) g_eff = c.G_Pa;
  if (mat.twist == TwistStiffness::Seizinger) g_eff = c.Gstar_Pa;
  c.k_t_N_m = 16.0 / 3.0 * g_eff * c.a0_m * c.a0_m * c.a0_m;
  c.xi_s_crit_m = (2 - nu) * c.a0_m / (16 * pi);
  c.xi_crit_m = mat.xi_crit_m;
  c.phi_t_crit_rad = 1 / (16 * pi);
  c.F_slide_N = c.k_s_N_m * c.xi_s_crit_m;
  c.M_roll_N_m = c.k_r_N_m * c.R_m * c.xi_crit_m;
  c.M_twist_N_m = c.k_t_N_m * c.phi_t_crit_rad;

  const double L = c.delta_c_m, F = c.F_c_N;
  c.r1 = r1 / L;
  c.R = c.R_m / L;
  c.a0 = c.a0_m / L;
  c.delta0 = c.delta0_m / L;
  c.I1 = c.I1_kg_m2 / (c.m1_kg * L * L);
  c.E_break = c.E_break_J / c.E_unit_J;
  c.E_roll = c.E_roll_J / c.E_unit_J;
  c.k_n = c.k_n_N_m * L / F;
  c.k_s = c.k_s_N_m * L / F;
  c.k_r = c.k_r_N_m * L / F;
  c.k_t = c.k_t_N_m / (F * L);
  c.xi_s_crit = c.xi_s_crit_m / L;
  c.xi_crit = c.xi_crit_m / L;
  c.phi_crit = c.phi_t_crit_rad;
  return c;
}

}  // namespace dustagg
