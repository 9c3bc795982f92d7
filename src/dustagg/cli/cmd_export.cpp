// `dustagg export`: an aggregate file, or a collision run's snapshots, for the viewers: VTK
// PolyData (.vtp) for ParaView, GSD for OVITO and HOOMD-blue, extended XYZ (docs/howto-paraview.md).
#include <fmt/core.h>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>

#include "dustagg/cli/commands.hpp"
#include "dustagg/cli/prepare_common.hpp"
#include "dustagg/io/gsd_writer.hpp"
#include "dustagg/io/input_error.hpp"
#include "dustagg/io/vtk.hpp"
#include "dustagg/io/vtk_reader.hpp"
#include "dustagg/io/xyz_writer.hpp"

namespace fs = std::filesystem;

namespace dustagg::cli {

namespace {

// The frames of the input, read one at a time: a run directory's snapshots in the order of its
// collision.pvd (time), a single .vtp snapshot, or the view of an aggregate file.
class FrameSource {
 public:
  explicit FrameSource(const std::string& input) {
    std::error_code ec;
    if (fs::is_directory(input, ec)) {
      const fs::path pvd = fs::path(input) / "collision.pvd";
      if (!fs::exists(pvd, ec)) throw InputError(input, "is a directory but not a collision run (no collision.pvd)");
      for (const PvdEntry& e : read_pvd(pvd.string())) files_.push_back((fs::path(input) / e.file).string());
      if (files_.empty()) throw InputError(pvd.string(), "lists no snapshot");
      run_ = true;
      // Every frame gets every field some snapshot has (final.vtp's phase maps; NaN elsewhere):
      // a GSD reader takes a frame's missing log chunk from frame 0, which must have it.
      for (const std::string& file : files_) {
        const ViewFrame layout = read_vtp(file, false);
        add_new(points_, layout.point_fields);
        add_new(cells_, layout.contact_fields);
      }
    } else if (fs::path(input).extension() == ".vtp") {
      files_.push_back(input);
    } else {
      const AggregateFile f = read_input(input);
      agg_frame_ = view_of(f.agg, derive_constants(f.material));
    }
  }
  bool is_run() const { return run_; }
  std::size_t frames() const { return agg_frame_ ? 1 : files_.size(); }
  bool next(ViewFrame& f) {
    if (agg_frame_) {
      if (done_) return false;
      f = *agg_frame_;
      done_ = true;
      return true;
    }
    if (at_ == files_.size()) return false;
    f = read_vtp(files_[at_++]);
    if (run_) {
      conform(f.point_fields, points_, f.size());
      conform(f.contact_fields, cells_, f.contacts.size());
    }
    return true;
  }

 private:
  static void add_new(std::vector<ViewField>& all, const std::vector<ViewField>& some) {
    for (const ViewField& f : some)
      if (std::none_of(all.begin(), all.end(), [&](const ViewField& a) { return a.name == f.name; })) all.push_back(f);
  }
  // The fields of `all` in its order, those the frame lacks filled with NaN (0 if integer).
  static void conform(std::vector<ViewField>& fields, const std::vector<ViewField>& all, std::size_t rows) {
    std::vector<ViewField> out;
    for (const ViewField& a : all) {
      auto it = std::find_if(fields.begin(), fields.end(), [&](const ViewField& f) { return f.name == a.name; });
      if (it != fields.end()) {
        out.push_back(std::move(*it));
        continue;
      }
      ViewField fill = a;
      fill.values.assign(rows * static_cast<std::size_t>(std::max(1, a.components)),
                         a.integer ? 0.0 : std::numeric_limits<double>::quiet_NaN());
      out.push_back(std::move(fill));
    }
    fields = std::move(out);
  }
  std::vector<ViewField> points_, cells_;
  std::vector<std::string> files_;
  std::optional<ViewFrame> agg_frame_;
  std::size_t at_ = 0;
  bool done_ = false, run_ = false;
};

}  // namespace

void add_export_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("export", "write an aggregate file or a collision run's snapshots for ParaView (vtp), "
                                           "OVITO and HOOMD-blue (gsd) or as extended XYZ");
  struct Args { std::string file, out, format = "vtp", encoding = "ascii"; bool binary = false; };
  auto a = std::make_shared<Args>();
  cmd->add_option("file", a->file, "aggregate file (.agg), snapshot (.vtp) or collision run directory")->required();
  cmd->add_option("-o,--output", a->out, "output file")->required();
  cmd->add_option("--format", a->format,
                  "vtp: VTK PolyData (an aggregate file only: a run's snapshots are VTP already); gsd: one GSD frame per "
                  "snapshot, the contacts as bonds, every field in log/ chunks; xyz: extended XYZ, one block per snapshot")
      ->check(CLI::IsMember({"vtp", "gsd", "xyz"}))
      ->capture_default_str();
  cmd->add_option("--encoding", a->encoding,
                  "vtp arrays as ascii, base64 (inline raw binary, every bit kept) or zlib (inline compressed binary, "
                  "every bit kept, the smallest; VTK's vtkZLibDataCompressor, which ParaView and OVITO read)")
      ->check(CLI::IsMember({"ascii", "base64", "zlib"}))
      ->capture_default_str();
  cmd->add_flag("--binary", a->binary, "the same as --encoding zlib");
  cmd->callback([a] {
    FrameSource src(a->file);
    auto next = [&](ViewFrame& f) { return src.next(f); };
    if (a->format == "vtp") {
      if (src.is_run()) throw InputError(a->file, "is a collision run, whose snapshots are VTP already (open its collision.pvd)");
      const std::string enc = a->binary ? "zlib" : a->encoding;
      const VtkEncoding e = enc == "zlib" ? VtkEncoding::Zlib : enc == "base64" ? VtkEncoding::Base64 : VtkEncoding::Ascii;
      ViewFrame f;
      src.next(f);
      write_vtp(a->out, f, e);
      fmt::print("export: {} monomers, {} contacts -> {}\n", f.size(), f.contacts.size(), a->out);
      return;
    }
    if (a->format == "gsd") write_gsd(a->out, next);
    else write_xyz(a->out, next);
    fmt::print("export: {} frame{} -> {} ({})\n", src.frames(), src.frames() == 1 ? "" : "s", a->out, a->format);
  });
}

}  // namespace dustagg::cli
