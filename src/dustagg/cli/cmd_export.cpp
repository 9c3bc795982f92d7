// `dustagg export`: an aggregate or cell file as VTK PolyData (.vtp) for OVITO / ParaView.
#include <fmt/core.h>

#include <memory>

#include "dustagg/cli/commands.hpp"
#include "dustagg/cli/prepare_common.hpp"
#include "dustagg/io/vtk.hpp"

namespace dustagg::cli {

void add_export_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("export", "write an aggregate file as a VTK .vtp (coordination and aggregate id arrays)");
  struct Args { std::string file, out, encoding = "ascii"; bool binary = false; };
  auto a = std::make_shared<Args>();
  cmd->add_option("file", a->file, "aggregate file (.agg)")->required();
  cmd->add_option("-o,--output", a->out, "output .vtp file")->required();
  cmd->add_option("--encoding", a->encoding,
                  "arrays as ascii, base64 (inline raw binary, every bit kept) or zlib (inline compressed binary, "
                  "every bit kept, the smallest; VTK's vtkZLibDataCompressor, which ParaView and OVITO read)")
      ->check(CLI::IsMember({"ascii", "base64", "zlib"}))
      ->capture_default_str();
  cmd->add_flag("--binary", a->binary, "the same as --encoding zlib");
  cmd->callback([a] {
    const AggregateFile f = read_input(a->file);
    const std::string enc = a->binary ? "zlib" : a->encoding;
    const VtkEncoding e = enc == "zlib" ? VtkEncoding::Zlib : enc == "base64" ? VtkEncoding::Base64 : VtkEncoding::Ascii;
    write_vtp(a->out, f.agg, derive_constants(f.material), {}, e);
    fmt::print("export: {} monomers -> {}\n", f.agg.size(), a->out);
  });
}

}  // namespace dustagg::cli
