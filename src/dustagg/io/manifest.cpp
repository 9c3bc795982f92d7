#include "dustagg/io/manifest.hpp"

#include "dustagg/engine/thread_budget.hpp"
#include "dustagg/version.hpp"

namespace dustagg {

namespace {
std::string& stored_command_line() {
  static std::string s;
  return s;
}
}  // namespace

void set_command_line(int argc, char** argv) {
  std::string s;
  for (int i = 0; i < argc; ++i) {
    if (i) s += ' ';
    s += argv[i];
  }
  stored_command_line() = s;
}
std::string command_line() { return stored_command_line(); }

nlohmann::json material_json(const Material& m) {
  return {{"name", m.name},         {"r1_m", m.r1_m},       {"rho_kg_m3", m.rho_kg_m3},
          {"gamma_J_m2", m.gamma_J_m2}, {"poisson", m.poisson}, {"young_Pa", m.young_Pa},
          {"xi_crit_m", m.xi_crit_m}, {"twist_stiffness", to_string(m.twist)}};
}

nlohmann::json constants_json(const MaterialConstants& c) {
  return {{"R_m", c.R_m},
          {"Estar_Pa", c.Estar_Pa},
          {"G_Pa", c.G_Pa},
          {"Gstar_Pa", c.Gstar_Pa},
          {"a0_m", c.a0_m},
          {"delta0_m", c.delta0_m},
          {"delta_c_m", c.delta_c_m},
          {"F_c_N", c.F_c_N},
          {"m1_kg", c.m1_kg},
          {"I1_kg_m2", c.I1_kg_m2},
          {"t_c_s", c.t_c_s},
          {"velocity_unit_m_per_s", c.v_unit_m_s},
          {"energy_unit_J", c.E_unit_J},
          {"stress_unit_Pa", c.stress_unit_Pa},
          {"E_break_J", c.E_break_J},
          {"E_roll_J", c.E_roll_J},
          {"k_n_N_per_m", c.k_n_N_m},
          {"k_s_N_per_m", c.k_s_N_m},
          {"k_r_N_per_m", c.k_r_N_m},
          {"k_t_N_m", c.k_t_N_m},
          {"xi_s_crit_m", c.xi_s_crit_m},
          {"xi_r_crit_m", c.xi_crit_m},
          {"phi_t_crit_rad", c.phi_t_crit_rad},
          {"F_slide_N", c.F_slide_N},
          {"M_roll_N_m", c.M_roll_N_m},
          {"M_twist_N_m", c.M_twist_N_m},
          {"E_roll_over_r1_cubed_Pa", c.E_roll_J / (c.r1 * c.r1 * c.r1 * c.delta_c_m * c.delta_c_m * c.delta_c_m)}};
}

#ifndef DUSTAGG_BUILD_MARCH
#define DUSTAGG_BUILD_MARCH ""
#endif
#ifndef DUSTAGG_BUILD_VECTOR_OPTIONS
#define DUSTAGG_BUILD_VECTOR_OPTIONS ""
#endif

nlohmann::json code_json() {
  return {{"name", "dustagg"},
          {"version", kVersion},
          {"git", kGitRevision},
          {"build", {{"march", DUSTAGG_BUILD_MARCH}, {"vector_options", DUSTAGG_BUILD_VECTOR_OPTIONS}, {"compiler", __VERSION__}}},
          {"run", {{"threads", current_thread_budget().threads},
                   {"threads_from", current_thread_budget().reason},
                   {"wait_policy", wait_policy_description()},
                   {"team", team_policy_description()}}}};
}

nlohmann::json references_json() {
  return {"Johnson, Kendall & Roberts 1971 (JKR normal force)",
          "Dominik & Tielens 1997, ApJ 480, 647 (contact pointers, rolling, sliding, twisting)",
          "Wada, Tanaka, Suyama, Kimura & Yamamoto 2007, ApJ 661, 320 (the model as implemented)",
          "Oshiro, Tatsuuma, Okuzumi & Tanaka 2025, ApJ (the reference study)"};
}

}  // namespace dustagg
