#include "dustagg/io/record.hpp"

#include <fmt/format.h>
#include <xxhash.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "dustagg/io/atomic_file.hpp"

namespace dustagg {

namespace {

// The checksum is the header's last key, so that its 16 digits sit at a fixed place from the
// header's end and the hash can cover everything else, header included.
constexpr std::string_view kChecksumKey = ",\"checksum\":\"xxh64:";
constexpr std::size_t kDigits = 16;
constexpr std::size_t kSuffix = kChecksumKey.size() + kDigits + 2;  // digits, then "}

std::string hex16(uint64_t v) { return fmt::format("{:016x}", v); }

bool checked_mul(std::size_t a, std::size_t b, std::size_t& out) { return !__builtin_mul_overflow(a, b, &out); }

}  // namespace

std::size_t dtype_size(std::string_view d) {
  if (d == "<f8" || d == "<i8" || d == "<u8") return 8;
  if (d == "<f4" || d == "<i4" || d == "<u4") return 4;
  if (d == "|u1" || d == "|i1") return 1;
  return 0;
}

uint64_t record_checksum(std::string_view bytes, std::size_t digits_at) {
  const std::unique_ptr<XXH64_state_t, decltype(&XXH64_freeState)> st(XXH64_createState(), &XXH64_freeState);
  XXH64_reset(st.get(), 0);
  const std::string zeros(kDigits, '0');
  XXH64_update(st.get(), bytes.data(), digits_at);
  XXH64_update(st.get(), zeros.data(), kDigits);
  XXH64_update(st.get(), bytes.data() + digits_at + kDigits, bytes.size() - digits_at - kDigits);
  return XXH64_digest(st.get());
}

namespace {

// The header's text with the arrays table, data_bytes and the checksum key (digits '0') added.
std::string header_text(const RecordFormat& f, nlohmann::json header, const std::vector<ArrayOut>& arrays) {
  nlohmann::json table = nlohmann::json::array();
  std::size_t offset = 0;
  for (const auto& a : arrays) {
    table.push_back({{"name", a.name}, {"dtype", a.dtype}, {"shape", {a.rows, a.cols}}, {"offset", offset}});
    offset += a.rows * a.cols * dtype_size(a.dtype);
  }
  header["format"] = f.format;
  header["format_version"] = f.version;
  header["arrays"] = table;
  header["data_bytes"] = offset;
  header.erase("checksum");
  std::string text = header.dump();
  text.pop_back();  // the closing brace: the checksum goes last
  text += kChecksumKey;
  text += std::string(kDigits, '0') + "\"}";
  return text;
}

std::size_t array_bytes(const ArrayOut& a) { return a.rows * a.cols * dtype_size(a.dtype); }

}  // namespace

std::string encode_record(const RecordFormat& f, nlohmann::json header, const std::vector<ArrayOut>& arrays) {
  const std::string text = header_text(f, std::move(header), arrays);
  const uint64_t len = text.size();
  std::string out(f.magic);
  out.append(reinterpret_cast<const char*>(&len), 8);
  out.append(text);
  for (const auto& a : arrays)
    if (const std::size_t bytes = array_bytes(a)) out.append(static_cast<const char*>(a.data), bytes);
  const std::size_t digits_at = f.magic.size() + 8 + text.size() - kDigits - 2;
  out.replace(digits_at, kDigits, hex16(record_checksum(out, digits_at)));
  return out;
}

void write_record(const std::string& path, const RecordFormat& f, nlohmann::json header, const std::vector<ArrayOut>& arrays) {
  std::string text = header_text(f, std::move(header), arrays);
  const uint64_t len = text.size();
  // Hash in file order (magic, length, header with the digits as '0', data), then write: the
  // arrays are streamed, never copied (a checkpoint may hold 10^6 monomers).
  const std::unique_ptr<XXH64_state_t, decltype(&XXH64_freeState)> st(XXH64_createState(), &XXH64_freeState);
  XXH64_reset(st.get(), 0);
  XXH64_update(st.get(), f.magic.data(), f.magic.size());
  XXH64_update(st.get(), &len, 8);
  XXH64_update(st.get(), text.data(), text.size());
  for (const auto& a : arrays) XXH64_update(st.get(), a.data, array_bytes(a));
  text.replace(text.size() - kDigits - 2, kDigits, hex16(XXH64_digest(st.get())));

  write_atomically(path, [&](std::ostream& o) {
    o.write(f.magic.data(), static_cast<std::streamsize>(f.magic.size()));
    o.write(reinterpret_cast<const char*>(&len), 8);
    o << text;
    for (const auto& a : arrays) o.write(static_cast<const char*>(a.data), static_cast<std::streamsize>(array_bytes(a)));
  }, true);
}

std::string read_whole_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path, "cannot open (missing file?)");
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path, "is not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open for reading");
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(path, "cannot read its size");
  std::string raw(size, '\0');
  if (!in.read(raw.data(), static_cast<std::streamsize>(size))) throw InputError(path, "cannot read (I/O error)");
  return raw;
}

