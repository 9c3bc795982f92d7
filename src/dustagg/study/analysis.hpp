#pragma once
// The study's analyses over collected collisions (docs/physics.md 8.1-8.4): mean growth efficiency per
// grid point, thresholds, the fixed-slope fit, the m_v1 laws, bootstrap intervals; as JSON.
#include <vector>

#include <nlohmann/json.hpp>

#include "dustagg/study/study_file.hpp"

namespace dustagg {

struct CollisionRecord {
  double phi = 0, radius_r1 = 0, v_m_s = 0;
  int sample = 0;  // the cell: the unit that is resampled
  int cut = 1;     // which of the cell's spheres
  double monomers = 0, mass_g = 0, f_gro = 0;
  double particle_steps = 0;  // both bodies' monomers x steps
};

// What a study spent outside its collisions, for precision per cost: particle-steps of the
// sphere relaxations and of one cell's compression (mean over the cells: from the compression
// logs, the scheduler's estimate, study/schedule.hpp, for a compression not finished).
struct StudyCosts {
  double spheres_particle_steps = 0;
  std::size_t spheres = 0;
  double compression_per_cell = 0;  // 0: unknown
};

// Adds, beside the paper's estimator: per filling factor the logistic m_v1 (joint fit of the
// single outcomes below fit_v_max) with its profile interval and a bootstrap over cells (each
// drawn cell with all its cuts, radii and velocities), the between- and within-cell variance
// (study/logistic_random_effect.hpp) with the runs per cell it suggests, and the particle-steps
// spent: `precision_per_cost`.
nlohmann::json analyse_study(const StudySpec& spec, const std::vector<CollisionRecord>& records, const StudyCosts& costs = {});

// The lines `study collect` prints for results.json's precision_per_cost.
std::string precision_table(const nlohmann::json& results);

}  // namespace dustagg
