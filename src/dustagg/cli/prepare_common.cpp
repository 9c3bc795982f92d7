#include "dustagg/cli/prepare_common.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <cstdio>

namespace dustagg::cli {

void RelaxArgs::add_to(CLI::App& cmd) {
  cmd.add_flag("--relax-fast", choice.fast, "short relaxation for tests (criterion over 10x shorter times)");
  cmd.add_option("--relax-stable", choice.stable, "t_c the contact count must stay constant (default 1e4)");
  cmd.add_option("--relax-min", choice.min, "minimum relaxation time, t_c (default 5e3)");
  cmd.add_option("--relax-max", choice.max, "maximum relaxation time, t_c (default 2e5)");
  cmd.add_option("--relax-ke", choice.ke, "kinetic energy per monomer at rest, F_c delta_c (default 1e-3; docs/physics.md A19 suggests 1e-6)");
  cmd.add_option("--relax-damping", choice.damping, "k_n of the relaxation damping (default 0.01; docs/physics.md 4, A3)");
}

nlohmann::json stats_json(const AggregateStats& s, const MaterialConstants& c) {
  const double m = c.delta_c_m, r1 = c.r1;
  nlohmann::json j = {{"monomers", s.monomers},
                      {"contacts", s.contacts},
                      {"components", s.components},
                      {"largest_component", s.largest_component},
                      {"periodic", s.periodic},
                      {"filling_factor", s.filling_factor},
                      {"mean_coordination", s.mean_coordination},
                      {"coordination_histogram", s.coordination_histogram},
                      {"mass_kg", static_cast<double>(s.monomers) * c.m1_kg}};
  if (s.periodic) {
    j["cell_side_r1"] = s.cell_side / r1;
    j["cell_side_m"] = s.cell_side * m;
    j["filling_factor_definition"] = "N (4 pi / 3) r1^3 / L^3";
  } else {
    j["radius_r1"] = s.radius_outer / r1;
    j["radius_m"] = s.radius_outer * m;
    j["radius_definition"] = "max |x_i - x_cm| + r1";
    j["radius_of_gyration_r1"] = s.radius_gyration / r1;
    j["radius_of_gyration_m"] = s.radius_gyration * m;
    j["characteristic_radius_r1"] = s.radius_characteristic / r1;
    j["filling_factor_definition"] = "N (r1 / R_c)^3, R_c = sqrt(5/3) R_g";
    j["filling_factor_outer"] = s.filling_factor_outer;
  }
  return j;
}

AggregateFile read_input(const std::string& path) { return read_aggregate_file(path); }

}  // namespace dustagg::cli
