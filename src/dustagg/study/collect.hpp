#pragma once
// Gathers a study directory into results.sqlite (one row per collision, one per sphere; rows are
// keyed by their grid point, so collecting twice never duplicates), a CSV export, and the
// analyses of docs/physics.md 8.1-8.4 as results.json; with [variants], the same per variant and the
// sensitivity analysis (study/sensitivity.hpp).
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "dustagg/study/study_file.hpp"

namespace dustagg {

struct CollectReport {
  std::size_t collisions = 0, spheres = 0, missing = 0;
  // Particle-steps (monomers x steps) of the collisions collected; in shadow mode also what they
  // would have cost had each stopped where its settle rule fired (else at t_end).
  double particle_steps = 0, particle_steps_early_end = 0;
  std::size_t shadow_runs = 0, shadow_outcome_changes = 0;
  nlohmann::json results;  // what results.json holds (the baseline's)
  // With [variants]: their collisions (each variant's results under DIR/variants/NAME) and the
  // comparison written to DIR/sensitivity.json and .csv.
  std::size_t variant_collisions = 0, variant_missing = 0;
  double particle_steps_variants = 0;
  nlohmann::json sensitivity;
  std::vector<std::pair<std::string, nlohmann::json>> variant_results;  // each variant's results.json, in order
};

CollectReport collect_study(const StudySpec& spec, const std::string& dir);

}  // namespace dustagg
