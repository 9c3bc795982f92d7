#include "dustagg/io/vtk_reader.hpp"

#include <zlib.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "dustagg/io/input_error.hpp"

namespace dustagg {

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot be read");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The attributes of a tag's text (between the name and '>').
std::map<std::string, std::string> attributes(const std::string& tag) {
  std::map<std::string, std::string> out;
  std::size_t k = 0;
  while ((k = tag.find('=', k)) != std::string::npos) {
    std::size_t b = k;
    while (b > 0 && tag[b - 1] != ' ' && tag[b - 1] != '\n' && tag[b - 1] != '\t') --b;
    const std::size_t q = tag.find('"', k);
    const std::size_t e = q == std::string::npos ? q : tag.find('"', q + 1);
    if (e == std::string::npos) break;
    out[tag.substr(b, k - b)] = tag.substr(q + 1, e - q - 1);
    k = e + 1;
  }
  return out;
}

std::string unbase64(const std::string& text, const std::string& path) {
  static const auto table = [] {
    std::array<int, 256> t{};
    t.fill(-1);
    const char* a = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    for (int i = 0; i < 64; ++i) t[static_cast<unsigned char>(a[i])] = i;
    return t;
  }();
  std::string out;
  uint32_t acc = 0;
  int bits = 0;
  for (char ch : text) {
    if (ch == '=') break;
    const int v = table[static_cast<unsigned char>(ch)];
    if (v < 0) throw InputError(path, "a binary array is not base64");
    acc = (acc << 6) | static_cast<uint32_t>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>((acc >> bits) & 0xff);
    }
  }
  return out;
}

// The raw bytes of a binary array: base64 of a UInt32 byte count and the values, or of VTK's
// zlib header and blocks (io/vtk.cpp writes both the same way).
std::string binary_bytes(const std::string& text, bool zlib, const std::string& path) {
  auto truncated = [&] { return InputError(path, "a binary array is truncated"); };
  if (!zlib) {
    const std::string raw = unbase64(text, path);
    uint32_t n = 0;
    if (raw.size() < 4) throw truncated();
    std::memcpy(&n, raw.data(), 4);
    if (raw.size() < 4 + static_cast<std::size_t>(n)) throw truncated();
    return raw.substr(4, n);
  }
  const std::string first = unbase64(text.substr(0, 16), path);
  if (first.size() < 12) throw truncated();
  uint32_t w[3];
  std::memcpy(w, first.data(), 12);
  const std::size_t blocks = w[0], header_bytes = 4 * (3 + blocks), header_chars = (header_bytes + 2) / 3 * 4;
  if (text.size() < header_chars) throw truncated();
  const std::string header = unbase64(text.substr(0, header_chars), path);
  std::vector<uint32_t> sizes(blocks);
  if (header.size() < header_bytes) throw truncated();
  std::memcpy(sizes.data(), header.data() + 12, 4 * blocks);
  const std::string deflated = unbase64(text.substr(header_chars), path);
  std::string out;
  std::size_t at = 0;
  for (std::size_t b = 0; b < blocks; ++b) {
    const std::size_t want = (b + 1 == blocks && w[2] != 0) ? w[2] : w[1];
    if (at + sizes[b] > deflated.size()) throw truncated();
    std::string block(want, '\0');
    uLongf got = static_cast<uLongf>(want);
    if (uncompress(reinterpret_cast<Bytef*>(block.data()), &got, reinterpret_cast<const Bytef*>(deflated.data() + at),
                   sizes[b]) != Z_OK || got != want)
      throw InputError(path, "a compressed array does not inflate");
    out += block;
    at += sizes[b];
  }
  return out;
}

template <class T>
std::vector<double> as_doubles(const std::string& bytes) {
  std::vector<double> out(bytes.size() / sizeof(T));
  for (std::size_t i = 0; i < out.size(); ++i) {
    T v;
    std::memcpy(&v, bytes.data() + i * sizeof(T), sizeof(T));
    out[i] = static_cast<double>(v);
  }
  return out;
}

struct Array {
  std::string section, type;
  ViewField field;
};

Array parse_array(const std::string& section, const std::map<std::string, std::string>& at, const std::string& body,
                  bool zlib, const std::string& path) {
  Array a;
  a.section = section;
  a.type = at.count("type") ? at.at("type") : "";
  a.field.name = at.count("Name") ? at.at("Name") : "";
  a.field.components = at.count("NumberOfComponents") ? std::stoi(at.at("NumberOfComponents")) : 1;
  a.field.integer = a.type.rfind("Int", 0) == 0 || a.type.rfind("UInt", 0) == 0;
  const std::string format = at.count("format") ? at.at("format") : "";
  if (format == "ascii") {
    std::istringstream in(body);
    std::string word;
    while (in >> word) {
      try {
        a.field.values.push_back(std::stod(word));
      } catch (const std::exception&) {
        throw InputError(path, "array '" + a.field.name + "' holds '" + word + "', not a number");
      }
    }
    return a;
  }
  if (format != "binary") throw InputError(path, "array '" + a.field.name + "' is neither ascii nor binary");
  std::string text;
  for (char ch : body)
    if (ch != ' ' && ch != '\n' && ch != '\r' && ch != '\t') text += ch;
  const std::string bytes = binary_bytes(text, zlib, path);
  if (a.type == "Float64") a.field.values = as_doubles<double>(bytes);
  else if (a.type == "Float32") a.field.values = as_doubles<float>(bytes);
  else if (a.type == "Int32") a.field.values = as_doubles<int32_t>(bytes);
  else if (a.type == "Int64") a.field.values = as_doubles<int64_t>(bytes);
  else if (a.type == "UInt8") a.field.values = as_doubles<uint8_t>(bytes);
  else throw InputError(path, "array '" + a.field.name + "' has type '" + a.type + "', which dustagg does not write");
  return a;
}

}  // namespace

