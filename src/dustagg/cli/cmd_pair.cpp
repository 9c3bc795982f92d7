#include <fmt/core.h>

#include <cmath>
#include <memory>

#include "dustagg/cli/commands.hpp"
#include "dustagg/cli/common.hpp"
#include "dustagg/collide/pair_collision.hpp"
#include "dustagg/io/manifest.hpp"
#include "dustagg/physics/jkr.hpp"

namespace dustagg::cli {

namespace {
nlohmann::json books_json(const EnergyBooks& b, double unit) {
  return {{"kinetic_J", b.kinetic() * unit},
          {"elastic_J", b.elastic.total() * unit},
          {"dissipated_normal_J", b.dissipated.normal * unit},
          {"dissipated_slide_J", b.dissipated.slide * unit},
          {"dissipated_roll_J", b.dissipated.roll * unit},
          {"dissipated_twist_J", b.dissipated.twist * unit},
          {"E_create_J", b.created * unit},
          {"total_J", b.total() * unit}};
}
}  // namespace

void add_pair_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("pair", "two-monomer collision: stick or bounce, outgoing speed, energy books (JSON)");
  struct Args { MaterialChoice mat; double v = 1.0, dt = 0.001, b = 0.0; bool no_friction = false; };
  auto a = std::make_shared<Args>();
  a->mat.add_to(*cmd);
  cmd->add_option("--velocity", a->v, "relative approach speed (m/s)")->required();
  cmd->add_option("--dt", a->dt, "time step in units of t_c")->capture_default_str();
  cmd->add_option("--impact-parameter", a->b, "offset perpendicular to the approach, in monomer radii (oblique collision)")
      ->capture_default_str();
  cmd->add_flag("--no-friction", a->no_friction, "switch sliding, rolling and twisting friction off");
  cmd->callback([a] {
    require_positive(a->v, "--velocity");
    require_time_step(a->dt, "--dt");
    require_finite(a->b, "--impact-parameter");
    const Material m = a->mat.resolve();
    const MaterialConstants c = derive_constants(m);
    PairOptions opt;
    opt.v_in = a->v / c.v_unit_m_s;
    opt.dt = a->dt;
    opt.impact_parameter = a->b;
    opt.friction = !a->no_friction;
    const PairResult r = run_pair_collision(opt, ContactParams::from(c));
    const double v_stick = std::sqrt(4 * jkr::energy(-1.0)) * c.v_unit_m_s;
    nlohmann::json out = {
        {"stuck", r.stuck},
        {"outcome", r.stuck ? "stick" : "bounce"},
        {"v_in_m_per_s", a->v},
        {"v_out_m_per_s", r.v_out * c.v_unit_m_s},
        {"v_stick_model_m_per_s", v_stick},
        {"impact_parameter_r1", a->b},
        {"dt_tc", a->dt},
        {"steps", r.steps},
        {"contact_time_s", r.contact_time * c.t_c_s},
        {"energy_initial", books_json(r.initial, c.E_unit_J)},
        {"energy_final", books_json(r.final, c.E_unit_J)},
        {"energy_error_rel", r.energy_error_rel},
        {"material", material_json(m)},
        {"code", code_json()},
        {"command", command_line()},
    };
    fmt::print("{}\n", out.dump(2));
  });
}

}  // namespace dustagg::cli
