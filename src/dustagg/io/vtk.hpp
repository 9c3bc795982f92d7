#pragma once
// VTK XML PolyData snapshots (.vtp) and the .pvd index that OVITO and ParaView open. A snapshot
// is a ViewFrame (io/view_frame.hpp): one vertex cell per monomer, then one line cell per contact
// between its two monomers' points. Point arrays are the monomer fields; cell arrays the contact
// fields, over all cells as VTK has them: the monomers' vertex cells first (contact_state -1, the
// other contact fields 0), then the contacts. A moment of a run also carries its time and step as
// field data (TimeValue, step). Arrays ascii (positions to 11 significant digits, the rest to 7),
// or inline binary, every bit kept: base64 of the raw values, or of VTK's zlib-compressed blocks
// (compressor="vtkZLibDataCompressor", the smallest; docs/formats.md gives measured sizes). Array
// names follow OVITO's automatic mapping (id, radius, v, omega, type).
#include <string>
#include <vector>

#include "dustagg/engine/aggregate.hpp"
#include "dustagg/io/view_frame.hpp"
#include "dustagg/physics/material.hpp"

namespace dustagg {

enum class VtkEncoding { Ascii, Base64, Zlib };

void write_vtp(const std::string& path, const ViewFrame& frame, VtkEncoding encoding = VtkEncoding::Ascii);
// The view of an aggregate (view_of) as a snapshot.
void write_vtp(const std::string& path, const Aggregate& agg, const MaterialConstants& c,
               const std::vector<ScalarArray>& extra = {}, VtkEncoding encoding = VtkEncoding::Ascii);

struct PvdEntry { double time_s; std::string file; };
void write_pvd(const std::string& path, const std::vector<PvdEntry>& entries);

}  // namespace dustagg
