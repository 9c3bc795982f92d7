#include "dustagg/study/slurm.hpp"

#include <fmt/format.h>
#include <sys/stat.h>

#include <filesystem>

#include "dustagg/io/atomic_file.hpp"
#include "dustagg/study/tasks.hpp"

namespace fs = std::filesystem;

namespace dustagg {

std::string write_slurm_scripts(const StudySpec& spec, const std::string& dir, const SlurmOptions& opt) {
  const auto tasks = plan_study(spec, dir);
  const fs::path sdir = fs::path(dir) / "slurm";
  fs::create_directories(sdir);
  std::string submit = "#!/usr/bin/env bash\n# Submits the study stage by stage; each stage starts when the previous one has finished.\nset -euo pipefail\ncd \"$(dirname \"$0\")\"\nprev=\"\"\n";
  for (Stage st : {Stage::Bcca, Stage::Compress, Stage::Sphere, Stage::Collide}) {
    const std::size_t n = tasks_of_stage(tasks, st).size();
    if (n == 0) continue;
    const std::string name = to_string(st);
    std::string s = fmt::format(
        "#!/usr/bin/env bash\n#SBATCH --job-name=dustagg-{}-{}\n#SBATCH --array=0-{}\n#SBATCH --cpus-per-task={}\n"
        "#SBATCH --time={}\n#SBATCH --output={}/logs/slurm-{}-%a.out\n",
        spec.name, name, n - 1, opt.cpus, opt.time, dir, name);
    if (!opt.partition.empty()) s += "#SBATCH --partition=" + opt.partition + "\n";
    const bool on_gpu = opt.device == "gpu" && st != Stage::Bcca;  // host-kernels runs on the CPUs
    if (on_gpu) s += "#SBATCH --gres=gpu:1\n";
    s += fmt::format("export OMP_NUM_THREADS=${{SLURM_CPUS_PER_TASK:-{}}}\n"
                     "# Finished tasks are skipped; an interrupted one resumes from its checkpoint.\n"
                     "exec \"{}\" study task \"{}\" -o \"{}\" --stage {} --index \"$SLURM_ARRAY_TASK_ID\"{}\n",
                     opt.cpus, opt.program, opt.study_file, dir, name, on_gpu ? " --device " + opt.device : "");
    const std::string path = (sdir / (name + ".sbatch")).string();
    write_text_atomically(path, s);
    submit += fmt::format("id=$(sbatch --parsable ${{prev:+--dependency=afterok:$prev}} {}.sbatch)\necho \"{}: job $id ({} tasks)\"\nprev=$id\n",
                          name, name, n);
  }
  // After the last stage, one job collects the results and writes the report, as `study run`
  // collects when its tasks are done (the report's figures need python3-matplotlib on the node;
  // the collected results do not).
  std::string collect = fmt::format(
      "#!/usr/bin/env bash\n#SBATCH --job-name=dustagg-{}-collect\n#SBATCH --cpus-per-task=1\n#SBATCH --time={}\n"
      "#SBATCH --output={}/logs/slurm-collect.out\n",
      spec.name, opt.time, dir);
  if (!opt.partition.empty()) collect += "#SBATCH --partition=" + opt.partition + "\n";
  collect += fmt::format("set -e\n\"{}\" study collect \"{}\"\n\"{}\" report \"{}\"\n", opt.program, dir, opt.program, dir);
  write_text_atomically((sdir / "collect.sbatch").string(), collect);
  submit += "id=$(sbatch --parsable ${prev:+--dependency=afterok:$prev} collect.sbatch)\necho \"collect and report: job $id\"\n";
  const std::string spath = (sdir / "submit.sh").string();
  write_text_atomically(spath, submit);
  ::chmod(spath.c_str(), 0755);
  fs::create_directories(fs::path(dir) / "logs");
  return spath;
}

}  // namespace dustagg
