// `dustagg bench`: the fixed benchmark collision (collide/bench_scenario.hpp), its timing
// breakdown, and the scaling table over sizes (--sizes, each size in its own process so that its
// peak memory is its own).
#include <fmt/core.h>
#include <fcntl.h>
#include <malloc.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "dustagg/cli/commands.hpp"
#include "dustagg/cli/common.hpp"
#include "dustagg/cli/device_option.hpp"
#include "dustagg/cli/bench_device.hpp"
#include "dustagg/cli/state_hash.hpp"
#include "dustagg/collide/bench_scenario.hpp"
#include "dustagg/engine/thread_budget.hpp"
#include "dustagg/io/input_error.hpp"
#include "dustagg/io/manifest.hpp"
#include "dustagg/io/team_record.hpp"

extern char** environ;

namespace dustagg::cli {

namespace {
void write_positions(const std::string& path, const Aggregate& agg, const MaterialConstants& c) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw InputError(path, "cannot write the positions file");
    out << "# dustagg bench initial configuration: x y z agg_id (metres); r1 = " << c.r1 * c.delta_c_m << " m\n";
    out << "# touching pairs sit at 2 r1 - delta0; aggregate 1 at x < 0 moves +x\n";
    char line[160];
    for (std::size_t i = 0; i < agg.size(); ++i) {
      const Vec3 x = agg.particles.x[i] * c.delta_c_m;
      std::snprintf(line, sizeof line, "%.15e %.15e %.15e %d\n", x.x, x.y, x.z, agg.particles.body[i]);
      out << line;
    }
    if (!out) throw InputError(path, "write failed");
  }
  std::rename(tmp.c_str(), path.c_str());
}

// A field of /proc/self/status in bytes (VmHWM: peak resident set; VmRSS: current), 0 if absent.
double proc_status_bytes(const char* field) {
  std::ifstream in("/proc/self/status");
  std::string line;
  const std::string key = std::string(field) + ":";
  while (std::getline(in, line))
    if (line.rfind(key, 0) == 0) return 1024.0 * std::stod(line.substr(key.size()));
  return 0;
}

// Returns freed heap to the system and restarts the peak (VmHWM) from the current resident size, so
// that the peak read later is that of the run, not of the builders before it (Linux >= 4.0).
bool reset_peak_rss() {
  malloc_trim(0);
  std::ofstream out("/proc/self/clear_refs");
  out << "5";
  return static_cast<bool>(out);
}

double load_average() {
  std::ifstream in("/proc/loadavg");
  double l = -1;
  in >> l;
  return l;
}

double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct BenchArgs {
  int threads = 0;
  long steps = 1000;
  std::size_t monomers = 10000;
  bool json = false;
  bool no_sort = false;
  bool sizes = false;
  std::string size_list = "1000,10000,100000,1000000";
  std::string positions;
  bool steps_given = false;
  std::string contention = "none";  // none | copy | busy
  int contender_threads = 0;        // 0: the usable CPUs
  int busy_loop = 0;                // internal: be the busy-loop contender with this many threads
};

