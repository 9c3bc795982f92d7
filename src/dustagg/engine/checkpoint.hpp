#pragma once
// Binary snapshot of the complete engine state (particles, forces at the current level, contacts
// with their history, box, clock, books), so that a restart continues bit for bit. Streams only:
// the file handling (atomic rename, provenance) belongs to io/.
#include <iosfwd>

#include "dustagg/engine/system.hpp"

namespace dustagg {

// 2: contact loads no longer stored (they follow from the state); version 1 files still read.
inline constexpr uint32_t kStateFormatVersion = 2;

void write_state(std::ostream& out, const System& sys);
// Throws std::runtime_error with a message naming what is wrong (truncated, bad magic, version).
System read_state(std::istream& in);

}  // namespace dustagg
