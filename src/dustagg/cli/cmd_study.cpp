// `dustagg study run|task|slurm|collect`: a whole study from one TOML file.
#include <fmt/core.h>
#include <signal.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numbers>
#include <sstream>

#include "dustagg/prepare/sphere_cut.hpp"
#include "dustagg/cli/commands.hpp"
#include "dustagg/cli/common.hpp"
#include "dustagg/cli/device_option.hpp"
#include "dustagg/io/atomic_file.hpp"
#include "dustagg/io/input_error.hpp"
#include "dustagg/io/manifest.hpp"
#include "dustagg/study/collect.hpp"
#include "dustagg/study/runner.hpp"
#include "dustagg/study/sensitivity.hpp"
#include "dustagg/study/slurm.hpp"
#include "dustagg/study/thread_grant.hpp"
#include "dustagg/tasks/run_stage.hpp"

namespace fs = std::filesystem;

namespace dustagg::cli {

namespace {
std::atomic<bool> g_study_stop{false};
extern "C" void on_study_signal(int) { g_study_stop.store(true); }

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string material_toml(const Material& m) {
  return fmt::format("# written by dustagg study: the study's material, keys carry units\n[material]\nname = \"{}\"\n"
                     "r1_m = {:.17g}\nrho_kg_m3 = {:.17g}\ngamma_J_m2 = {:.17g}\npoisson = {:.17g}\nyoung_Pa = {:.17g}\n"
                     "xi_crit_m = {:.17g}\ntwist_stiffness = \"{}\"\n",
                     m.name, m.r1_m, m.rho_kg_m3, m.gamma_J_m2, m.poisson, m.young_Pa, m.xi_crit_m, to_string(m.twist));
}

// Problems a study would only meet hours in: refuse them before anything runs.
void validate_grid(const StudySpec& s, const std::string& file) {
  for (const auto& [phi, radii] : s.radii_r1) {
    const double L = std::cbrt(s.bcca_monomers * 4.0 * std::numbers::pi / 3.0 / phi);  // cell side, r1
    for (double R : radii)
      if (R > kMaxRadiusInCells * L)
        throw InputError(file + ": [grid.radii_r1]", fmt::format("radius {} r1 at phi {} is larger than the compressed cell "
                                                                 "(side {:.1f} r1) can tile: at most {:.1f} r1",
                                                                 R, phi, L, kMaxRadiusInCells * L));
  }
}

// The resolved study as DIR/study.json records it.
std::string resolved_study(const StudySpec& spec) { return study_json(spec).dump(2) + "\n"; }
bool directory_holds(const std::string& dir, const StudySpec& spec) {
  const fs::path recorded = fs::path(dir) / "study.json";
  return fs::exists(recorded) && read_text(recorded.string()) == resolved_study(spec);
}

// Creates or checks the study directory: it must hold this study (same resolved spec) or nothing.
StudySpec prepare_directory(const std::string& file, const std::string& dir, bool force) {
  const StudySpec spec = read_study_file(file);
  validate_grid(spec, file);
  for (const StudyVariant& v : spec.variants) validate_grid(v.spec, file + " (variant " + v.name + ")");
  const std::string resolved = resolved_study(spec);
  const fs::path recorded = fs::path(dir) / "study.json";
  if (fs::exists(recorded) && !directory_holds(dir, spec) && !force)
    throw InputError(dir, "holds a different study (its study.json differs from " + file +
                              "); use another directory, or --force to reuse the finished tasks that still match");
  fs::create_directories(fs::path(dir) / "prep");
  fs::create_directories(fs::path(dir) / "runs");
  write_text_atomically(recorded.string(), resolved);
  write_text_atomically((fs::path(dir) / "study.toml").string(), read_text(file));
  write_text_atomically(material_path(dir), material_toml(spec.material));
  for (const StudyVariant& v : spec.variants) {
    fs::create_directories(fs::path(variant_dir(dir, v.name)) / "prep");
    write_text_atomically(material_path(variant_dir(dir, v.name)), material_toml(v.spec.material));
  }
  return spec;
}

std::string recorded_study_file(const std::string& dir) { return (fs::path(dir) / "study.toml").string(); }

StudySpec recorded_spec(const std::string& dir) {
  const std::string p = recorded_study_file(dir);
  if (!fs::exists(p)) throw InputError(dir, "is not a study directory (no study.toml): run `dustagg study run` first");
  return read_study_file(p);
}

// How the runner launches a task of the study recorded in DIR: `dustagg study task DIR/study.toml
// -o DIR --id ID`, with DIR as the planner was given it (its tasks' paths start with it).
RunnerOptions runner_options(const std::string& dir) {
  RunnerOptions opt;
  opt.program = self_executable();
  opt.study_file = recorded_study_file(dir);
  opt.study_dir = dir;
  opt.log_dir = (fs::path(dir) / "logs").string();
  return opt;
}

// `study task --id`: one task of a prepared study, run in this process by its stage's library
// call (the runner gave this process its log, its thread share and its signals).
void run_task_here(const std::string& file, const std::string& dir, const std::string& id, const DeviceChoice& device) {
  const StudySpec spec = read_study_file(file);
  // The task must be the one its runner planned: the study DIR records.
  if (!directory_holds(dir, spec))
    throw InputError(dir, "does not hold the study of " + file + " (no study.json, or a different one): prepare it with "
                              "`dustagg study run` (or give the study file it was prepared from)");
  const auto tasks = plan_study(spec, dir);
  const StudyTask* found = find_task(tasks, id);
  if (!found) throw InputError("--id", fmt::format("study {} has no task '{}' now (a task's id is its log's name, logs/ID.log)", spec.name, id));
  // Where its steps run is the runner's choice (study run --device), not the study's: the same bits.
  StudyTask task = *found;
  set_device(task.request, device.name);
  if (!std::holds_alternative<BccaRequest>(task.request)) require_device(device.device());
  const StudyTask* t = &task;
  // Threads as the stage's command sets them: all but bcca take --threads, here 0 (the budget of
  // engine/thread_budget.hpp, which honours the share the runner put in the environment).
  if (!std::holds_alternative<BccaRequest>(t->request)) set_threads(0);
  const std::string program = self_executable();
  std::vector<std::string> argv_s{program};
  const auto args = request_args(t->request);
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  // What ran, first in the log: enough to rerun the task by hand.
  fmt::print("task {}: {}\n  the same as: {}\n", t->id, request_json(t->request).dump(), shell_command(program, args));
  std::fflush(stdout);
  // Outputs record the command of their stage (provenance "command"): the equivalent one above.
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  set_command_line(static_cast<int>(argv.size()), argv.data());
  if (task_done(*t)) {
    fmt::print("{}: already done ({})\n", t->id, t->done_file);
    return;
  }
  // The runner may lend this task the threads of cores its other tasks have left idle.
  accept_thread_grants();
  if (run_stage(t->request, stop_on_signals(), stepper_factory(device.device())) == RunStatus::Interrupted) std::exit(kInterruptedExit);
  if (!task_done(*t)) throw std::runtime_error(fmt::format("task {} finished without writing {}", t->id, t->done_file));
}

void print_collect(const CollectReport& r, const std::string& dir) {
  fmt::print("collected {} collisions ({} missing) and {} spheres into {}\n", r.collisions, r.missing, r.spheres,
             (fs::path(dir) / "results.sqlite").string());
  fmt::print("  particle-steps of the collisions: {:.4g}\n", r.particle_steps);
  if (r.shadow_runs > 0)
    fmt::print("  shadow mode ({} runs): {:.4g} particle-steps with early ends ({:.2f}x fewer), {} outcomes changed\n",
               r.shadow_runs, r.particle_steps_early_end, r.particle_steps / std::max(1.0, r.particle_steps_early_end),
               r.shadow_outcome_changes);
  if (r.results.contains("m_v1_g"))
    for (const auto& [phi, m] : r.results["m_v1_g"].items()) fmt::print("  phi {}: m_v1 = {:.3e} g\n", phi, m.get<double>());
  fmt::print("{}", precision_table(r.results));
  if (!r.sensitivity.is_null()) {
    fmt::print("  variants: {} collisions ({} missing), {:.4g} particle-steps; {} and {}\n", r.variant_collisions,
               r.variant_missing, r.particle_steps_variants, (fs::path(dir) / "sensitivity.json").string(),
               (fs::path(dir) / "sensitivity.csv").string());
    fmt::print("{}", sensitivity_table(r.sensitivity));
    for (const auto& [name, res] : r.variant_results) fmt::print("  variant {}:\n{}", name, precision_table(res));
  }
}
}  // namespace

void add_study_command(CLI::App& app) {
  auto* study = app.add_subcommand("study", "run, collect and schedule parameter studies");
  study->require_subcommand(1);

  struct RunArgs { std::string file, dir; int jobs = 1; bool mpi = false, force = false, quiet = false; };
  auto ra = std::make_shared<RunArgs>();
  auto* run = study->add_subcommand("run", "run what is missing of a study (resumes; finished tasks are skipped)");
  run->add_option("STUDY", ra->file, "study file (TOML)")->required()->check(CLI::ExistingFile);
  run->add_option("-o,--output", ra->dir, "study directory")->required();
  run->add_option("--jobs", ra->jobs, "tasks run at once on this machine")->capture_default_str();
  run->add_flag("--mpi", ra->mpi, "MPI task farm: launch with mpirun -np N; rank 0 hands tasks to the others");
  run->add_flag("--force", ra->force, "reuse a directory that holds a different study");
  run->add_flag("-q,--quiet", ra->quiet, "no progress display");
  auto run_device = add_device_option(run);
  run->callback([ra, run_device] {
    if (ra->jobs < 1) throw InputError("--jobs", "must be at least 1");
    if (ra->mpi && !mpi_farm_built())
      throw InputError("--mpi", "this build has no MPI (Debian libopenmpi-dev, then configure again)");
    require_device(run_device->device());  // before the study directory is touched
    const int rank = ra->mpi ? mpi_farm_start() : 0;
    StudySpec spec;
    if (rank == 0) spec = prepare_directory(ra->file, ra->dir, ra->force);
    if (ra->mpi) mpi_farm_barrier();
    if (rank != 0) spec = recorded_spec(ra->dir);
    RunnerOptions opt = runner_options(ra->dir);
    opt.jobs = ra->jobs;
    opt.progress = !ra->quiet && rank == 0;
    opt.device = run_device->name;
    // Without SA_RESTART, so that the runner's waitpid returns on the signal and passes it on to
    // the running tasks at once (`kill PID` reaches only this process, not its tasks).
    struct sigaction sa {};
    sa.sa_handler = on_study_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = 0;
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    // Only rank 0 plans (the farm's workers run the tasks it sends them by id). A full grid is
    // planned whole; a threshold search is replanned by the runner as its tasks finish, so one
    // round normally does it, and another follows only where a replan failed.
    std::vector<StudyTask> tasks = rank == 0 ? plan_study(spec, ra->dir) : std::vector<StudyTask>{};
    const Replanner replan = spec.grid_mode == "search" && rank == 0 ? Replanner([&] { return plan_study(spec, ra->dir); }) : Replanner{};
    RunnerReport r;
    for (bool first = true;; first = false) {
      const RunnerReport round = ra->mpi ? run_tasks_mpi(tasks, opt, g_study_stop, replan) : run_tasks_locally(tasks, opt, g_study_stop, replan);
      if (first) r.already_done = round.already_done;
      r.ran += round.ran;
      r.failed += round.failed;
      r.skipped_after_failure += round.skipped_after_failure;
      r.failed_ids.insert(r.failed_ids.end(), round.failed_ids.begin(), round.failed_ids.end());
      r.interrupted = r.interrupted || round.interrupted;
      if (ra->mpi) mpi_farm_barrier();  // rank 0 plans again once every rank's tasks are done
      int more = 0;
      if (rank == 0 && !r.failed && !r.interrupted && round.ran > 0) {
        try {
          tasks = plan_study(spec, ra->dir);
          for (const auto& t : tasks) more |= !task_done(t);
        } catch (const std::exception& e) {
          // Not thrown past the broadcast, which the farm's workers wait in.
          fmt::print(stderr, "dustagg: warning: study not planned again: {}; rerun `study run` to go on\n", e.what());
        }
      }
      if (ra->mpi) mpi_farm_broadcast(more);
      if (!more) break;
    }
    if (ra->mpi) mpi_farm_end();
    if (rank != 0) return;
    fmt::print("study {}: {} tasks, {} already done, {} run now, {} failed, {} not run (after a failure)\n", spec.name,
               tasks.size(), r.already_done, r.ran, r.failed, r.skipped_after_failure);
    for (const auto& id : r.failed_ids) fmt::print("  failed: {} (log: {})\n", id, (fs::path(opt.log_dir) / (id + ".log")).string());
    if (r.interrupted) { fmt::print("interrupted: rerun the same command to resume\n"); std::exit(130); }
    if (r.failed) std::exit(1);
    print_collect(collect_study(spec, ra->dir), ra->dir);
  });

  struct TaskArgs { std::string file, dir, id, stage; long index = -1; };
  auto ta = std::make_shared<TaskArgs>();
  auto* task = study->add_subcommand("task", "run one task of a study (the runner's and the Slurm arrays' entry point)");
  task->add_option("STUDY", ta->file, "study file (TOML)")->required()->check(CLI::ExistingFile);
  task->add_option("-o,--output", ta->dir, "study directory")->required();
  auto* id = task->add_option("--id", ta->id, "the task's id (its log's name): run it here, output on stdout and stderr");
  auto* stage = task->add_option("--stage", ta->stage, "with --index: bcca, compress, sphere or collide");
  auto* index = task->add_option("--index", ta->index, "index of the task within its stage (a grid study; the Slurm arrays): "
                                                       "run it as `study run` would, its output in logs/ID.log");
  stage->needs(index);
  index->needs(stage);
  id->excludes(stage);
  id->excludes(index);
  auto task_device = add_device_option(task);
  task->callback([ta, task_device] {
    if (!ta->id.empty()) return run_task_here(ta->file, ta->dir, ta->id, *task_device);
    if (ta->stage.empty()) throw InputError("study task", "give --id ID, or --stage and --index");
    const StudySpec spec = prepare_directory(ta->file, ta->dir, false);
    // A search's plan grows between rounds, so a position within a stage names different tasks
    // (not so the preparation's, planned whole before any search).
    const Stage st = stage_from_string(ta->stage);
    if (spec.grid_mode == "search" && st != Stage::Bcca && st != Stage::Compress)
      throw InputError("--index", "a threshold search's tasks are named by --id (their positions change between rounds)");
    const auto tasks = plan_study(spec, ta->dir);
    const auto ids = tasks_of_stage(tasks, stage_from_string(ta->stage));
    if (ta->index < 0 || static_cast<std::size_t>(ta->index) >= ids.size())
      throw InputError("--index", fmt::format("stage {} has tasks 0..{}", ta->stage, static_cast<long>(ids.size()) - 1));
    const StudyTask& t = tasks[ids[static_cast<std::size_t>(ta->index)]];
    RunnerOptions opt = runner_options(ta->dir);
    opt.device = task_device->name;
    const int rc = run_task_now(t, opt);
    fmt::print("{}: {}\n", t.id, rc == 0 ? "done" : fmt::format("failed (exit {}), see logs/{}.log", rc, t.id));
    if (rc != 0) std::exit(rc);
  });

  struct SlurmArgs { std::string file, dir, script, partition, time = "24:00:00"; int cpus = 2; };
  auto sa = std::make_shared<SlurmArgs>();
  auto* slurm = study->add_subcommand("slurm", "write Slurm job-array scripts that run the study stage by stage");
  slurm->add_option("STUDY", sa->file, "study file (TOML)")->required()->check(CLI::ExistingFile);
  slurm->add_option("-o,--output", sa->dir, "study directory")->required();
  slurm->add_option("--partition", sa->partition, "Slurm partition");
  slurm->add_option("--time", sa->time, "time limit per array task")->capture_default_str();
  slurm->add_option("--cpus", sa->cpus, "CPUs (OpenMP threads) per array task")->capture_default_str();
  // Not checked here: the machine that writes the scripts (a login node) need not have the GPU.
  auto slurm_device = add_device_option(slurm);
  slurm->callback([sa, slurm_device] {
    const StudySpec spec = prepare_directory(sa->file, sa->dir, false);
    if (spec.grid_mode == "search")
      throw InputError(sa->file + ": [grid].mode", "a threshold search decides its next radii from its results: run it "
                                                    "with `study run` (--jobs or --mpi), not as fixed Slurm arrays");
    SlurmOptions so;
    so.partition = sa->partition;
    so.time = sa->time;
    so.cpus = sa->cpus;
    so.device = slurm_device->name;
    so.program = self_executable();
    const std::string dir = fs::absolute(sa->dir).string();
    // The tasks read the directory's copy (prepare_directory wrote it), not the original file.
    so.study_file = recorded_study_file(dir);
    const std::string submit = write_slurm_scripts(spec, dir, so);
    fmt::print("wrote {}; submit with: bash {}\n", submit, submit);
  });

  auto cdir = std::make_shared<std::string>();
  auto* collect = study->add_subcommand("collect", "gather a study's runs into results.sqlite, results.csv and results.json");
  collect->add_option("DIR", *cdir, "study directory")->required()->check(CLI::ExistingDirectory);
  collect->callback([cdir] { print_collect(collect_study(recorded_spec(*cdir), *cdir), *cdir); });
}

}  // namespace dustagg::cli
