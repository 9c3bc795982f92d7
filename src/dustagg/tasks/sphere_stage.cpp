// The sphere stage: tile a compressed cell, cut a sphere (docs/physics.md 6.5) and relax it (6.6).
#include <fmt/core.h>

#include <cmath>

#include "dustagg/prepare/aggregate_stats.hpp"
#include "dustagg/prepare/sphere_cut.hpp"
#include "dustagg/io/aggregate_file.hpp"
#include "dustagg/io/checkpoint_file.hpp"
#include "dustagg/io/input_error.hpp"
#include "dustagg/tasks/relax_run.hpp"
#include "dustagg/tasks/run_stage.hpp"

namespace dustagg {

RunStatus run_sphere(const SphereRequest& req, const std::atomic<bool>& stop, const StepperFactory& backend) {
  AggregateFile f = read_aggregate_file(req.cell);
  if (!f.agg.box.periodic)
    throw InputError(req.cell, "is an open aggregate, not a periodic cell (make one with `dustagg compress`)");
  const MaterialConstants c = derive_constants(f.material);
  const double L_r1 = f.agg.box.L / c.r1;
  if (req.radius_r1 > req.max_radius_cells * L_r1)
    throw InputError("--radius", fmt::format("{} r1 is larger than the cell can tile: at most {} cell sides = {:.2f} r1 "
                                             "(cell side {:.2f} r1; see docs/preparation.md)",
                                             req.radius_r1, req.max_radius_cells, req.max_radius_cells * L_r1, L_r1));
  if (req.radius_r1 < 2) throw InputError("--radius", "must be at least 2 monomer radii");
  SphereCutOptions so;
  so.radius_r1 = req.radius_r1;
  so.seed = req.seed;
  so.max_radius_cells = req.max_radius_cells;
  SphereCutResult cut = cut_sphere(f.agg, so, c.r1);
  const double phi_cell = cell_filling_factor(f.agg.size(), f.agg.box.L, c.r1);
  const double nominal = phi_cell * std::pow(req.radius_r1, 3);
  AggregateFile out;
  out.material = f.material;
  out.kind = "aggregate";
  out.provenance = f.provenance;
  out.agg = std::move(cut.agg);
  const std::size_t n_cut = out.agg.size();
  add_provenance(out, "sphere", {{"radius_r1", req.radius_r1}, {"seed", req.seed}, {"cell", req.cell},
                                 {"center_cell_r1", {cut.center.x / c.r1, cut.center.y / c.r1, cut.center.z / c.r1}},
                                 {"images_per_axis", cut.images_per_axis}});
  out.properties = {{"builder", "sphere"}, {"radius_r1", req.radius_r1}, {"seed", req.seed}, {"phi_cell", phi_cell},
                    {"cell_side_r1", L_r1}, {"monomers_nominal", nominal}, {"copies_in_sphere", cut.copies_in_sphere},
                    {"monomers_cut", n_cut}, {"source", f.properties}};
  fmt::print(stderr, "sphere: R = {} r1 from a cell of side {:.2f} r1 ({}^3 tiles): {} copies in the sphere, {} in the "
             "largest component (phi R^3 = {:.0f})\n", req.radius_r1, L_r1, cut.images_per_axis, cut.copies_in_sphere, n_cut,
             nominal);
  if (!req.no_relax) {
    const RelaxOptions ro = req.relax.resolve();
    const AggregateStats before = compute_stats(out.agg, c.r1);
    // Interrupted, the same command cuts the same sphere again (fast) and resumes its relaxation.
    const RelaxCheckpointing ckp{req.output + ".checkpoint",
                                 {{"cell", req.cell}, {"cell_xxh64", file_xxh64(req.cell)}, {"radius_r1", req.radius_r1},
                                  {"seed", req.seed}, {"max_radius_cells", req.max_radius_cells}, {"relax", relax_options_json(ro)}},
                                 &stop, 1800, req.force};
    const RelaxReport r = run_relaxation(out.agg, c, ro, "sphere", &ckp, backend);
    if (r.interrupted) return RunStatus::Interrupted;
    const AggregateStats after = compute_stats(out.agg, c.r1);
    nlohmann::json rj = relax_report_json(r);
    rj["radius_outer_r1_before"] = before.radius_outer / c.r1;
    rj["radius_outer_r1_after"] = after.radius_outer / c.r1;
    rj["radius_gyration_r1_before"] = before.radius_gyration / c.r1;
    rj["radius_gyration_r1_after"] = after.radius_gyration / c.r1;
    out.properties["relaxation"] = rj;
    add_provenance(out, "relax", relax_options_json(ro));
  }
  // Centred on the centre of mass: the collision setup (docs/physics.md 7) places bodies by it.
  translate(out.agg, -center_of_mass(out.agg.particles));
  write_aggregate_file(req.output, out);
  const AggregateStats s = compute_stats(out.agg, c.r1);
  fmt::print("sphere: {} monomers ({:+.2f}% vs phi R^3 = {:.0f}), {} contacts, mean coordination {:.3f} -> {}\n",
             s.monomers, 100 * (s.monomers / nominal - 1), nominal, s.contacts, s.mean_coordination, req.output);
  return RunStatus::Finished;
}

}  // namespace dustagg
