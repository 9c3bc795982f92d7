#pragma once
// The sensitivity of the threshold to the model's open choices (docs/sensitivity.md): for the
// baseline and each [variants] entry, m_crit per (phi, v) and m_v1 per phi by two estimators (the
// logistic fit of single outcomes, study/logistic.hpp, and the paper's interpolation of the
// sample-mean growth efficiency, study/thresholds.hpp), with intervals, and each variant's shift
// from the baseline (the ratio of the masses) with a bootstrap interval over sample ids: one draw
// of ids for the baseline and the variant (paired where the variant shares the baseline's
// spheres). Pure: runs in, JSON out.
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "dustagg/study/analysis.hpp"
#include "dustagg/study/study_file.hpp"

namespace dustagg {

struct StudyRuns {
  std::string name;                            // "baseline" or the variant's name
  std::map<std::string, std::string> changed;  // the variant's keys (empty for the baseline)
  VariantShares shares = VariantShares::Nothing;
  int samples = 0;
  std::string grid;  // the part of the baseline's grid a variant runs on ("" for all of it)
  std::vector<CollisionRecord> runs;
};

struct SensitivityOptions {
  double f_threshold = 0.5;   // a run bounces when f_gro < this
  double fit_v_max_m_s = 10;  // velocities of the m_v1 fits (v < this)
  int bootstrap = 200;
  uint64_t seed = 1;
};

// studies[0] is the baseline.
nlohmann::json analyse_sensitivity(const std::vector<StudyRuns>& studies, const SensitivityOptions& opt);
// One row per (study, phi, quantity, estimator), for results/sensitivity.csv.
std::string sensitivity_csv(const nlohmann::json& s);
// The table `study collect` prints.
std::string sensitivity_table(const nlohmann::json& s);

}  // namespace dustagg
