#pragma once
// A study as a list of tasks, each one stage's typed request (tasks/requests.hpp) with its outputs:
// the BCCA samples, their compression, the cut and relaxed spheres, and every collision. A task is
// done when its final output exists (every stage writes atomically), so rerunning a study skips
// what is finished.
// A threshold search ([grid] mode = "search") is planned from the results so far: the finished
// cells of each (phi, v) column and the next one its search asks for (study/search.hpp), or,
// with search_precision, the batches its sequential design has placed (study/search_design.hpp),
// so a study is run in rounds until a plan has nothing left to do.
#include <string>
#include <vector>

#include "dustagg/study/study_file.hpp"
#include "dustagg/tasks/requests.hpp"

namespace dustagg {

enum class Stage { Bcca, Compress, Sphere, Collide };
const char* to_string(Stage s);
Stage stage_from_string(const std::string& s);

struct StudyTask {
  std::string id;                   // unique, also the log file name
  Stage stage;
  StageRequest request;             // what the task runs (tasks/run_stage.hpp run_stage)
  std::string done_file;            // exists <=> the task is finished
  std::vector<std::size_t> deps;    // indices of tasks that must finish first
  // Grid coordinates (collisions and spheres), for collect and the report.
  double phi = 0, radius_r1 = 0, v_m_s = 0;
  int sample = 0;  // the compressed cell (BCCA sample) k
  int cut = 1;     // which of the cell's spheres ([grid] cuts_per_cell); 1 for every study before
  std::string variant;  // the study ([variants] name) whose task this is; "" for the baseline's
  // A threshold search's collision whose cell its column is waiting for: the radii of the
  // column's ladder above it, which the search may ask for next (the runner counts them as work
  // ahead of this task, study/schedule.hpp).
  std::vector<double> search_rungs_after;
};

// Every task of the baseline and of its variants (a variant's shared preparation once, as the
// baseline's task).
std::vector<StudyTask> plan_study(const StudySpec& spec, const std::string& dir);
// The tasks of one study: the baseline ("") or the named variant (its shared tasks included).
std::vector<StudyTask> plan_one_study(const StudySpec& spec, const std::string& dir, const std::string& variant);
bool task_done(const StudyTask& t);
// The task called `id`, or nullptr. Ids name the same task in every plan of a study, also as a
// threshold search's plan grows between rounds (positions within a stage do not).
const StudyTask* find_task(const std::vector<StudyTask>& tasks, const std::string& id);
std::vector<std::size_t> tasks_of_stage(const std::vector<StudyTask>& tasks, Stage s);

// File names shared by the planner, collect and the report.
std::string phi_tag(double phi);
std::string material_path(const std::string& dir);

}  // namespace dustagg
