#pragma once
// A study (TOML): the reference paper's whole grid as data. See docs/studies.md for every key.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "dustagg/physics/material.hpp"

namespace dustagg {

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
  // preparation
  double strain_rate = 1e-5;  // 1/t_c
  bool relax_fast = false;     // shortened sphere relaxation (demo and tests only)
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
};

// Parses and validates; every problem is an InputError naming the file, the table and the key.
StudySpec read_study_file(const std::string& path);
// The resolved spec as JSON: what a study directory records and compares against.
nlohmann::json study_json(const StudySpec& s);

// The study's velocity grid 2 x 10^(0.1 i) m/s, i = 0..count-1 (PHYSICS.md 7).
std::vector<double> paper_velocity_grid(int count = 11, double base = 2.0, double step = 0.1);

}  // namespace dustagg
