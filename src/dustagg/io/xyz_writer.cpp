#include "dustagg/io/xyz_writer.hpp"

#include <fmt/format.h>

#include <ostream>

#include "dustagg/io/atomic_file.hpp"

namespace dustagg {

namespace {

void write_frame(std::ostream& o, const ViewFrame& f) {
  const std::size_t n = f.size();
  std::string props = "species:S:1:pos:R:3";
  for (const ViewField& p : f.point_fields)
    props += fmt::format(":{}:{}:{}", p.name == "v" ? "velo" : p.name, p.integer ? 'I' : 'R', p.components);
  o << n << '\n';
  if (f.periodic) o << fmt::format("Lattice=\"{0:.17g} 0 0 0 {0:.17g} 0 0 0 {0:.17g}\" pbc=\"T T T\" ", f.box_m);
  else o << "pbc=\"F F F\" ";
  o << fmt::format("Time={:.17g} step={} Properties={}\n", f.time_s, f.step, props);
  const ViewField* body = f.point_field("type");
  std::string line;
  for (std::size_t i = 0; i < n; ++i) {
    line = fmt::format("body{} {:.17g} {:.17g} {:.17g}", body ? static_cast<int>(body->values[i]) : 0, f.position_m[3 * i],
                       f.position_m[3 * i + 1], f.position_m[3 * i + 2]);
    for (const ViewField& p : f.point_fields)
      for (int k = 0; k < p.components; ++k) {
        const double v = p.values[i * p.components + k];
        line += p.integer ? fmt::format(" {}", static_cast<int64_t>(v)) : fmt::format(" {:.17g}", v);
      }
    o << line << '\n';
  }
}

}  // namespace

void write_xyz(const std::string& path, const std::function<bool(ViewFrame&)>& next_frame) {
  write_atomically(path, [&](std::ostream& o) {
    ViewFrame f;
    while (next_frame(f)) write_frame(o, f);
  });
}

}  // namespace dustagg