RecordReader::RecordReader(const std::string& path, const RecordFormat& f) : RecordReader(path, f, read_whole_file(path)) {}

RecordReader::RecordReader(const std::string& path, const RecordFormat& f, std::string bytes)
    : path_(path), raw_(std::move(bytes)) {

  const std::string noun(f.format);
  const std::size_t m = f.magic.size();
  if (raw_.size() < m || std::string_view(raw_).substr(0, m) != f.magic) fail("not a " + noun + " file (bad magic)");
  if (raw_.size() < m + 8) fail("truncated before the header length");
  uint64_t len = 0;
  std::memcpy(&len, raw_.data() + m, 8);
  if (len > raw_.size() - m - 8) fail(fmt::format("truncated header (claims {} bytes, the file has {} after the magic)", len, raw_.size() - m - 8));
  data_begin_ = m + 8 + static_cast<std::size_t>(len);
  const std::string_view text(raw_.data() + m + 8, static_cast<std::size_t>(len));
  header_ = nlohmann::json::parse(text.begin(), text.end(), nullptr, false);
  if (header_.is_discarded() || !header_.is_object()) fail("corrupt header (not a JSON object)");

  const auto& format = field(header_, "format");
  if (!format.is_string() || format.get<std::string>() != f.format)
    fail(fmt::format("header's format is {}, expected \"{}\"", format.dump(), noun));
  const auto& ver = field(header_, "format_version");
  if (!ver.is_number_integer()) fail("format_version is not an integer");
  if (ver.get<int64_t>() > f.version)
    fail(fmt::format("format version {} is newer than this program supports ({}); upgrade dustagg", ver.get<int64_t>(), f.version));
  if (ver.get<int64_t>() < 1) fail(fmt::format("invalid format_version {}", ver.get<int64_t>()));
  version_ = static_cast<int>(ver.get<int64_t>());

  if (header_.contains("checksum")) {
    const auto& c = header_["checksum"];
    const std::size_t at = m + 8 + text.size() - kDigits - 2;
    const bool framed = text.size() >= kSuffix && text.substr(text.size() - kSuffix, kChecksumKey.size()) == kChecksumKey &&
                        text.substr(text.size() - 2) == "\"}" && c.is_string() &&
                        c.get<std::string>() == "xxh64:" + std::string(text.substr(text.size() - kDigits - 2, kDigits));
    if (!framed) fail("checksum field is malformed (not the header's last key \"xxh64:<16 hex digits>\")");
    const std::string stored(text.substr(text.size() - kDigits - 2, kDigits));
    const std::string computed = hex16(record_checksum(raw_, at));
    if (stored != computed)
      fail(fmt::format("checksum mismatch (stored {}, computed {}): the file was changed or damaged after it was written",
                       stored, computed));
    checksummed_ = true;
  } else if (version_ >= f.checksum_since) {
    fail(fmt::format("has no checksum, which format version {} requires (damaged header?)", version_));
  } else {
    fmt::print(stderr, "dustagg: warning: {}: no checksum (format version {}, written before checksums): "
                       "corruption cannot be detected\n", path_, version_);
  }

  const int64_t data_bytes = integer(header_, "data_bytes", 0, INT64_MAX);
  const std::size_t have = raw_.size() - data_begin_;
  if (static_cast<uint64_t>(data_bytes) < have)
    fail(fmt::format("{} trailing bytes after the data block of {} bytes", have - data_bytes, data_bytes));
  if (static_cast<uint64_t>(data_bytes) > have)
    fail(fmt::format("truncated: the data block has {} of its {} bytes", have, data_bytes));

  const auto& table = field(header_, "arrays");
  if (!table.is_array()) fail("the arrays table is not a list");
  for (const auto& e : table) {
    if (!e.is_object()) fail("an entry of the arrays table is not an object");
    const auto& name = field(e, "name", "arrays entry");
    if (!name.is_string() || name.get<std::string>().empty()) fail("an entry of the arrays table has no name");
    Entry en;
    en.name = name.get<std::string>();
    const std::string where = "array '" + en.name + "'";
    for (const auto& other : entries_)
      if (other.name == en.name) fail(where + " appears twice in the arrays table");
    const auto& dt = field(e, "dtype", where);
    en.dtype = dt.is_string() ? dt.get<std::string>() : dt.dump();
    if (!dt.is_string() || dtype_size(en.dtype) == 0) fail(where + ": unknown dtype " + dt.dump());
    const auto& shape = field(e, "shape", where);
    if (!shape.is_array() || shape.size() != 2 || !shape[0].is_number_unsigned() || !shape[1].is_number_unsigned())
      fail(where + ": shape " + shape.dump() + " is not [rows, cols]");
    en.rows = shape[0].get<std::size_t>();
    en.cols = shape[1].get<std::size_t>();
    en.offset = static_cast<std::size_t>(integer(e, "offset", 0, data_bytes, where));
    std::size_t elems = 0;
    if (!checked_mul(en.rows, en.cols, elems) || !checked_mul(elems, dtype_size(en.dtype), en.bytes) ||
        en.bytes > static_cast<std::size_t>(data_bytes) - en.offset)
      fail(fmt::format("{}: shape {} at offset {} does not fit in the data block of {} bytes", where, shape.dump(),
                       en.offset, data_bytes));
    entries_.push_back(en);
  }
  std::vector<const Entry*> by_offset;
  for (const auto& e : entries_) if (e.bytes > 0) by_offset.push_back(&e);
  std::sort(by_offset.begin(), by_offset.end(), [](const Entry* a, const Entry* b) { return a->offset < b->offset; });
  for (std::size_t k = 1; k < by_offset.size(); ++k)
    if (by_offset[k]->offset < by_offset[k - 1]->offset + by_offset[k - 1]->bytes)
      fail("arrays '" + by_offset[k - 1]->name + "' and '" + by_offset[k]->name + "' overlap");
}

