#include "dustagg/io/gsd_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>
#include <stdexcept>

#include "dustagg/io/atomic_file.hpp"

namespace dustagg {

namespace {

// The file layer's chunk types.
constexpr uint8_t kUInt8 = 1, kUInt32 = 3, kUInt64 = 4, kInt8 = 5, kInt32 = 7, kFloat = 9, kDouble = 10;
constexpr uint64_t kMagic = 0x65DF65DF65DF65DFull;
constexpr uint32_t kFileLayer = 2u << 16, kHoomdSchema = (1u << 16) | 4u;
constexpr std::size_t kHeaderBytes = 256, kNameBlock = 64;

template <class T> void put(std::string& s, T v) { s.append(reinterpret_cast<const char*>(&v), sizeof v); }

// Type names as the hoomd schema stores them: one row of int8 per name, zero-padded.
std::vector<int8_t> name_table(const std::vector<std::string>& names, uint32_t& width) {
  width = 1;
  for (const auto& n : names) width = std::max<uint32_t>(width, static_cast<uint32_t>(n.size() + 1));
  std::vector<int8_t> out(names.size() * width, 0);
  for (std::size_t k = 0; k < names.size(); ++k) std::memcpy(out.data() + k * width, names[k].data(), names[k].size());
  return out;
}

}  // namespace

GsdWriter::GsdWriter(std::ostream& out) : out_(out) {
  const std::string header(kHeaderBytes, '\0');  // rewritten by finish()
  out_.write(header.data(), static_cast<std::streamsize>(header.size()));
  at_ = kHeaderBytes;
}

uint16_t GsdWriter::name_id(const std::string& name) {
  const auto it = std::find(names_.begin(), names_.end(), name);
  if (it != names_.end()) return static_cast<uint16_t>(it - names_.begin());
  if (names_.size() == 0xffff) throw std::runtime_error("gsd: more than 65535 chunk names");
  names_.push_back(name);
  return static_cast<uint16_t>(names_.size() - 1);
}

void GsdWriter::chunk(const std::string& name, uint8_t type, uint64_t n, uint32_t m, const void* data, std::size_t bytes) {
  // Chunks of no rows are written too (as the gsd package's writer does): a missing chunk would
  // be read as frame 0's.
  index_.push_back({frame_, n, at_, m, name_id(name), type});
  out_.write(static_cast<const char*>(data), static_cast<std::streamsize>(bytes));
  at_ += bytes;
}

void GsdWriter::field(const std::string& prefix, const ViewField& f, std::size_t rows) {
  const auto m = static_cast<uint32_t>(std::max(1, f.components));
  if (f.integer) chunk(prefix + f.name, kInt32, rows, m, std::vector<int32_t>(f.values.begin(), f.values.end()));
  else chunk(prefix + f.name, kDouble, rows, m, f.values);
}

void GsdWriter::add_frame(const ViewFrame& f) {
  const std::size_t n = f.size(), nb = f.contacts.size();
  chunk("configuration/step", kUInt64, 1, 1, std::vector<uint64_t>{static_cast<uint64_t>(std::max<int64_t>(0, f.step))});
  chunk("configuration/dimensions", kUInt8, 1, 1, std::vector<uint8_t>{3});
  std::vector<float> box{0, 0, 0, 0, 0, 0};
  for (int k = 0; k < 3; ++k) {
    double extent = 0, r = 0;
    for (std::size_t i = 0; i < n; ++i) extent = std::max(extent, std::abs(f.position_m[3 * i + k]));
    if (const ViewField* radius = f.point_field("radius"); radius && n) r = *std::max_element(radius->values.begin(), radius->values.end());
    box[k] = static_cast<float>(f.periodic ? f.box_m : 2 * (extent + r));
  }
  chunk("configuration/box", kFloat, 6, 1, box);

  chunk("particles/N", kUInt32, 1, 1, std::vector<uint32_t>{static_cast<uint32_t>(n)});
  std::vector<uint32_t> typeid_(n, 0);
  std::vector<std::string> types{"body0"};
  if (const ViewField* body = f.point_field("type")) {
    std::set<int> bodies(body->values.begin(), body->values.end());
    types.clear();
    for (int b : bodies) types.push_back("body" + std::to_string(b));
    for (std::size_t i = 0; i < n; ++i)
      typeid_[i] = static_cast<uint32_t>(std::distance(bodies.begin(), bodies.find(static_cast<int>(body->values[i]))));
  }
  uint32_t width = 0;
  const auto type_names = name_table(types, width);
  chunk("particles/types", kInt8, types.size(), width, type_names);
  chunk("particles/typeid", kUInt32, n, 1, typeid_);
  chunk("particles/position", kFloat, n, 3, std::vector<float>(f.position_m.begin(), f.position_m.end()));
  if (const ViewField* radius = f.point_field("radius")) {
    std::vector<float> d(n);
    for (std::size_t i = 0; i < n; ++i) d[i] = static_cast<float>(2 * radius->values[i]);
    chunk("particles/diameter", kFloat, n, 1, d);
  }
  if (const ViewField* v = f.point_field("v"); v && v->components == 3)
    chunk("particles/velocity", kFloat, n, 3, std::vector<float>(v->values.begin(), v->values.end()));

  chunk("bonds/N", kUInt32, 1, 1, std::vector<uint32_t>{static_cast<uint32_t>(nb)});
  const auto bond_names = name_table({kContactModeNames.begin(), kContactModeNames.end()}, width);
  chunk("bonds/types", kInt8, kContactModeNames.size(), width, bond_names);
  std::vector<uint32_t> group, bond_type(nb, 0);
  group.reserve(2 * nb);
  for (const auto& c : f.contacts) { group.push_back(static_cast<uint32_t>(c[0])); group.push_back(static_cast<uint32_t>(c[1])); }
  if (const ViewField* mode = f.contact_field("contact_state"))
    for (std::size_t k = 0; k < nb; ++k) bond_type[k] = static_cast<uint32_t>(mode->values[k]);
  chunk("bonds/typeid", kUInt32, nb, 1, bond_type);
  chunk("bonds/group", kUInt32, nb, 2, group);

  chunk("log/time_s", kDouble, 1, 1, std::vector<double>{f.time_s});
  for (const ViewField& p : f.point_fields) field("log/particles/", p, n);
  for (const ViewField& c : f.contact_fields) field("log/bonds/", c, nb);
  ++frame_;
}

void GsdWriter::finish() {
  // The index sorted by frame, then name id, as version 2 readers search it.
  std::stable_sort(index_.begin(), index_.end(),
                   [](const Entry& a, const Entry& b) { return a.frame != b.frame ? a.frame < b.frame : a.id < b.id; });
  std::string index;
  for (const Entry& e : index_) {
    put(index, e.frame); put(index, e.n); put(index, static_cast<int64_t>(e.location)); put(index, e.m);
    put(index, e.id); put(index, e.type); put(index, static_cast<uint8_t>(0));
  }
  std::string names;
  for (const auto& n : names_) { names += n; names += '\0'; }
  names.resize((names.size() / kNameBlock + 1) * kNameBlock, '\0');  // at least one 0 byte ends the list
  const uint64_t index_at = at_, names_at = at_ + index.size();
  out_.write(index.data(), static_cast<std::streamsize>(index.size()));
  out_.write(names.data(), static_cast<std::streamsize>(names.size()));
  std::string header;
  put(header, kMagic); put(header, index_at); put(header, static_cast<uint64_t>(index_.size()));
  put(header, names_at); put(header, static_cast<uint64_t>(names.size() / kNameBlock));
  put(header, kHoomdSchema); put(header, kFileLayer);
  std::string application = "dustagg", schema = "hoomd";
  application.resize(64, '\0'); schema.resize(64, '\0');
  header += application + schema;
  header.resize(kHeaderBytes, '\0');
  out_.seekp(0);
  out_.write(header.data(), static_cast<std::streamsize>(header.size()));
  out_.seekp(0, std::ios::end);
  if (!out_) throw std::runtime_error("gsd: the file could not be written");
}

void write_gsd(const std::string& path, const std::function<bool(ViewFrame&)>& next_frame) {
  write_atomically(path, [&](std::ostream& o) {
    GsdWriter w(o);
    ViewFrame f;
    while (next_frame(f)) w.add_frame(f);
    w.finish();
  }, true);
}

}  // namespace dustagg
