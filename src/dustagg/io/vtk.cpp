#include "dustagg/io/vtk.hpp"

#include <fmt/format.h>

#include <ostream>

#include "dustagg/io/atomic_file.hpp"

namespace dustagg {

std::vector<double> coordination_numbers(const Aggregate& agg) {
  std::vector<double> z(agg.size(), 0.0);
  for (const auto& p : agg.contacts.pair) { z[p[0]] += 1; z[p[1]] += 1; }
  return z;
}

void write_vtp(const std::string& path, const Aggregate& agg, const MaterialConstants& c,
               const std::vector<ScalarArray>& extra) {
  const std::size_t n = agg.size();
  const auto z = coordination_numbers(agg);
  std::size_t ncomp = 0;
  const auto comp = component_labels(n, agg.contacts, &ncomp);
  write_atomically(path, [&](std::ostream& o) {
    o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n<PolyData>\n";
    o << fmt::format("<Piece NumberOfPoints=\"{}\" NumberOfVerts=\"{}\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n", n, n);
    o << "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (const Vec3& x : agg.particles.x) o << fmt::format("{:.10e} {:.10e} {:.10e}\n", x.x * c.delta_c_m, x.y * c.delta_c_m, x.z * c.delta_c_m);
    o << "</DataArray>\n</Points>\n<PointData>\n";
    o << "<DataArray type=\"Int32\" Name=\"id\" format=\"ascii\">\n";
    for (int32_t id : agg.particles.id) o << id << '\n';
    o << "</DataArray>\n<DataArray type=\"Float64\" Name=\"radius\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < n; ++i) o << fmt::format("{:.6e}\n", c.r1 * c.delta_c_m);
    o << "</DataArray>\n<DataArray type=\"Int32\" Name=\"type\" format=\"ascii\">\n";
    for (uint8_t b : agg.particles.body) o << static_cast<int>(b) << '\n';
    o << "</DataArray>\n<DataArray type=\"Int32\" Name=\"aggregate_id\" format=\"ascii\">\n";
    for (std::size_t l : comp) o << l << '\n';
    o << "</DataArray>\n<DataArray type=\"Int32\" Name=\"coordination\" format=\"ascii\">\n";
    for (double v : z) o << static_cast<int>(v) << '\n';
    o << "</DataArray>\n<DataArray type=\"Float64\" Name=\"v\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (const Vec3& v : agg.particles.v) o << fmt::format("{:.6e} {:.6e} {:.6e}\n", v.x * c.v_unit_m_s, v.y * c.v_unit_m_s, v.z * c.v_unit_m_s);
    o << "</DataArray>\n<DataArray type=\"Float64\" Name=\"omega\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (const Vec3& w : agg.particles.omega) o << fmt::format("{:.6e} {:.6e} {:.6e}\n", w.x / c.t_c_s, w.y / c.t_c_s, w.z / c.t_c_s);
    o << "</DataArray>\n";
    for (const ScalarArray& a : extra) {
      o << "<DataArray type=\"Float64\" Name=\"" << a.name << "\" format=\"ascii\">\n";
      for (double v : a.values) o << fmt::format("{:.6e}\n", v);
      o << "</DataArray>\n";
    }
    o << "</PointData>\n<Verts>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < n; ++i) o << i << '\n';
    o << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < n; ++i) o << i + 1 << '\n';
    o << "</DataArray>\n</Verts>\n</Piece>\n</PolyData>\n</VTKFile>\n";
  });
}

void write_pvd(const std::string& path, const std::vector<PvdEntry>& entries) {
  write_atomically(path, [&](std::ostream& o) {
    o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n<Collection>\n";
    for (const PvdEntry& e : entries)
      o << fmt::format("<DataSet timestep=\"{:.6e}\" group=\"\" part=\"0\" file=\"{}\"/>\n", e.time_s, e.file);
    o << "</Collection>\n</VTKFile>\n";
  });
}

}  // namespace dustagg
