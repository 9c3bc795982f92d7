#pragma once
// A study (TOML): the reference paper's whole grid as data. See docs/studies.md for every key.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "dustagg/physics/material.hpp"

namespace dustagg {

struct StudyVariant;

struct StudySpec {
  std::string name;
  Material material;
  std::size_t bcca_monomers = 16384;
  int samples = 4;
  uint64_t seed = 1;
  std::vector<double> filling_factors;
  std::map<double, std::vector<double>> radii_r1;  // per filling factor
  std::vector<double> velocities_m_s;
  // "full": every radius at every velocity; "search": per (phi, v), climb the radii (a ladder)
  // and bisect the threshold to a relative width search_tolerance (study/search.hpp).
  std::string grid_mode = "full";
  double search_tolerance = 0.1;
  // Spheres cut from each compressed cell (other centres of its tiling, the seed picks them), each
  // collided like a sample of its own; the cell stays the unit that is resampled (docs/studies.md,
  // "Samples beyond cells"). 1: one sphere per cell, the ids and seeds of studies written before.
  int cuts_per_cell = 1;
  // Search mode, the sequential design (study/search_design.hpp): > 1 places each filling
  // factor's collisions below fit_v_max where they shrink the logistic m_v1's interval most, until
  // m_v1 is known to this factor at 1 sigma; 0 keeps the per-column bisection.
  double search_precision = 0;
  int search_batch = 2;    // collisions the design places at a time
  int search_budget = 0;   // at most this many design collisions per filling factor (0: no cap)
  // preparation
  double strain_rate = 1e-5;  // 1/t_c
  bool relax_fast = false;     // shortened sphere relaxation (demo and tests only)
  // Open choices of the preparation (docs/physics.md A3, A19); < 0: the command's own default.
  double damping = -1;         // k_n of compression and sphere relaxation (0.01)
  double relax_ke = -1;        // sphere relaxation stop: kinetic energy per monomer, F_c delta_c (1e-3)
  double relax_stable = -1;    // sphere relaxation stop: t_c of constant contact count (1e4)
  // collisions
  double dt = 0.1;
  double end_coefficient = 6.4e3;
  std::string early_end = "on";  // collide --early-end: off, on or shadow (docs/collisions.md)
  int64_t snapshot_every = 0;
  // analysis and report
  double threshold = 0.5;
  double fit_v_max_m_s = 10.0;
  int bootstrap = 200;
  double coordination_radius_r1 = 0;  // sphere radius whose coordination is histogrammed (0: largest)
  std::string disk_file;              // disk parameters for the disk application ("" = placeholder)
  // [variants]: named copies of this study, each changing some model choices (docs/sensitivity.md).
  std::vector<StudyVariant> variants;
};

// What a variant shares with the baseline: everything upstream of the first stage its keys
// change. A collision key shares the spheres (paired outcomes), a sphere-relaxation key the
// compressed cells, a compression key the BCCAs; a material or BCCA-size key shares nothing
// (the material is part of every aggregate file from the BCCA on).
enum class VariantShares { Nothing, Bcca, Cells, Spheres };
const char* to_string(VariantShares s);

struct StudyVariant {
  std::string name;
  StudySpec spec;                               // the baseline with the overrides (no variants)
  std::map<std::string, std::string> changed;   // "table.key" -> the value as written
  VariantShares shares = VariantShares::Nothing;
  std::string grid;  // the part of the baseline's grid it runs on ("" for all of it)
};

// Parses and validates; every problem is an InputError naming the file, the table and the key.
StudySpec read_study_file(const std::string& path);
// The resolved spec as JSON: what a study directory records and compares against.
nlohmann::json study_json(const StudySpec& s);
// Where a variant's own outputs live: DIR/variants/NAME.
std::string variant_dir(const std::string& dir, const std::string& name);

// The study's velocity grid 2 x 10^(0.1 i) m/s, i = 0..count-1 (docs/physics.md 7).
inline constexpr int kPaperVelocityCount = 11;
std::vector<double> paper_velocity_grid(int count = kPaperVelocityCount, double base = 2.0, double step = 0.1);

// One key of a study file: the reader accepts exactly the keys of this table (per TOML table), and
// `dustagg help --markdown study-keys` prints it as docs/reference/study-keys.md. Defaults are
// written from the same values the reader falls back to.
struct StudyKey {
  std::string table;          // "study", "grid", ... (grid.radii_r1's keys are the filling factors)
  std::string key;
  std::string unit;           // "" for a pure number, a name or a switch
  std::string default_value;  // "required" where there is none
  std::string meaning;
};
const std::vector<StudyKey>& study_keys();

}  // namespace dustagg