ViewFrame read_vtp(const std::string& path, bool values) {
  const std::string s = slurp(path);
  if (s.find("<VTKFile type=\"PolyData\"") == std::string::npos) throw InputError(path, "is not a VTK PolyData (.vtp) file");
  const bool zlib = s.find("compressor=\"vtkZLibDataCompressor\"") != std::string::npos;
  std::vector<Array> arrays;
  std::string section;
  std::map<std::string, std::string> piece;
  std::size_t k = 0;
  while ((k = s.find('<', k)) != std::string::npos) {
    const std::size_t close = s.find('>', k);
    if (close == std::string::npos) throw InputError(path, "ends inside a tag");
    const std::string tag = s.substr(k + 1, close - k - 1);
    const std::string name = tag.substr(0, tag.find_first_of(" \n\t/"));
    if (name == "DataArray") {
      const std::size_t end = s.find("</DataArray>", close);
      if (end == std::string::npos) throw InputError(path, "ends inside an array");
      if (values) {
        arrays.push_back(parse_array(section, attributes(tag), s.substr(close + 1, end - close - 1), zlib, path));
      } else {
        auto at = attributes(tag);
        const std::string type = at["type"];
        arrays.push_back({section, type, {at["Name"], at.count("NumberOfComponents") ? std::stoi(at["NumberOfComponents"]) : 1,
                                          type.rfind("Int", 0) == 0 || type.rfind("UInt", 0) == 0, {}}});
      }
      k = end + 12;
      continue;
    }
    if (name == "Piece") piece = attributes(tag);
    for (const char* sec : {"FieldData", "Points", "PointData", "CellData", "Verts", "Lines"}) {
      if (name == sec) section = sec;
      if (name == std::string("/") + sec) section.clear();
    }
    k = close + 1;
  }
  if (!piece.count("NumberOfPoints")) throw InputError(path, "has no Piece with a number of points");
  const std::size_t n = std::stoul(piece["NumberOfPoints"]);
  const std::size_t verts = piece.count("NumberOfVerts") ? std::stoul(piece["NumberOfVerts"]) : 0;
  const std::size_t lines = piece.count("NumberOfLines") ? std::stoul(piece["NumberOfLines"]) : 0;
  ViewFrame f;
  if (!values) {
    for (const Array& a : arrays) {
      if (a.section == "PointData") f.point_fields.push_back(a.field);
      if (a.section == "CellData") f.contact_fields.push_back(a.field);
    }
    return f;
  }
  const ViewField *line_points = nullptr, *line_offsets = nullptr;
  for (Array& a : arrays) {
    const std::size_t rows = a.field.values.size() / std::max(1, a.field.components);
    auto rows_must_be = [&](std::size_t want) {
      if (rows != want || a.field.values.size() % std::max(1, a.field.components) != 0)
        throw InputError(path, a.section + " array '" + a.field.name + "' has " + std::to_string(a.field.values.size()) +
                                   " values, not " + std::to_string(want) + " rows");
    };
    if (a.section == "Points") {
      rows_must_be(n);
      f.position_m = a.field.values;
    } else if (a.section == "PointData") {
      rows_must_be(n);
      f.point_fields.push_back(a.field);
    } else if (a.section == "CellData") {
      rows_must_be(verts + lines);
      a.field.values.erase(a.field.values.begin(), a.field.values.begin() + static_cast<std::ptrdiff_t>(verts * a.field.components));
      f.contact_fields.push_back(a.field);
    } else if (a.section == "FieldData" && !a.field.values.empty()) {
      if (a.field.name == "TimeValue") f.time_s = a.field.values[0];
      if (a.field.name == "step") f.step = static_cast<int64_t>(a.field.values[0]);
    } else if (a.section == "Lines") {
      (a.field.name == "connectivity" ? line_points : line_offsets) = &a.field;
    }
  }
  if (f.position_m.size() != 3 * n) throw InputError(path, "has no points array");
  if (lines > 0) {
    if (!line_points || !line_offsets || line_offsets->values.size() != lines || line_points->values.size() != 2 * lines)
      throw InputError(path, "has lines that are not one contact (two points) each");
    for (std::size_t c = 0; c < lines; ++c) {
      const auto i = static_cast<int64_t>(line_points->values[2 * c]), j = static_cast<int64_t>(line_points->values[2 * c + 1]);
      if (line_offsets->values[c] != static_cast<double>(2 * (c + 1)) || i < 0 || j < 0 || i >= static_cast<int64_t>(n) ||
          j >= static_cast<int64_t>(n))
        throw InputError(path, "has lines that are not one contact (two points) each");
      f.contacts.push_back({static_cast<int32_t>(i), static_cast<int32_t>(j)});
    }
  }
  return f;
}

std::vector<PvdEntry> read_pvd(const std::string& path) {
  const std::string s = slurp(path);
  if (s.find("<VTKFile type=\"Collection\"") == std::string::npos) throw InputError(path, "is not a VTK collection (.pvd)");
  std::vector<PvdEntry> out;
  std::size_t k = 0;
  while ((k = s.find("<DataSet", k)) != std::string::npos) {
    const std::size_t close = s.find('>', k);
    if (close == std::string::npos) throw InputError(path, "ends inside a tag");
    auto at = attributes(s.substr(k, close - k));
    if (!at.count("timestep") || !at.count("file")) throw InputError(path, "has a DataSet without timestep and file");
    out.push_back({std::stod(at["timestep"]), at["file"]});
    k = close;
  }
  return out;
}

}  // namespace dustagg
