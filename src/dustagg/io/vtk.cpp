#include "dustagg/io/vtk.hpp"

#include <fmt/format.h>

#include "dustagg/build_features.hpp"
#if DUSTAGG_HAVE_ZLIB
#include <zlib.h>
#endif

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <ostream>
#include <stdexcept>

#include "dustagg/io/atomic_file.hpp"
#include "dustagg/io/input_error.hpp"

namespace dustagg {

namespace {

// RFC 4648 base64, padded (VTK's inline binary arrays).
std::string base64(const std::string& bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t k = std::min<std::size_t>(3, bytes.size() - i);
    uint32_t w = 0;
    for (std::size_t j = 0; j < 3; ++j) w = (w << 8) | (j < k ? static_cast<unsigned char>(bytes[i + j]) : 0u);
    for (std::size_t j = 0; j < 4; ++j) out += j <= k ? kAlphabet[(w >> (18 - 6 * j)) & 63] : '=';
  }
  return out;
}

// VTK's zlib-compressed binary (vtkZLibDataCompressor): the bytes cut into blocks of kBlock,
// each deflated on its own, after a header of UInt32 words [blocks, block size, size of the
// last partial block (0: none), compressed size of each block]. Inline, header and blocks are
// base64-encoded separately, as VTK's own writer does and its reader expects.
constexpr std::size_t kBlock = 1 << 15;  // VTK's default block size

std::string zlib_blob(const char* data, std::size_t bytes) {
#if !DUSTAGG_HAVE_ZLIB
  (void)data, (void)bytes;
  throw std::logic_error("vtk: zlib encoding in a build without zlib");  // write_vtp refuses first
#else
  const std::size_t blocks = (bytes + kBlock - 1) / kBlock;
  std::vector<uint32_t> header{static_cast<uint32_t>(blocks), static_cast<uint32_t>(kBlock),
                               static_cast<uint32_t>(bytes % kBlock)};
  std::string deflated;
  for (std::size_t b = 0; b < blocks; ++b) {
    const std::size_t len = std::min(kBlock, bytes - b * kBlock);
    uLongf out_len = compressBound(static_cast<uLong>(len));
    std::string out(out_len, '\0');
    if (compress2(reinterpret_cast<Bytef*>(out.data()), &out_len, reinterpret_cast<const Bytef*>(data + b * kBlock),
                  static_cast<uLong>(len), Z_BEST_COMPRESSION) != Z_OK)
      throw std::runtime_error("vtk: zlib compression failed");
    deflated.append(out.data(), out_len);
    header.push_back(static_cast<uint32_t>(out_len));
  }
  return base64(std::string(reinterpret_cast<const char*>(header.data()), header.size() * 4)) + base64(deflated);
#endif
}

class VtpArrays {
 public:
  VtpArrays(std::ostream& o, VtkEncoding e) : o_(o), e_(e) {}

  // values: rows x comps; `digits` only for ascii (binary keeps every bit).
  void f64(const char* name, int comps, const std::vector<double>& values, int digits = 6) {
    open("Float64", name, comps);
    if (e_ != VtkEncoding::Ascii) return blob(values.data(), values.size() * sizeof(double));
    // Zeros (the monomers' cells in the contact arrays, bodies at rest) as "0": a fifth of a snapshot.
    for (std::size_t i = 0; i < values.size(); ++i)
      o_ << (values[i] == 0 ? std::string("0") : fmt::format("{:.{}e}", values[i], digits)) << ((i + 1) % comps == 0 ? '\n' : ' ');
    o_ << "</DataArray>\n";
  }
  template <class T, class Alloc>
  void ints(const char* type, const char* name, const std::vector<T, Alloc>& values) {
    open(type, name, 1);
    if (e_ != VtkEncoding::Ascii) return blob(values.data(), values.size() * sizeof(T));
    for (T v : values) o_ << static_cast<int64_t>(v) << '\n';
    o_ << "</DataArray>\n";
  }

  // Field data (one tuple, which VTK's reader must be told).
  void single_tuples(bool on) { one_tuple_ = on; }

