#pragma once
// Checkpoints of long runs (collide, compress, sphere/relax), one mechanism for all: the engine
// state by named, versioned fields (header `engine`: every contact parameter, dt, box, clock and
// books by name; arrays: the monomer and contact arrays of .agg files plus `particle_books`), the
// driver's own fields (`run`) and arrays, and the run's identity (what must match for the same
// command to continue it). A record (io/record.hpp): checksummed and checked like a .agg file.
// The previous checkpoint is kept beside it (PATH.prev), so a damaged one falls back to it.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "dustagg/engine/system.hpp"
#include "dustagg/io/record.hpp"

namespace dustagg {

inline constexpr RecordFormat kCheckpointRecord{"DUSTAGG-CHECKPOINT\n", "dustagg-checkpoint", 1, 1};

struct Checkpoint {
  std::string driver;       // "collide", "compress", "relax"
  nlohmann::json identity;  // inputs (with their checksums) and options of the run
  nlohmann::json run;       // the driver's fields: where it stands, its books
  System sys;
};

// Writes PATH atomically; the checkpoint that was there becomes PATH.prev. `extra` are the
// driver's arrays (names other than the engine's).
void write_checkpoint(const std::string& path, const std::string& driver, const nlohmann::json& identity,
                      const nlohmann::json& run, const Stepper& sys, const std::vector<ArrayOut>& extra = {});

// Whether two identities name the same run: equal but for the paths of the inputs, which are
// identified by their checksums (`NAME` beside `NAME_xxh64`, `path` beside `fnv64`/`xxh64`), so
// that a run continues when its study directory was moved or named by another relative path.
bool same_run(const nlohmann::json& a, const nlohmann::json& b);

// The checkpoint to resume at PATH (or, when PATH is damaged, PATH.prev) for this driver and
// identity: nullopt when there is none to use. A checkpoint of another run is an InputError (the
// caller offers --force). A damaged one (checksum, truncation, an older format) is not used: a
// warning says so and which one the run continues from, or that it starts over. `extra` reads
// the driver's arrays; an InputError it throws counts as damage too.
std::optional<Checkpoint> find_checkpoint(const std::string& path, const std::string& driver, const nlohmann::json& identity,
                                          const std::function<void(const RecordReader&)>& extra = {});

// What write_checkpoint would write, read back through every check of find_checkpoint without a
// file (messages name `path`; the identity is not compared): how a checkpoint of an older layout
// (io/legacy_checkpoint.hpp) is brought to today's and checked. `read_extra` reads the driver's
// arrays from the record, as find_checkpoint's `extra` does.
Checkpoint checkpoint_in_memory(const std::string& path, const std::string& driver, const nlohmann::json& identity,
                                const nlohmann::json& run, const Stepper& sys, const std::vector<ArrayOut>& extra,
                                const std::function<void(const RecordReader&)>& read_extra = {});

// Removes PATH and PATH.prev (at the end of a finished run).
void remove_checkpoint(const std::string& path);

// XXH64 of a whole file as 16 hex digits: an input's identity in a run's identity.
std::string file_xxh64(const std::string& path);

// The message a resumed run prints (one definition: "resuming <what> from PATH at <where>").
std::string resuming_message(const std::string& what, const std::string& path, const std::string& where);

}  // namespace dustagg
