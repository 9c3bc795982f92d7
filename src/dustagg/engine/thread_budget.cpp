#include "dustagg/engine/thread_budget.hpp"

#include <omp.h>
#include <sched.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cstdlib>
#include <string>
#include <vector>

namespace dustagg {

namespace {
ThreadBudget g_current{0, ""};
std::atomic<int> g_granted{0};
static_assert(std::atomic<int>::is_always_lock_free, "set_granted_threads is called from a signal handler");

// A positive integer from the environment variable, or 0.
int env_count(const char* name) {
  const char* v = std::getenv(name);
  if (!v || !*v) return 0;
  char* end = nullptr;
  const long n = std::strtol(v, &end, 10);
  return (end && *end == '\0' && n > 0 && n < 1'000'000) ? static_cast<int>(n) : 0;
}

bool under_mpi_launcher() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_RANK", "PMIX_RANK", "MPI_LOCALRANKID"})
    if (std::getenv(v)) return true;
  return false;
}

constexpr const char* kMarker = "DUSTAGG_WAIT_POLICY_SET";
}  // namespace

int usable_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0) {
    const int n = CPU_COUNT(&set);
    if (n > 0) return n;
  }
  const long n = sysconf(_SC_NPROCESSORS_ONLN);
  return n > 0 ? static_cast<int>(n) : 1;
}

ThreadBudget default_thread_budget() {
  const int cpus = usable_cpus();
  if (const int n = env_count("OMP_NUM_THREADS")) return {n, "OMP_NUM_THREADS=" + std::to_string(n)};
  if (const int n = env_count("SLURM_CPUS_PER_TASK")) {
    const int t = std::min(n, cpus);
    return {t, "SLURM_CPUS_PER_TASK=" + std::to_string(n) + (t < n ? " (affinity mask: " + std::to_string(cpus) + " CPUs)" : "")};
  }
  if (const int n = env_count("DUSTAGG_THREADS")) {
    const char* why = std::getenv("DUSTAGG_THREADS_REASON");
    return {n, why && *why ? std::string(why) : "DUSTAGG_THREADS=" + std::to_string(n)};
  }
  return {cpus, "affinity mask: " + std::to_string(cpus) + " CPU" + (cpus == 1 ? "" : "s")};
}

ThreadBudget apply_thread_budget(int requested) {
  ThreadBudget b = requested > 0 ? ThreadBudget{requested, "--threads " + std::to_string(requested)} : default_thread_budget();
  omp_set_num_threads(b.threads);
  g_current = b;
  return b;
}

const ThreadBudget& current_thread_budget() {
  if (g_current.threads == 0) g_current = {omp_get_max_threads(), default_thread_budget().reason};
  return g_current;
}

void set_granted_threads(int threads) { g_granted.store(threads > 0 ? threads : 0, std::memory_order_relaxed); }
int granted_threads() { return g_granted.load(std::memory_order_relaxed); }
int engine_threads() {
  const int granted = granted_threads();
  return granted > 0 ? granted : std::max(1, omp_get_max_threads());
}

ThreadBudget task_share(int tasks, const std::string& who) {
  const int cpus = usable_cpus();
  const long online = sysconf(_SC_NPROCESSORS_ONLN);
  if (online > 0 && cpus < online)
    return {cpus, who + ": this process's affinity mask, " + std::to_string(cpus) + " of " + std::to_string(online) + " CPUs"};
  const int t = std::max(1, cpus / std::max(1, tasks));
  return {t, who + ": " + std::to_string(t) + " of " + std::to_string(cpus) + " CPUs per task"};
}

void ensure_wait_policy(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") || std::getenv("GOMP_SPINCOUNT") || std::getenv(kMarker)) return;
  if (under_mpi_launcher()) return;
  const std::string spin = std::to_string(kDefaultSpinCount);
  if (setenv("GOMP_SPINCOUNT", spin.c_str(), 1) != 0 || setenv(kMarker, "1", 1) != 0) return;
  execv("/proc/self/exe", argv);
  // Not re-executed (no /proc): run on with libgomp's own default, and say so in the records.
  unsetenv("GOMP_SPINCOUNT");
  setenv(kMarker, "failed", 1);
}

std::string wait_policy_description() {
  const char* marker = std::getenv(kMarker);
  const char* policy = std::getenv("OMP_WAIT_POLICY");
  const char* spin = std::getenv("GOMP_SPINCOUNT");
  if (marker && std::string(marker) == "1" && spin) return std::string("GOMP_SPINCOUNT=") + spin + " (dustagg default)";
  std::string s;
  if (policy) s = std::string("OMP_WAIT_POLICY=") + policy;
  if (spin) s += (s.empty() ? "" : ", ") + std::string("GOMP_SPINCOUNT=") + spin;
  if (!s.empty()) return s + " (user)";
  if (under_mpi_launcher()) return "libgomp default (under an MPI launcher)";
  return "libgomp default";
}

namespace {
// OMP_DYNAMIC as the OpenMP specification spells it (true/false, any case); unset or other: -1.
int omp_dynamic_setting() {
  const char* v = std::getenv("OMP_DYNAMIC");
  if (!v) return -1;
  std::string s(v);
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  s.erase(0, s.find_first_not_of(" \t"));
  s.erase(s.find_last_not_of(" \t") + 1);
  if (s == "false") return 0;
  if (s == "true") return 1;
  return -1;
}
}  // namespace

bool adaptive_team_allowed() { return omp_dynamic_setting() != 0; }

std::string team_policy_description() {
  switch (omp_dynamic_setting()) {
    case 0: return "fixed (OMP_DYNAMIC=false, user)";
    case 1: return "adaptive (OMP_DYNAMIC=true, user: libgomp may also shrink teams by the load average)";
    default: return "adaptive (dustagg default)";
  }
}

}  // namespace dustagg