 private:
  void open(const char* type, const char* name, int comps) {
    o_ << "<DataArray type=\"" << type << "\"";
    if (*name) o_ << " Name=\"" << name << "\"";
    if (comps > 1) o_ << " NumberOfComponents=\"" << comps << "\"";
    if (one_tuple_) o_ << " NumberOfTuples=\"1\"";
    o_ << " format=\"" << (e_ == VtkEncoding::Ascii ? "ascii" : "binary") << "\">\n";
  }
  // VTK's inline binary: base64 of a UInt32 byte count followed by the raw little-endian
  // values, or the compressed blocks above.
  void blob(const void* data, std::size_t bytes) {
    if (e_ == VtkEncoding::Zlib) {
      o_ << zlib_blob(static_cast<const char*>(data), bytes) << "\n</DataArray>\n";
      return;
    }
    std::string raw(4 + bytes, '\0');
    const auto count = static_cast<uint32_t>(bytes);
    std::memcpy(raw.data(), &count, 4);
    if (bytes) std::memcpy(raw.data() + 4, data, bytes);
    o_ << base64(raw) << "\n</DataArray>\n";
  }
  std::ostream& o_;
  VtkEncoding e_;
  bool one_tuple_ = false;
};

// Cell values over all cells: `fill` for each monomer's vertex cell, then the contacts'.
std::vector<double> over_cells(std::size_t n, double fill, const std::vector<double>& contact_values) {
  std::vector<double> out(n, fill);
  out.insert(out.end(), contact_values.begin(), contact_values.end());
  return out;
}

void write_field(VtpArrays& a, const ViewField& f) {
  if (f.integer) a.ints("Int32", f.name.c_str(), std::vector<int32_t>(f.values.begin(), f.values.end()));
  else a.f64(f.name.c_str(), f.components, f.values);
}

}  // namespace

void write_vtp(const std::string& path, const ViewFrame& f, VtkEncoding encoding) {
  if (encoding == VtkEncoding::Zlib && !DUSTAGG_HAVE_ZLIB)
    throw InputError("--encoding zlib", "this build has no zlib (Debian zlib1g-dev, then configure again)");
  const std::size_t n = f.size(), m = f.contacts.size();
  std::vector<int64_t> connectivity(n), offsets(n), line_points, line_offsets;
  for (std::size_t i = 0; i < n; ++i) { connectivity[i] = static_cast<int64_t>(i); offsets[i] = static_cast<int64_t>(i + 1); }
  line_points.reserve(2 * m);
  line_offsets.reserve(m);
  for (std::size_t k = 0; k < m; ++k) {
    line_points.push_back(f.contacts[k][0]);
    line_points.push_back(f.contacts[k][1]);
    line_offsets.push_back(static_cast<int64_t>(2 * (k + 1)));
  }
  write_atomically(path, [&](std::ostream& o) {
    VtpArrays a(o, encoding);
    o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\""
      << (encoding == VtkEncoding::Zlib ? " compressor=\"vtkZLibDataCompressor\"" : "") << ">\n<PolyData>\n";
    if (f.step >= 0) {
      o << "<FieldData>\n";
      a.single_tuples(true);
      a.f64("TimeValue", 1, {f.time_s}, 9);
      a.ints("Int64", "step", std::vector<int64_t>{f.step});
      a.single_tuples(false);
      o << "</FieldData>\n";
    }
    o << fmt::format("<Piece NumberOfPoints=\"{}\" NumberOfVerts=\"{}\" NumberOfLines=\"{}\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n",
                     n, n, m);
    o << "<Points>\n";
    a.f64("", 3, f.position_m, 10);
    o << "</Points>\n<PointData>\n";
    for (const ViewField& field : f.point_fields) write_field(a, field);
    o << "</PointData>\n<CellData>\n";
    for (const ViewField& field : f.contact_fields) {
      ViewField cells = field;
      cells.values = over_cells(n, field.name == "contact_state" ? -1.0 : 0.0, field.values);
      write_field(a, cells);
    }
    o << "</CellData>\n<Verts>\n";
    a.ints("Int64", "connectivity", connectivity);
    a.ints("Int64", "offsets", offsets);
    o << "</Verts>\n<Lines>\n";
    a.ints("Int64", "connectivity", line_points);
    a.ints("Int64", "offsets", line_offsets);
    o << "</Lines>\n</Piece>\n</PolyData>\n</VTKFile>\n";
  });
}

void write_vtp(const std::string& path, const Aggregate& agg, const MaterialConstants& c,
               const std::vector<ScalarArray>& extra, VtkEncoding encoding) {
  write_vtp(path, view_of(agg, c, extra), encoding);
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
