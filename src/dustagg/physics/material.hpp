#pragma once
// Material parameters (SI, as a user states them) and every derived constant of docs/physics.md 1.2.
// The dynamics run in code units F_c = delta_c = m_1 = t_c = 1; Units converts at the I/O edge.
#include <string>

namespace dustagg {

// How the twisting spring constant is built (docs/physics.md A1). The default is the two-body value.
enum class TwistStiffness { TwoBody, MaterialShear, Seizinger };

struct Material {
  std::string name = "ice";
  double r1_m = 1.0e-7;         // monomer radius
  double rho_kg_m3 = 1.0e3;     // material density
  double gamma_J_m2 = 0.100;    // surface energy
  double poisson = 0.25;        // Poisson's ratio
  double young_Pa = 7.0e9;      // Young's modulus
  double xi_crit_m = 8.0e-10;   // critical rolling displacement (Dominik & Tielens 1997)
  TwistStiffness twist = TwistStiffness::TwoBody;

  static Material ice();
};

// Derived constants, in SI and in code units.
struct MaterialConstants {
  // SI
  double R_m, Estar_Pa, G_Pa, Gstar_Pa, a0_m, delta0_m, delta_c_m, F_c_N, m1_kg, I1_kg_m2, t_c_s;
  double v_unit_m_s, E_unit_J, stress_unit_Pa;
  double E_break_J, E_roll_J, k_n_N_m, k_s_N_m, k_r_N_m, k_t_N_m;
  double xi_s_crit_m, xi_crit_m, phi_t_crit_rad;
  double F_slide_N, M_roll_N_m, M_twist_N_m;
  // code units (F_c = delta_c = m_1 = t_c = 1)
  double r1, R, a0, delta0, I1, E_break, E_roll, k_n, k_s, k_r, k_t, xi_s_crit, xi_crit, phi_crit;
};

MaterialConstants derive_constants(const Material& m);

const char* to_string(TwistStiffness t);

}  // namespace dustagg
