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
#include <span>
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
    for (std::size_t i = 0; i < values.size(); ++i)
      o_ << fmt::format("{:.{}e}", values[i], digits) << ((i + 1) % comps == 0 ? '\n' : ' ');
    o_ << "</DataArray>\n";
  }
  template <class T, class Alloc>
  void ints(const char* type, const char* name, const std::vector<T, Alloc>& values) {
    open(type, name, 1);
    if (e_ != VtkEncoding::Ascii) return blob(values.data(), values.size() * sizeof(T));
    for (T v : values) o_ << static_cast<int64_t>(v) << '\n';
    o_ << "</DataArray>\n";
  }

 private:
  void open(const char* type, const char* name, int comps) {
    o_ << "<DataArray type=\"" << type << "\"";
    if (*name) o_ << " Name=\"" << name << "\"";
    if (comps > 1) o_ << " NumberOfComponents=\"" << comps << "\"";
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
};

template <class F>
std::vector<double> flat(std::span<const Vec3> v, F&& unit) {
  std::vector<double> out;
  out.reserve(3 * v.size());
  for (const Vec3& a : v) { out.push_back(unit(a.x)); out.push_back(unit(a.y)); out.push_back(unit(a.z)); }
  return out;
}

}  // namespace

std::vector<double> coordination_numbers(const Aggregate& agg) {
  std::vector<double> z(agg.size(), 0.0);
  for (const auto& p : agg.contacts.pair) { z[p[0]] += 1; z[p[1]] += 1; }
  return z;
}

void write_vtp(const std::string& path, const Aggregate& agg, const MaterialConstants& c,
               const std::vector<ScalarArray>& extra, VtkEncoding encoding) {
  if (encoding == VtkEncoding::Zlib && !DUSTAGG_HAVE_ZLIB)
    throw InputError("--encoding zlib", "this build has no zlib (Debian zlib1g-dev, then configure again)");
  const std::size_t n = agg.size();
  const auto z = coordination_numbers(agg);
  std::size_t ncomp = 0;
  const auto comp = component_labels(n, agg.contacts, &ncomp);
  std::vector<int32_t> type(agg.particles.body.begin(), agg.particles.body.end()), zi(z.begin(), z.end()),
      comp_i(comp.begin(), comp.end());
  std::vector<int64_t> connectivity(n), offsets(n);
  for (std::size_t i = 0; i < n; ++i) { connectivity[i] = static_cast<int64_t>(i); offsets[i] = static_cast<int64_t>(i + 1); }
  write_atomically(path, [&](std::ostream& o) {
    VtpArrays a(o, encoding);
    o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\""
      << (encoding == VtkEncoding::Zlib ? " compressor=\"vtkZLibDataCompressor\"" : "") << ">\n<PolyData>\n";
    o << fmt::format("<Piece NumberOfPoints=\"{}\" NumberOfVerts=\"{}\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n", n, n);
    o << "<Points>\n";
    a.f64("", 3, flat(agg.particles.x, [&](double x) { return x * c.delta_c_m; }), 10);
    o << "</Points>\n<PointData>\n";
    a.ints("Int32", "id", agg.particles.id);
    a.f64("radius", 1, std::vector<double>(n, c.r1 * c.delta_c_m));
    a.ints("Int32", "type", type);
    a.ints("Int32", "aggregate_id", comp_i);
    a.ints("Int32", "coordination", zi);
    a.f64("v", 3, flat(agg.particles.v, [&](double v) { return v * c.v_unit_m_s; }));
    a.f64("omega", 3, flat(agg.particles.omega, [&](double w) { return w / c.t_c_s; }));
    for (const ScalarArray& e : extra) a.f64(e.name.c_str(), 1, e.values);
    o << "</PointData>\n<Verts>\n";
    a.ints("Int64", "connectivity", connectivity);
    a.ints("Int64", "offsets", offsets);
    o << "</Verts>\n</Piece>\n</PolyData>\n</VTKFile>\n";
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
