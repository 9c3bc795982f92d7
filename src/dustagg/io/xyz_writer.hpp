#pragma once
// Extended XYZ (the ASE / OVITO convention) of ViewFrames, one block per frame: the monomer count,
// a comment line of key=value pairs (Lattice and pbc for a periodic cell, Time in seconds, step,
// Properties naming the columns), then one line per monomer: species (body<k>), pos, then every
// per-monomer field (radius, id, v, omega, the dissipation so far, ...), SI units, 17 significant
// digits (every bit of a double). XYZ has no bonds: the contacts are in the GSD and VTP files.
#include <functional>
#include <string>

#include "dustagg/io/view_frame.hpp"

namespace dustagg {

void write_xyz(const std::string& path, const std::function<bool(ViewFrame&)>& next_frame);

}  // namespace dustagg