bool RecordReader::has(const std::string& name) const {
  return std::any_of(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.name == name; });
}

std::size_t RecordReader::rows(const std::string& name) const {
  const auto it = std::find_if(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.name == name; });
  if (it == entries_.end()) fail("lacks the array '" + name + "'");
  return it->rows;
}

const char* RecordReader::locate(const std::string& name, std::string_view dtype, std::size_t rows, std::size_t cols,
                                 std::size_t elem_bytes) const {
  const auto it = std::find_if(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.name == name; });
  if (it == entries_.end()) fail("lacks the array '" + name + "'");
  if (it->dtype != dtype)
    fail(fmt::format("array '{}' has dtype {}; this reader needs {}", name, it->dtype, dtype));
  if (it->rows != rows || it->cols != cols)
    fail(fmt::format("array '{}' has shape [{}, {}]; the header's counts need [{}, {}]", name, it->rows, it->cols, rows, cols));
  if (cols * dtype_size(dtype) != elem_bytes)
    throw std::logic_error("record: array '" + name + "' read into a type of another size");
  return raw_.data() + data_begin_ + it->offset;
}

const nlohmann::json& RecordReader::field(const nlohmann::json& obj, const std::string& key, const std::string& where) const {
  if (!obj.is_object() || !obj.contains(key))
    fail("header lacks " + (where.empty() ? std::string() : where + " ") + "field '" + key + "'");
  return obj[key];
}

double RecordReader::number(const nlohmann::json& obj, const std::string& key, const std::string& where) const {
  const auto& v = field(obj, key, where);
  if (!v.is_number()) fail("header field '" + key + "' " + (where.empty() ? "" : "of " + where + " ") + "is not a number: " + v.dump());
  return v.get<double>();
}

int64_t RecordReader::integer(const nlohmann::json& obj, const std::string& key, int64_t lo, int64_t hi,
                              const std::string& where) const {
  const auto& v = field(obj, key, where);
  const std::string name = "header field '" + key + "'" + (where.empty() ? "" : " of " + where);
  if (!v.is_number_integer()) fail(name + " is not an integer: " + v.dump());
  if (v.is_number_unsigned() && v.get<uint64_t>() > static_cast<uint64_t>(INT64_MAX)) fail(name + " is out of range");
  const int64_t x = v.get<int64_t>();
  if (x < lo || x > hi) fail(fmt::format("{} = {} is outside [{}, {}]", name, x, lo, hi));
  return x;
}

}  // namespace dustagg
