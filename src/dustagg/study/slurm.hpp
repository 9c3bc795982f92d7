#pragma once
// Slurm job arrays for a study: one array per stage, each waiting for the previous one; every
// array task runs `dustagg study task ... --stage S --index $SLURM_ARRAY_TASK_ID`, which skips
// finished work and resumes interrupted work, exactly as `study run` does.
#include <string>

#include "dustagg/study/study_file.hpp"

namespace dustagg {

struct SlurmOptions {
  std::string partition, time = "24:00:00", program, study_file;
  int cpus = 2;
  // "gpu": the stages that step a state (compress, sphere, collide) ask Slurm for one GPU per array
  // task and run with --device gpu; bcca stays on the CPU.
  std::string device = "cpu";
};

// Writes DIR/slurm/<stage>.sbatch, DIR/slurm/collect.sbatch (the collect and report job after the
// last stage) and DIR/slurm/submit.sh; returns the path of submit.sh. opt.study_file is the study
// directory's own copy (DIR/study.toml), so that editing or moving the original does not change a
// submitted study.
std::string write_slurm_scripts(const StudySpec& spec, const std::string& dir, const SlurmOptions& opt);

}  // namespace dustagg
