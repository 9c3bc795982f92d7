// `dustagg bcca`: grow a ballistic cluster-cluster aggregate (PHYSICS.md 5.1) and write it.
#include <fmt/core.h>

#include <memory>

#include "dustagg/build/bcca.hpp"
#include "dustagg/cli/commands.hpp"
#include "dustagg/cli/common.hpp"
#include "dustagg/cli/prepare_common.hpp"
#include "dustagg/io/input_error.hpp"

namespace dustagg::cli {

void add_bcca_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("bcca", "grow a BCCA by hierarchical doubling (N a power of two)");
  struct Args { MaterialChoice mat; std::size_t monomers = 16384; uint64_t seed = 1; std::string out; };
  auto a = std::make_shared<Args>();
  a->mat.add_to(*cmd);
  cmd->add_option("--monomers", a->monomers, "number of monomers, a power of two")->capture_default_str();
  cmd->add_option("--seed", a->seed, "random seed (rotations, directions, impact parameters)")->capture_default_str();
  cmd->add_option("-o,--output", a->out, "output aggregate file (.agg)")->required();
  cmd->callback([a] {
    if (!is_power_of_two(a->monomers)) throw InputError("--monomers", fmt::format("{} is not a power of two", a->monomers));
    if (a->monomers > (std::size_t{1} << 24)) throw InputError("--monomers", "at most 2^24");
    const Material m = a->mat.resolve();
    const MaterialConstants c = derive_constants(m);
    ProgressLine progress("bcca");
    BccaResult r = build_bcca({a->monomers, a->seed}, c.r1);
    const double df = fractal_dimension(r.level_n, r.level_rg);
    AggregateFile f;
    f.agg = std::move(r.agg);
    f.material = m;
    f.kind = "aggregate";
    std::vector<double> rg_r1;
    for (double g : r.level_rg) rg_r1.push_back(g / c.r1);
    f.properties = {{"builder", "bcca"}, {"monomers", a->monomers}, {"seed", a->seed},
                    {"level_monomers", r.level_n}, {"level_rg_r1", rg_r1}, {"fractal_dimension", df},
                    {"misses", r.misses}};
    add_provenance(f, "bcca", {{"monomers", a->monomers}, {"seed", a->seed}, {"material", m.name}});
    write_aggregate_file(a->out, f);
    fmt::print("bcca: {} monomers, {} bonds, R_g = {:.2f} r1, D_f = {:.3f} (N >= 16), {} misses, {:.2f} s -> {}\n",
               f.agg.size(), f.agg.contacts.size(), rg_r1.back(), df, r.misses, progress.elapsed_s(), a->out);
  });
}

}  // namespace dustagg::cli
