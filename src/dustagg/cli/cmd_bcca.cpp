// `dustagg bcca`: grow a ballistic cluster-cluster aggregate (docs/physics.md 5.1) and write it.
#include <fmt/core.h>

#include <memory>

#include "dustagg/prepare/bcca.hpp"
#include "dustagg/cli/commands.hpp"
#include "dustagg/cli/common.hpp"
#include "dustagg/io/input_error.hpp"
#include "dustagg/tasks/run_stage.hpp"

namespace dustagg::cli {

void add_bcca_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("bcca", "grow a BCCA by hierarchical doubling (N a power of two)");
  struct Args { MaterialChoice mat; BccaRequest req; };
  auto a = std::make_shared<Args>();
  a->mat.add_to(*cmd);
  cmd->add_option("--monomers", a->req.monomers, "number of monomers, a power of two")->capture_default_str();
  cmd->add_option("--seed", a->req.seed, "random seed (rotations, directions, impact parameters)")->capture_default_str();
  cmd->add_option("-o,--output", a->req.output, "output aggregate file (.agg)")->required();
  cmd->callback([a] {
    const std::size_t n = a->req.monomers;
    if (!is_power_of_two(n)) throw InputError("--monomers", fmt::format("{} is not a power of two", n));
    if (n > (std::size_t{1} << 24)) throw InputError("--monomers", "at most 2^24");
    a->req.material = {a->mat.preset, a->mat.file};
    run_bcca(a->req);
  });
}

}  // namespace dustagg::cli
