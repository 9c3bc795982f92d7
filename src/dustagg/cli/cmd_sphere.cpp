// `dustagg sphere`: tile a compressed cell, cut a sphere (PHYSICS.md 6.5) and relax it (6.6).
#include <fmt/core.h>

#include <cmath>
#include <memory>

#include "dustagg/build/sphere_cut.hpp"
#include "dustagg/cli/commands.hpp"
#include "dustagg/cli/common.hpp"
#include "dustagg/cli/device_option.hpp"
#include "dustagg/cli/relax_run.hpp"
#include "dustagg/io/checkpoint_file.hpp"
#include "dustagg/io/input_error.hpp"

namespace dustagg::cli {

void add_sphere_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("sphere", "cut a sphere out of a tiled periodic cell and relax it");
  struct Args {
    std::string cell, out;
    double radius = 0, max_cells = kMaxRadiusInCells;
    uint64_t seed = 1;
    RelaxArgs relax;
    bool no_relax = false, force = false;
    int threads = 0;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("cell", a->cell, "periodic cell file written by `dustagg compress`")->required();
  cmd->add_option("--radius", a->radius, "sphere radius in monomer radii")->required();
  cmd->add_option("--seed", a->seed, "random seed (the centre of the cut)")->capture_default_str();
  cmd->add_option("--max-radius-cells", a->max_cells, "largest radius allowed, in cell sides")->capture_default_str();
  cmd->add_flag("--no-relax", a->no_relax, "write the cut sphere without relaxing it");
  cmd->add_flag("--force", a->force, "start over, discarding a checkpoint (OUTPUT.checkpoint) of this or another run");
  cmd->add_option("--threads", a->threads, "OpenMP threads");
  add_cpu_only_device_option(cmd, "sphere");
  cmd->add_option("-o,--output", a->out, "output aggregate file (.agg)")->required();
  a->relax.add_to(*cmd);
  cmd->callback([a] {
    require_positive(a->radius, "--radius");
    require_positive(a->max_cells, "--max-radius-cells");
    set_threads(a->threads);
    AggregateFile f = read_input(a->cell);
    if (!f.agg.box.periodic)
      throw InputError(a->cell, "is an open aggregate, not a periodic cell (make one with `dustagg compress`)");
    const MaterialConstants c = derive_constants(f.material);
    const double L_r1 = f.agg.box.L / c.r1;
    if (a->radius > a->max_cells * L_r1)
      throw InputError("--radius", fmt::format("{} r1 is larger than the cell can tile: at most {} cell sides = {:.2f} r1 "
                                               "(cell side {:.2f} r1; see docs/preparation.md)",
                                               a->radius, a->max_cells, a->max_cells * L_r1, L_r1));
    if (a->radius < 2) throw InputError("--radius", "must be at least 2 monomer radii");
    SphereCutOptions so;
    so.radius_r1 = a->radius;
    so.seed = a->seed;
    so.max_radius_cells = a->max_cells;
    SphereCutResult cut = cut_sphere(f.agg, so, c.r1);
    const double phi_cell = cell_filling_factor(f.agg.size(), f.agg.box.L, c.r1);
    const double nominal = phi_cell * std::pow(a->radius, 3);
    AggregateFile out;
    out.material = f.material;
    out.kind = "aggregate";
    out.provenance = f.provenance;
    out.agg = std::move(cut.agg);
    const std::size_t n_cut = out.agg.size();
    add_provenance(out, "sphere", {{"radius_r1", a->radius}, {"seed", a->seed}, {"cell", a->cell},
                                   {"center_cell_r1", {cut.center.x / c.r1, cut.center.y / c.r1, cut.center.z / c.r1}},
                                   {"images_per_axis", cut.images_per_axis}});
    out.properties = {{"builder", "sphere"}, {"radius_r1", a->radius}, {"seed", a->seed}, {"phi_cell", phi_cell},
                      {"cell_side_r1", L_r1}, {"monomers_nominal", nominal}, {"copies_in_sphere", cut.copies_in_sphere},
                      {"monomers_cut", n_cut}, {"source", f.properties}};
    fmt::print(stderr, "sphere: R = {} r1 from a cell of side {:.2f} r1 ({}^3 tiles): {} copies in the sphere, {} in the "
               "largest component (phi R^3 = {:.0f})\n", a->radius, L_r1, cut.images_per_axis, cut.copies_in_sphere, n_cut,
               nominal);
    if (!a->no_relax) {
      const RelaxOptions ro = a->relax.resolve();
      const AggregateStats before = compute_stats(out.agg, c.r1);
      // Interrupted, the same command cuts the same sphere again (fast) and resumes its relaxation.
      const RelaxCheckpointing ckp{a->out + ".checkpoint",
                                   {{"cell", a->cell}, {"cell_xxh64", file_xxh64(a->cell)}, {"radius_r1", a->radius},
                                    {"seed", a->seed}, {"max_radius_cells", a->max_cells}, {"relax", relax_options_json(ro)}},
                                   1800, a->force};
      const RelaxReport r = run_relaxation(out.agg, c, ro, "sphere", &ckp);
      const AggregateStats after = compute_stats(out.agg, c.r1);
      nlohmann::json rj = relax_report_json(r);
      rj["radius_outer_r1_before"] = before.radius_outer / c.r1;
      rj["radius_outer_r1_after"] = after.radius_outer / c.r1;
      rj["radius_gyration_r1_before"] = before.radius_gyration / c.r1;
      rj["radius_gyration_r1_after"] = after.radius_gyration / c.r1;
      out.properties["relaxation"] = rj;
      add_provenance(out, "relax", relax_options_json(ro));
    }
    // Centred on the centre of mass: the collision setup (PHYSICS.md 7) places bodies by it.
    translate(out.agg, -center_of_mass(out.agg.particles));
    write_aggregate_file(a->out, out);
    const AggregateStats s = compute_stats(out.agg, c.r1);
    fmt::print("sphere: {} monomers ({:+.2f}% vs phi R^3 = {:.0f}), {} contacts, mean coordination {:.3f} -> {}\n",
               s.monomers, 100 * (s.monomers / nominal - 1), nominal, s.contacts, s.mean_coordination, a->out);
  });
}

}  // namespace dustagg::cli
