#pragma once
// What a viewer is shown of one moment of a collision or of an aggregate file: the monomers
// (positions, per-monomer fields) and the contacts between them (pairs, per-contact fields), in SI
// units. Every viewer format writes this one struct (VTP for ParaView: io/vtk; GSD for OVITO and
// HOOMD: io/gsd_writer; extended XYZ: io/xyz_writer) and the VTP reader gives it back
// (io/vtk_reader), so the formats carry the same fields under the same names.
#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "dustagg/engine/aggregate.hpp"
#include "dustagg/physics/material.hpp"

namespace dustagg {

// One named per-monomer or per-contact quantity: rows x components. Integer fields (ids, bodies,
// states) are exact in double and are written as integers.
struct ViewField {
  std::string name;
  int components = 1;
  bool integer = false;
  std::vector<double> values;
};

// A per-monomer scalar in SI units (a dissipation map).
struct ScalarArray {
  std::string name;
  std::vector<double> values;  // one per monomer
};

// What a contact is doing at this moment, from what the contact table holds (there are no flags:
// its pointers and twist angle say whether it sits at one of its elastic limits, which it does
// only on a step where it slipped, docs/physics.md 2.5-2.7; the run's initial contacts say whether
// it is new). The first that applies, in this order: sliding, rolling, twisting, new, elastic.
enum class ContactMode : int32_t { Elastic = 0, New = 1, Rolling = 2, Sliding = 3, Twisting = 4 };
inline constexpr std::array<const char*, 5> kContactModeNames{"elastic", "new", "rolling", "sliding", "twisting"};
// A load of at least this fraction of its limit counts as at the limit: a correction leaves the
// displacement at the limit up to rounding and the other channel's correction.
inline constexpr double kAtLimit = 1.0 - 1e-6;

// Contacts as (smaller, larger) particle index, sorted: the run's contacts at its start.
using ContactPairs = std::vector<std::pair<int32_t, int32_t>>;
ContactPairs sorted_pairs(const ContactTable& contacts);

struct ViewFrame {
  double time_s = 0;
  int64_t step = -1;                // -1: not a moment of a run (an aggregate file)
  bool periodic = false;
  double box_m = 0;                 // side of a periodic cell
  std::vector<double> position_m;   // monomers x 3
  std::vector<ViewField> point_fields;
  std::vector<std::array<int32_t, 2>> contacts;
  std::vector<ViewField> contact_fields;

  std::size_t size() const { return position_m.size() / 3; }
  const ViewField* point_field(const std::string& name) const;
  const ViewField* contact_field(const std::string& name) const;
};

// The view of an aggregate: per monomer id, radius, type (the body), aggregate_id (connected
// component), coordination, v, omega, then `extra`; per contact contact_state (ContactMode),
// slide_load, roll_load, twist_load (fractions of the elastic limits) and dissipated_J (the
// contact's own books since it formed). `initial`: the contacts of the run's start, which makes
// the others "new"; null: none is.
ViewFrame view_of(const Aggregate& agg, const MaterialConstants& c, const std::vector<ScalarArray>& extra = {},
                  const ContactPairs* initial = nullptr);

std::vector<double> coordination_numbers(const Aggregate& agg);

}  // namespace dustagg
