#pragma once
// The aggregate file (.agg), format version 2; see docs/formats.md. A record (io/record.hpp):
// JSON header (material, box, provenance, array table, checksum) followed by raw little-endian
// arrays, so that numpy reads it in a few lines and a relaxed sphere or compressed cell continues
// exactly where it stopped. Version 1 (no checksum) still reads, with a warning.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "dustagg/engine/aggregate.hpp"
#include "dustagg/io/record.hpp"
#include "dustagg/physics/material.hpp"

namespace dustagg {

inline constexpr int kAggregateFormatVersion = 2;
inline constexpr RecordFormat kAggregateRecord{"DUSTAGG-AGGREGATE\n", "dustagg-aggregate", kAggregateFormatVersion, 2};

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
// Throws InputError naming the file and what is wrong: not an aggregate, truncated or trailing
// bytes, checksum mismatch, newer version, an array whose dtype or shape is not the table's,
// counts the file cannot hold, non-finite values, contacts that do not exist.
AggregateFile read_aggregate_file(const std::string& path);

// The monomer and contact arrays as .agg files and checkpoints store them (one table).
std::vector<ArrayOut> particle_contact_arrays(const Particles& p, const ContactTable& c);
// Reads them for n monomers and nc contacts and checks their values (finite; contacts between
// two different, existing monomers, each pair once; no image shift in an open box).
void read_particle_contact_arrays(const RecordReader& r, std::size_t n, std::size_t nc, const Box& box, Particles& p,
                                  ContactTable& c);
// The header's count field `key`: an integer the int32 indices can hold.
std::size_t read_count(const RecordReader& r, const nlohmann::json& obj, const std::string& key);
// {periodic, L, Ldot}, checked (a periodic cell needs L > 0).
Box read_box(const RecordReader& r, const nlohmann::json& j);
nlohmann::json box_json(const Box& b);

}  // namespace dustagg
