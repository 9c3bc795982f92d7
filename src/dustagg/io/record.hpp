#pragma once
// The self-checking container of every binary file dustagg writes (.agg files, checkpoints): a
// magic line, the header length (u64 little-endian), a JSON header that carries `format`,
// `format_version`, the `arrays` table and `data_bytes`, the data block, and an XXH64 checksum of
// the whole file kept as the header's last key. One definition of that layout (docs/formats.md),
// so that every reader makes the same checks: framing, version, table against the file's size,
// dtype and shape of each array, checksum. The Python reader (python/dustagg_io.py) mirrors it.
#include <cstddef>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "dustagg/io/input_error.hpp"

namespace dustagg {

// One array to write: name, numpy dtype string, shape (rows, cols), rows * cols elements at data.
struct ArrayOut {
  std::string name, dtype;
  std::size_t rows, cols;
  const void* data;
};

struct RecordFormat {
  std::string_view magic;      // first line of the file, newline included
  std::string_view format;     // the header's "format"
  int version;                 // written; newer ones are refused
  int checksum_since;          // versions from this one on must carry the checksum
};

// Magic, header (with `arrays`, `data_bytes` and the checksum added) and data: the file's bytes.
std::string encode_record(const RecordFormat& fmt, nlohmann::json header, const std::vector<ArrayOut>& arrays);
// The same, written atomically.
void write_record(const std::string& path, const RecordFormat& fmt, nlohmann::json header,
                  const std::vector<ArrayOut>& arrays);

// A whole file's bytes; InputError when it is missing, not a regular file or unreadable.
std::string read_whole_file(const std::string& path);

// Reads and verifies a whole record; every problem is an InputError naming the file (and the
// array). An old file without a checksum (version < checksum_since) reads with a warning on stderr.
class RecordReader {
 public:
  RecordReader(const std::string& path, const RecordFormat& fmt);
  // The record in `bytes` (a file's content, or one built in memory); messages name `path`.
  RecordReader(const std::string& path, const RecordFormat& fmt, std::string bytes);

  const nlohmann::json& header() const { return header_; }
  const std::string& path() const { return path_; }
  int version() const { return version_; }
  bool checksummed() const { return checksummed_; }
  bool has(const std::string& name) const;
  // The table's row count of array `name` (it fits in the file); InputError when absent.
  std::size_t rows(const std::string& name) const;

  // Copies array `name` into v after checking that the table gives it this dtype and shape
  // (rows, cols) and that one T holds cols elements. Nothing is allocated before the checks.
  template <class T, class Alloc>
  void read(const std::string& name, std::string_view dtype, std::size_t rows, std::size_t cols, std::vector<T, Alloc>& v) const {
    const char* src = locate(name, dtype, rows, cols, sizeof(T));
    v.resize(rows);
    if (rows > 0) std::memcpy(static_cast<void*>(v.data()), src, rows * sizeof(T));
  }

  // A header value that must exist and have the given JSON type; InputError names it otherwise.
  const nlohmann::json& field(const nlohmann::json& obj, const std::string& key, const std::string& where = "") const;
  double number(const nlohmann::json& obj, const std::string& key, const std::string& where = "") const;
  int64_t integer(const nlohmann::json& obj, const std::string& key, int64_t lo, int64_t hi, const std::string& where = "") const;
  [[noreturn]] void fail(const std::string& what) const { throw InputError(path_, what); }

 private:
  struct Entry {
    std::string name, dtype;
    std::size_t rows, cols, offset, bytes;
  };
  const char* locate(const std::string& name, std::string_view dtype, std::size_t rows, std::size_t cols,
                     std::size_t elem_bytes) const;

  std::string path_, raw_;
  nlohmann::json header_;
  std::size_t data_begin_ = 0;
  int version_ = 0;
  bool checksummed_ = false;
  std::vector<Entry> entries_;
};

// Bytes per element of a numpy dtype string this format allows; 0 for any other.
std::size_t dtype_size(std::string_view dtype);

// XXH64 (seed 0) of the file's bytes with the 16 digits of its checksum read as '0'.
uint64_t record_checksum(std::string_view file_bytes, std::size_t digits_at);

}  // namespace dustagg
