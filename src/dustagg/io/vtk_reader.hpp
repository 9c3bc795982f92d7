#pragma once
// Reads back what io/vtk writes: a dustagg snapshot (.vtp, any of its encodings) as the ViewFrame
// it was written from, and a .pvd index. Not a general VTK reader: anything else is refused with
// an InputError naming the file.
#include <string>
#include <vector>

#include "dustagg/io/view_frame.hpp"
#include "dustagg/io/vtk.hpp"

namespace dustagg {

// values = false: only the fields' names, components and kinds (no values, no points), cheaply.
ViewFrame read_vtp(const std::string& path, bool values = true);
std::vector<PvdEntry> read_pvd(const std::string& path);

}  // namespace dustagg
