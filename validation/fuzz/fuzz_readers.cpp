// Coverage-guided fuzzing of the readers (libFuzzer, clang): .agg files, checkpoints, material
// and study TOML. The first byte picks the reader; the rest is the file. Any exception other
// than InputError, any crash, leak or sanitizer report is a finding. validation/fuzz/run.sh.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "dustagg/io/aggregate_file.hpp"
#include "dustagg/io/checkpoint_file.hpp"
#include "dustagg/io/input_error.hpp"
#include "dustagg/io/material_file.hpp"
#include "dustagg/study/study_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  static const std::string path = "/tmp/dustagg-fuzz-" + std::to_string(::getpid());
  const char which = static_cast<char>(data[0] % 4);
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data + 1),
                                                                 static_cast<std::streamsize>(size - 1));
  try {
    switch (which) {
      case 0: (void)dustagg::read_aggregate_file(path); break;
      case 1: (void)dustagg::find_checkpoint(path, "compress", nlohmann::json()); break;
      case 2: (void)dustagg::read_material_file(path); break;
      default: (void)dustagg::read_study_file(path); break;
    }
  } catch (const dustagg::InputError&) {
    // the one way a reader may refuse its input
  }
  return 0;
}
