// Coverage-guided fuzzing of the readers (libFuzzer, clang): .agg files, checkpoints, material
// and study TOML, one target each (DUSTAGG_FUZZ_READER picks it at compile time, so that each has
// its own corpus). Any exception other than InputError, any crash, leak or sanitizer report is a
// finding. validation/fuzz/run.sh builds and runs them.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>

#include <fmt/format.h>

#include "dustagg/io/aggregate_file.hpp"
#include "dustagg/io/checkpoint_file.hpp"
#include "dustagg/io/input_error.hpp"
#include "dustagg/io/material_file.hpp"
#include "dustagg/io/record.hpp"
#include "dustagg/study/study_file.hpp"

namespace {

// A mutated record almost never matches its checksum, so every input would stop at that one
// check. Like the CRC switch of image-library fuzzers, the harness writes the right checksum into
// any input framed as a record (magic line, header length, header ending in the checksum's 16
// digits and "}), so that the mutations reach the header and array checks behind it.
void fix_checksum(std::string& bytes) {
  const std::size_t nl = bytes.find('\n');
  if (nl == std::string::npos || bytes.size() < nl + 1 + 8) return;
  uint64_t len = 0;
  std::memcpy(&len, bytes.data() + nl + 1, 8);
  const std::size_t header_at = nl + 1 + 8;
  if (len < 18 || len > bytes.size() - header_at) return;
  const std::size_t digits_at = header_at + len - 18;
  if (bytes.compare(digits_at + 16, 2, "\"}") != 0) return;
  const std::string hex = fmt::format("{:016x}", dustagg::record_checksum(bytes, digits_at));
  bytes.replace(digits_at, 16, hex);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = "/tmp/dustagg-fuzz-" + std::to_string(::getpid());
  std::string bytes(reinterpret_cast<const char*>(data), size);
  if (DUSTAGG_FUZZ_READER <= 1) fix_checksum(bytes);
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  try {
    if constexpr (DUSTAGG_FUZZ_READER == 0) (void)dustagg::read_aggregate_file(path);
    else if constexpr (DUSTAGG_FUZZ_READER == 1) (void)dustagg::find_checkpoint(path, "compress", nlohmann::json());
    else if constexpr (DUSTAGG_FUZZ_READER == 2) (void)dustagg::read_material_file(path);
    else (void)dustagg::read_study_file(path);
  } catch (const dustagg::InputError&) {
    // the one way a reader may refuse its input
  }
  return 0;
}