// A contender on the same CPUs for the bench's shared-node mode, started before the bench's own
// set-up and killed after its timing: a second copy of the bench (`copy`, a two-thread dustagg
// run when the node has two CPUs) or one busy loop per CPU (`busy`). Its own process, so that its
// threads are not ours.
class Contender {
 public:
  Contender(const std::string& kind, int threads) {
    if (kind == "none") return;
    const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
    const std::string count = std::to_string(threads);
    std::vector<std::string> args =
        kind == "copy" ? std::vector<std::string>{self, "bench", "--json", "--threads", count, "--steps", "100000000"}
                       : std::vector<std::string>{self, "bench", "--busy-loop", count};
    what_ = kind == "copy" ? fmt::format("a second dustagg bench on {} thread(s)", threads)
                           : fmt::format("{} busy loop(s)", threads);
    std::vector<char*> argv;
    for (auto& x : args) argv.push_back(x.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
    if (posix_spawn(&pid_, self.c_str(), &fa, nullptr, argv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&fa);
    if (pid_ < 0) throw std::runtime_error("cannot start the contender " + self);
  }
  ~Contender() {
    if (pid_ <= 0) return;
    kill(pid_, SIGKILL);
    int status = 0;
    waitpid(pid_, &status, 0);
  }
  Contender(const Contender&) = delete;
  Contender& operator=(const Contender&) = delete;
  const std::string& what() const { return what_; }

 private:
  pid_t pid_ = -1;
  std::string what_ = "none";
};

[[noreturn]] void busy_loop(int threads) {
  std::vector<std::thread> team;
  for (int k = 0; k < threads; ++k)
    team.emplace_back([] {
      volatile uint64_t x = 0;
      for (;;) x = x + 1;
    });
  for (auto& t : team) t.join();
  std::abort();
}

nlohmann::json run_bench(const BenchArgs& a) {
  const Contender contender(a.contention, a.contender_threads > 0 ? a.contender_threads : usable_cpus());
  const double rss_start = proc_status_bytes("VmRSS");
  const double load_before = load_average();
  const MaterialConstants c = derive_constants(Material::ice());
  BenchScenario sc;
  sc.monomers_per_body = a.monomers;
  sc.spatial_sort = !a.no_sort;
  const auto tb0 = std::chrono::steady_clock::now();
  Aggregate agg = make_bench_collision(sc, c);
  const std::size_t n = agg.size();
  System sys = make_system(std::move(agg), ContactParams::from(c), 0.1);
  const double setup = std::chrono::duration<double>(std::chrono::steady_clock::now() - tb0).count();
  const std::size_t contacts0 = sys.contacts().size();
  const double peak_setup = proc_status_bytes("VmHWM");
  const bool reset = reset_peak_rss();
  const double rss_ready = proc_status_bytes("VmRSS");
  sys.timers() = StepTimers{};
  EnergyBooks e0;
  {
    ScopedTimer t(sys.timers().analysis);
    e0 = sys.energy();
  }
  const StepTimers before = sys.timers();
  const System::Counters k0 = sys.counters();
  const long builds0 = sys.neighbors().builds();
  const double serial0 = sys.timers().serial + sys.neighbors().serial_seconds();
  const double cpu0 = cpu_seconds();
  const auto t0 = std::chrono::steady_clock::now();
  sys.run(a.steps);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpu = cpu_seconds() - cpu0;
  EnergyBooks e1;
  {
    ScopedTimer t(sys.timers().analysis);
    e1 = sys.energy();
  }
  const StepTimers& tm = sys.timers();
  const System::Counters& k1 = sys.counters();
  const double ps = static_cast<double>(n) * static_cast<double>(a.steps) / wall;
  const double serial = tm.serial + sys.neighbors().serial_seconds() - serial0;
  const double steps_timed = tm.neighbor + tm.contacts + tm.integration - before.neighbor - before.contacts - before.integration;
  return {{"code", code_json()},
          {"monomers", n},
          {"monomers_per_body", a.monomers},
          {"spatial_sort", sc.spatial_sort},
          {"steps", a.steps},
          {"threads", omp_get_max_threads()},
          {"threads_from", current_thread_budget().reason},
          {"wait_policy", wait_policy_description()},
          {"contention", contender.what()},
          {"wall_s", wall},
          {"cpu_s", cpu},
          {"setup_s", setup},
          {"steps_per_s", static_cast<double>(a.steps) / wall},
          {"particle_steps_per_s", ps},
          {"ns_per_particle_step_cpu", 1e9 * cpu / (static_cast<double>(n) * static_cast<double>(a.steps))},
          {"contacts_initial", contacts0},
          {"contacts_final", sys.contacts().size()},
          {"contacts_made", k1.contacts_made - k0.contacts_made},
          {"contacts_broken", k1.contacts_broken - k0.contacts_broken},
          {"neighbor_builds", sys.neighbors().builds() - builds0},
          {"near_builds", k1.near_builds - k0.near_builds},
          {"energy_error_rel", std::abs(e1.total() - e0.total()) / e0.kinetic()},
          {"state_hash", state_hash(sys)},
          {"peak_rss_bytes", reset ? std::max(peak_setup, proc_status_bytes("VmHWM")) : proc_status_bytes("VmHWM")},
          {"peak_rss_setup_bytes", peak_setup},
          {"peak_rss_run_bytes", reset ? proc_status_bytes("VmHWM") : -1.0},
          {"rss_ready_bytes", rss_ready},
          {"rss_start_bytes", rss_start},
          {"load1_before", load_before},
          {"load1_after", load_average()},
          {"timing_s",
           {{"neighbor", tm.neighbor},
            {"contacts", tm.contacts},
            {"integration", tm.integration},
            {"analysis", tm.analysis},
            {"output", tm.output},
            {"other", std::max(0.0, wall - steps_timed)},
            {"serial", serial}}},
          {"serial_fraction", serial / wall},
          {"team", team_json(tm.team)}};
}

void print_bench(const nlohmann::json& r) {
  const double wall = r["wall_s"], n = r["monomers"];
  fmt::print("dustagg bench: {} monomers, {} steps, {} thread(s){}\n", r["monomers"].get<long>(), r["steps"].get<long>(),
             r["threads"].get<int>(), r["spatial_sort"].get<bool>() ? "" : " (not sorted)");
  fmt::print("  threads from {}; barrier wait {}; contention: {}\n", r["threads_from"].get<std::string>(),
             r["wait_policy"].get<std::string>(), r["contention"].get<std::string>());
  const auto& team = r["team"];
  fmt::print("  team {}: fewer threads for {:.3f} s ({} trials, {} kept, {} probes; last run-queue wait {:.0f}%)\n",
             team["policy"].get<std::string>(), team["reduced_s"].get<double>(), team["trials"].get<long>(),
             team["reductions"].get<long>(), team["probes"].get<long>(), 100 * team["last_run_queue_wait"].get<double>());
  fmt::print("  particle-steps/s  {:.4e}\n  steps/s           {:.1f}\n  wall              {:.3f} s (cpu {:.3f} s)\n",
             r["particle_steps_per_s"].get<double>(), r["steps_per_s"].get<double>(), wall, r["cpu_s"].get<double>());
  const auto& t = r["timing_s"];
  auto pct = [&](const char* k) { return 100.0 * t[k].get<double>() / wall; };
  fmt::print("  time: neighbour {:.3f} s ({:.0f}%), contacts {:.3f} s ({:.0f}%), integration {:.3f} s ({:.0f}%),\n"
             "        analysis {:.3f} s, output {:.3f} s, other {:.3f} s\n",
             t["neighbor"].get<double>(), pct("neighbor"), t["contacts"].get<double>(), pct("contacts"),
             t["integration"].get<double>(), pct("integration"), t["analysis"].get<double>(), t["output"].get<double>(),
             t["other"].get<double>());
  fmt::print("  serial part of the step {:.3f} s ({:.2f}%: events, merges, balance, neighbour binning; Amdahl limit {:.0f}x)\n",
             t["serial"].get<double>(), 100.0 * r["serial_fraction"].get<double>(),
             r["serial_fraction"].get<double>() > 0 ? 1.0 / r["serial_fraction"].get<double>() : 0.0);
  fmt::print("  contacts {} -> {} ({} made, {} broken), neighbour builds {} (near list {}), energy error |dE|/K_ini {:.2e}\n",
             r["contacts_initial"].get<long>(), r["contacts_final"].get<long>(), r["contacts_made"].get<long>(),
             r["contacts_broken"].get<long>(), r["neighbor_builds"].get<long>(), r["near_builds"].get<long>(),
             r["energy_error_rel"].get<double>());
  const double start = r["rss_start_bytes"], run = r["peak_rss_run_bytes"], setup = r["peak_rss_setup_bytes"];
  fmt::print("  peak memory: run {:.1f} MiB = {:.0f} B/monomer ({:.0f} above the start-up {:.1f} MiB); set-up (builders) {:.1f} MiB\n",
             run / 1048576.0, run / n, (run - start) / n, start / 1048576.0, setup / 1048576.0);
  fmt::print("  load average {:.2f} before, {:.2f} after\n", r["load1_before"].get<double>(), r["load1_after"].get<double>());
}

// Steps for a scaling-table row: about 2e7 particle-steps, at least 20 and at most 2000 steps.
long steps_for(long total) { return std::clamp<long>(20000000L / std::max<long>(total, 1), 20, 2000); }

void run_sizes(const BenchArgs& a) {
  std::vector<long> totals;
  {
    std::stringstream ss(a.size_list);
    std::string item;
    while (std::getline(ss, item, ',')) {
      long v = 0;
      try { v = std::stol(item); } catch (...) { throw InputError("--size-list", "not a comma-separated list of integers: " + a.size_list); }
      if (v < 20) throw InputError("--size-list", "sizes must be at least 20 monomers");
      totals.push_back(v);
    }
  }
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  if (self.find('\'') != std::string::npos) throw std::runtime_error("the executable's path contains a quote: " + self);
  nlohmann::json rows = nlohmann::json::array();
  if (!a.json)
    fmt::print("{:>9} {:>6} {:>9} {:>13} {:>11} {:>9} {:>9} {:>9} {:>9}\n", "monomers", "steps", "steps/s", "part-steps/s",
               "ns/p-step", "cont/mon", "peak MiB", "B/mon", "B/mon-0");
  for (const long total : totals) {
    const long steps = a.steps_given ? a.steps : steps_for(total);
    // Each size in a child process: its peak resident memory is then its own.
    // The path itself: under popen, /proc/self/exe would name the shell.
    std::string cmd = fmt::format("'{}' bench --json --monomers {} --steps {}{}{}", self, total / 2, steps,
                                  a.threads > 0 ? fmt::format(" --threads {}", a.threads) : "", a.no_sort ? " --no-sort" : "");
    FILE* pipe = popen(cmd.c_str(), "r");
    if (!pipe) throw std::runtime_error("cannot run " + cmd);
    std::string text;
    char buf[4096];
    while (std::size_t got = std::fread(buf, 1, sizeof buf, pipe)) text.append(buf, got);
    if (pclose(pipe) != 0) throw std::runtime_error("bench child failed: " + cmd);
    const nlohmann::json r = nlohmann::json::parse(text);
    rows.push_back(r);
    if (a.json) continue;
    const double n = r["monomers"], peak = r["peak_rss_run_bytes"], start = r["rss_start_bytes"];
    fmt::print("{:>9} {:>6} {:>9.1f} {:>13.4e} {:>11.1f} {:>9.2f} {:>9.1f} {:>9.0f} {:>9.0f}\n", r["monomers"].get<long>(), steps,
               r["steps_per_s"].get<double>(), r["particle_steps_per_s"].get<double>(), 1e9 / r["particle_steps_per_s"].get<double>(),
               r["contacts_final"].get<double>() / n, peak / 1048576.0, peak / n, (peak - start) / n);
    std::fflush(stdout);
  }
  if (a.json) { fmt::print("{}\n", nlohmann::json{{"sizes", rows}}.dump(2)); return; }
  fmt::print("ns/p-step: wall time per particle-step ({} thread(s)); cont/mon: contacts per monomer at the end;\n"
             "peak MiB, B/mon: peak resident memory (VmHWM) of the run (after set-up) per monomer; B/mon-0: the same\n"
             "above the process's start-up size. The builders' own set-up peak is in --json (peak_rss_setup_bytes).\n",
             rows.empty() ? 0 : rows[0]["threads"].get<int>());
}
}  // namespace

void add_bench_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("bench", "fixed collision of two ~10^4-monomer compact aggregates: particle-steps per second");
  auto a = std::make_shared<BenchArgs>();
  cmd->add_option("--threads", a->threads,
                  "OpenMP threads (default: OMP_NUM_THREADS, SLURM_CPUS_PER_TASK, else the CPUs of the affinity mask)");
  auto device = add_device_option(cmd);
  cmd->add_option("--contention", a->contention,
                  "run beside a contender on the same CPUs: copy (a second bench) or busy (a busy loop per CPU)")
      ->check(CLI::IsMember({"none", "copy", "busy"}))
      ->capture_default_str();
  cmd->add_option("--contender-threads", a->contender_threads, "threads of the contender (default: the usable CPUs)");
  cmd->add_option("--busy-loop", a->busy_loop, "(internal) be a busy-loop contender with this many threads")
      ->group("");
  auto* steps = cmd->add_option("--steps", a->steps, "time steps to time (--sizes: default about 2e7 particle-steps per size)")
                    ->capture_default_str();
  cmd->add_option("--monomers", a->monomers, "monomers per aggregate (the collision has twice as many)")->capture_default_str();
  cmd->add_flag("--json", a->json, "print the result as JSON");
  cmd->add_flag("--no-sort", a->no_sort,
                "keep the builders' monomer order (collisions sort each body, engine/aggregate.hpp; this measures what that buys)");
  cmd->add_flag("--sizes", a->sizes, "scaling table: steps/s, particle-steps/s and peak memory per size (--size-list)");
  cmd->add_option("--size-list", a->size_list, "total monomer counts for --sizes, comma separated")->capture_default_str();
  cmd->add_option("--write-positions", a->positions,
                  "write the initial configuration (x y z agg_id, metres) for the LAMMPS comparison and exit");
  cmd->callback([a, steps, device] {
    if (a->steps <= 0) throw InputError("--steps", "must be positive");
    if (a->monomers < 10) throw InputError("--monomers", "must be at least 10");
    a->steps_given = steps->count() > 0;
    if (a->busy_loop > 0) busy_loop(a->busy_loop);
    if (a->contender_threads < 0) throw InputError("--contender-threads", "must be positive");
    set_threads(a->threads);
    if (!a->positions.empty()) {
      const MaterialConstants c = derive_constants(Material::ice());
      BenchScenario sc;
      sc.monomers_per_body = a->monomers;
      sc.spatial_sort = !a->no_sort;
      const Aggregate agg = make_bench_collision(sc, c);
      write_positions(a->positions, agg, c);
      fmt::print(stderr, "wrote {} monomers to {}\n", agg.size(), a->positions);
      return;
    }
    if (a->sizes && device->device() != Device::cpu) throw InputError("--device", "--sizes measures the CPU engine only");
    if (a->sizes) { run_sizes(*a); return; }
    const nlohmann::json r =
        device->device() == Device::cpu ? run_bench(*a) : run_stepper_bench(a->monomers, a->steps, !a->no_sort, device->device());
    if (a->json) { fmt::print("{}\n", r.dump(2)); return; }
    if (device->device() != Device::cpu) { print_stepper_bench(r); return; }
    print_bench(r);
  });
}

}  // namespace dustagg::cli
