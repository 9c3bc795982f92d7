#pragma once
// Collision checkpoints of dustagg before named fields (up to commit d9820ef), read so that a long
// collision interrupted under the previous version continues instead of starting over. Layout
// (engine/checkpoint.cpp and collide/collision_run.cpp of d9820ef, all little-endian):
//   "DUSTAGG-COLLISION-CHECKPOINT-1\n", u64 n, n bytes of JSON {identity, the driver's fields}
//   engine state: "DUSTSTAT", u32 version (1 or 2), ContactParams and Box as memory images, f64 dt,
//     f64 time, i64 step, ChannelEnergy broken books, f64 created energy, then arrays as u64 count
//     and raw elements: x, v, omega, force, torque (Vec3), id (i32), body (u8), contact pairs
//     (2 x i32), states (10 x f64), shifts (3 x i32), books (5 x f64), [version 1: the contacts'
//     loads (9 x f64), unused], the monomers' books (5 x f64)
//   the driver's arrays x0 (Vec3), at_contact, at_mc, at_K (5 x f64), each u64 count and elements.
// The memory images are read field by field at the offsets that layout had (asserted below the
// reader against today's structs, which still have it), and the result is checked as any
// checkpoint is (io/checkpoint_file.hpp checkpoint_in_memory): a damaged file is an InputError.
#include <functional>
#include <string>
#include <string_view>

#include "dustagg/io/checkpoint_file.hpp"

namespace dustagg {

inline constexpr std::string_view kLegacyCollisionMagic = "DUSTAGG-COLLISION-CHECKPOINT-1\n";

// Whether PATH begins as such a checkpoint does (false for a missing file).
bool is_legacy_collision_checkpoint(const std::string& path);

// The checkpoint as today's layout would hold it: driver "collide", the identity and the
// driver's fields as the old version named them (`run`: the old header without `identity`), the
// engine, and the arrays x0, at_contact, at_mc, at_K, which `read_extra` reads from the record
// as find_checkpoint's `extra` does. InputError on anything the file cannot hold.
Checkpoint read_legacy_collision_checkpoint(const std::string& path,
                                            const std::function<void(const RecordReader&)>& read_extra = {});

}  // namespace dustagg
