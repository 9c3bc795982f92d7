// `dustagg relax`: damped relaxation of an open aggregate (docs/physics.md 6.6), e.g. to re-relax a
// sphere with other stop criteria.
#include <fmt/core.h>

#include <memory>

#include "dustagg/cli/commands.hpp"
#include "dustagg/cli/common.hpp"
#include "dustagg/cli/prepare_common.hpp"
#include "dustagg/io/checkpoint_file.hpp"
#include "dustagg/io/input_error.hpp"

namespace dustagg::cli {

void add_relax_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("relax", "relax an open aggregate under the damping force until its contacts settle");
  struct Args { std::string in, out; RelaxArgs relax; int threads = 0; bool force = false; };
  auto a = std::make_shared<Args>();
  cmd->add_option("input", a->in, "aggregate file (.agg)")->required();
  cmd->add_option("-o,--output", a->out, "output aggregate file (.agg)")->required();
  cmd->add_option("--threads", a->threads, "OpenMP threads");
  cmd->add_flag("--force", a->force, "start over, discarding a checkpoint (OUTPUT.checkpoint) of this or another run");
  a->relax.add_to(*cmd);
  cmd->callback([a] {
    set_threads(a->threads);
    AggregateFile f = read_input(a->in);
    if (f.agg.box.periodic) throw InputError(a->in, "is a periodic cell; cut a sphere first (`dustagg sphere`)");
    const MaterialConstants c = derive_constants(f.material);
    const RelaxOptions ro = a->relax.resolve();
    const RelaxCheckpointing ckp{a->out + ".checkpoint",
                                 {{"input", a->in}, {"input_xxh64", file_xxh64(a->in)}, {"relax", relax_options_json(ro)}},
                                 &stop_on_signals(), 1800, a->force};
    const RelaxReport r = run_relaxation(f.agg, c, ro, "relax", &ckp);
    if (r.interrupted) std::exit(kInterruptedExit);
    f.properties["relaxation"] = relax_report_json(r);
    add_provenance(f, "relax", relax_options_json(ro));
    write_aggregate_file(a->out, f);
    fmt::print("relax: {} monomers, {} contacts -> {}\n", f.agg.size(), f.agg.contacts.size(), a->out);
  });
}

}  // namespace dustagg::cli
