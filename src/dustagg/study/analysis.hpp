#pragma once
// The study's analyses over collected collisions (docs/physics.md 8.1-8.4): mean growth efficiency per
// grid point, thresholds, the fixed-slope fit, the m_v1 laws, bootstrap intervals; as JSON.
#include <vector>

#include <nlohmann/json.hpp>

#include "dustagg/study/study_file.hpp"

namespace dustagg {

struct CollisionRecord {
  double phi = 0, radius_r1 = 0, v_m_s = 0;
  int sample = 0;
  double monomers = 0, mass_g = 0, f_gro = 0;
};

nlohmann::json analyse_study(const StudySpec& spec, const std::vector<CollisionRecord>& records);

}  // namespace dustagg
