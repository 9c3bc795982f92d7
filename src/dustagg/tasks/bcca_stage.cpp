// The bcca stage: grow a ballistic cluster-cluster aggregate (docs/physics.md 5.1) and write it.
#include <fmt/core.h>

#include "dustagg/prepare/bcca.hpp"
#include "dustagg/io/aggregate_file.hpp"
#include "dustagg/io/progress_line.hpp"
#include "dustagg/tasks/run_stage.hpp"

namespace dustagg {

void run_bcca(const BccaRequest& req) {
  const Material m = req.material.resolve();
  const MaterialConstants c = derive_constants(m);
  ProgressLine progress("bcca");
  BccaResult r = build_bcca({req.monomers, req.seed}, c.r1);
  const double df = fractal_dimension(r.level_n, r.level_rg);
  AggregateFile f;
  f.agg = std::move(r.agg);
  f.material = m;
  f.kind = "aggregate";
  std::vector<double> rg_r1;
  for (double g : r.level_rg) rg_r1.push_back(g / c.r1);
  f.properties = {{"builder", "bcca"}, {"monomers", req.monomers}, {"seed", req.seed},
                  {"level_monomers", r.level_n}, {"level_rg_r1", rg_r1}, {"fractal_dimension", df},
                  {"misses", r.misses}};
  add_provenance(f, "bcca", {{"monomers", req.monomers}, {"seed", req.seed}, {"material", m.name}});
  write_aggregate_file(req.output, f);
  fmt::print("bcca: {} monomers, {} bonds, R_g = {:.2f} r1, D_f = {:.3f} (N >= 16), {} misses, {:.2f} s -> {}\n",
             f.agg.size(), f.agg.contacts.size(), rg_r1.back(), df, r.misses, progress.elapsed_s(), req.output);
}

}  // namespace dustagg
