#pragma once
// VTK XML PolyData snapshots (.vtp, vertices only) and the .pvd index that OVITO and ParaView
// open. Arrays ascii (positions to 11 significant digits, the rest to 7), or inline binary,
// every bit kept: base64 of the raw values, or of VTK's zlib-compressed blocks
// (compressor="vtkZLibDataCompressor", the smallest; docs/formats.md gives measured sizes). Array names follow
// OVITO's automatic mapping (id, radius, v, omega, type).
#include <string>
#include <vector>

#include "dustagg/engine/aggregate.hpp"
#include "dustagg/physics/material.hpp"

namespace dustagg {

struct ScalarArray {
  std::string name;
  std::vector<double> values;  // one per monomer
};

enum class VtkEncoding { Ascii, Base64, Zlib };

// Positions in metres; adds per-monomer coordination and aggregate (body / component) id.
void write_vtp(const std::string& path, const Aggregate& agg, const MaterialConstants& c,
               const std::vector<ScalarArray>& extra = {}, VtkEncoding encoding = VtkEncoding::Ascii);

struct PvdEntry { double time_s; std::string file; };
void write_pvd(const std::string& path, const std::vector<PvdEntry>& entries);

std::vector<double> coordination_numbers(const Aggregate& agg);

}  // namespace dustagg
