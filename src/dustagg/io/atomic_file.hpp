#pragma once
// Results are written to a temporary beside the target and renamed into place, so a killed run
// never leaves a half-written file under the final name.
#include <functional>
#include <iosfwd>
#include <string>

namespace dustagg {

// Calls `fill` on a stream to PATH.tmp.<pid>, flushes, fsyncs and renames to PATH.
void write_atomically(const std::string& path, const std::function<void(std::ostream&)>& fill, bool binary = false);
void write_text_atomically(const std::string& path, const std::string& text);

}  // namespace dustagg
