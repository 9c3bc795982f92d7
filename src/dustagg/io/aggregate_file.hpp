#pragma once
// The aggregate file (.agg), format version 1; see docs/formats.md. A JSON header (material,
// box, provenance, array table) followed by raw little-endian arrays, so that numpy reads it in
// a few lines and a relaxed sphere or compressed cell continues exactly where it stopped.
#include <string>

#include <nlohmann/json.hpp>

#include "dustagg/build/aggregate.hpp"
#include "dustagg/physics/material.hpp"

namespace dustagg {

inline constexpr int kAggregateFormatVersion = 1;
inline constexpr const char* kAggregateMagic = "DUSTAGG-AGGREGATE\n";

struct AggregateFile {
  Aggregate agg;
  Material material;
  std::string kind = "aggregate";  // "aggregate" (open) or "periodic_cell"
  nlohmann::json provenance = nlohmann::json::array();  // one entry per command that shaped it
  nlohmann::json properties = nlohmann::json::object();  // builder-specific facts (radius, phi, ...)
};

// Appends an entry {command, parameters, seed, code, utc} to the provenance history.
void add_provenance(AggregateFile& f, const std::string& step, const nlohmann::json& parameters);

void write_aggregate_file(const std::string& path, const AggregateFile& f);  // atomic
// Throws InputError naming the file and what is wrong: not an aggregate, truncated, newer
// version, inconsistent arrays, non-finite values.
AggregateFile read_aggregate_file(const std::string& path);

}  // namespace dustagg
