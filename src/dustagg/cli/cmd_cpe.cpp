// `dustagg cpe`: closest-packing-and-particle-extraction sphere (docs/physics.md 5.3), relaxed (6.6).
#include <fmt/core.h>

#include <memory>

#include "dustagg/prepare/cpe.hpp"
#include "dustagg/cli/commands.hpp"
#include "dustagg/cli/common.hpp"
#include "dustagg/cli/prepare_common.hpp"
#include "dustagg/io/input_error.hpp"

namespace dustagg::cli {

void add_cpe_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("cpe", "CPE sphere: fcc packing thinned at random to phi, then relaxed");
  struct Args { MaterialChoice mat; double radius = 0, phi = 0; uint64_t seed = 1; std::string out; RelaxArgs relax; bool no_relax = false; int threads = 0; };
  auto a = std::make_shared<Args>();
  a->mat.add_to(*cmd);
  cmd->add_option("--radius", a->radius, "sphere radius in monomer radii")->required();
  cmd->add_option("--phi", a->phi, "filling factor, in (0, 0.74)")->required();
  cmd->add_option("--seed", a->seed, "random seed (which sites are removed)")->capture_default_str();
  cmd->add_option("-o,--output", a->out, "output aggregate file (.agg)")->required();
  cmd->add_flag("--no-relax", a->no_relax, "write the unrelaxed packing");
  cmd->add_option("--threads", a->threads, "OpenMP threads");
  a->relax.add_to(*cmd);
  cmd->callback([a] {
    require_positive(a->radius, "--radius");
    require_finite(a->phi, "--phi");
    if (!(a->phi > 0 && a->phi < 0.74)) throw InputError("--phi", fmt::format("filling factor {} outside (0, 0.74)", a->phi));
    if (a->radius <= 1.5) throw InputError("--radius", "must exceed 1.5 monomer radii");
    if (a->radius > 400) throw InputError("--radius", "at most 400 monomer radii (~2.7e7 monomers)");
    set_threads(a->threads);
    const Material m = a->mat.resolve();
    const MaterialConstants c = derive_constants(m);
    AggregateFile f;
    f.material = m;
    try {
      f.agg = build_cpe({a->radius, a->phi, a->seed}, c);
    } catch (const std::invalid_argument& e) {
      throw InputError("cpe", e.what());
    }
    f.properties = {{"builder", "cpe"}, {"radius_r1", a->radius}, {"phi_target", a->phi}, {"seed", a->seed},
                    {"monomers_nominal", a->phi * a->radius * a->radius * a->radius}};
    add_provenance(f, "cpe", {{"radius_r1", a->radius}, {"phi", a->phi}, {"seed", a->seed}, {"material", m.name}});
    if (!a->no_relax) {
      const RelaxOptions ro = a->relax.resolve();
      const RelaxReport r = run_relaxation(f.agg, c, ro, "cpe");
      f.properties["relaxation"] = relax_report_json(r);
      add_provenance(f, "relax", relax_options_json(ro));
    }
    write_aggregate_file(a->out, f);
    const AggregateStats s = compute_stats(f.agg, c.r1);
    fmt::print("cpe: {} monomers (nominal {:.0f}), {} contacts, mean coordination {:.3f} -> {}\n", s.monomers,
               a->phi * std::pow(a->radius, 3), s.contacts, s.mean_coordination, a->out);
  });
}

}  // namespace dustagg::cli
