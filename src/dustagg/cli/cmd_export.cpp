// `dustagg export`: an aggregate or cell file as VTK PolyData (.vtp) for OVITO / ParaView.
#include <fmt/core.h>

#include <memory>

#include "dustagg/cli/commands.hpp"
#include "dustagg/cli/prepare_common.hpp"
#include "dustagg/io/vtk.hpp"

namespace dustagg::cli {

void add_export_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("export", "write an aggregate file as a VTK .vtp (coordination and aggregate id arrays)");
  struct Args { std::string file, out; bool binary = false; };
  auto a = std::make_shared<Args>();
  cmd->add_option("file", a->file, "aggregate file (.agg)")->required();
  cmd->add_option("-o,--output", a->out, "output .vtp file")->required();
  cmd->add_flag("--binary", a->binary, "inline base64 binary arrays (every bit kept, a little smaller than ascii; OVITO and ParaView read them)");
  cmd->callback([a] {
    const AggregateFile f = read_input(a->file);
    write_vtp(a->out, f.agg, derive_constants(f.material), {}, a->binary ? VtkEncoding::Base64 : VtkEncoding::Ascii);
    fmt::print("export: {} monomers -> {}\n", f.agg.size(), a->out);
  });
}

}  // namespace dustagg::cli
