#include "dustagg/study/runner.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <thread>

#include "dustagg/build_features.hpp"
#include "dustagg/engine/thread_budget.hpp"
#include "dustagg/io/progress_line.hpp"
#include "dustagg/study/schedule.hpp"
#include "dustagg/study/thread_grant.hpp"

#if DUSTAGG_HAVE_MPI
#include <mpi.h>
#endif

extern char** environ;

namespace fs = std::filesystem;

namespace dustagg {

std::string self_executable() { return fs::read_symlink("/proc/self/exe").string(); }

namespace {

// Starts the task's process with output to its log; returns the pid (or -1).
// `share`: the task's threads when several tasks share this node's CPUs (threads 0: the task takes
// the default of thread_budget.hpp, as a program run by hand would).
pid_t spawn_task(const std::string& id, const RunnerOptions& opt, const ThreadBudget& share) {
  fs::create_directories(opt.log_dir);
  const std::string log = (fs::path(opt.log_dir) / (id + ".log")).string();
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  std::vector<std::string> argv_s{opt.program, "study", "task", opt.study_file, "-o", opt.study_dir, "--id", id};
  if (opt.device != "cpu") argv_s.insert(argv_s.end(), {"--device", opt.device});
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> env_s;
  for (char** e = environ; *e; ++e) {
    const std::string v(*e);
    if (share.threads > 0 && (v.rfind("DUSTAGG_THREADS=", 0) == 0 || v.rfind("DUSTAGG_THREADS_REASON=", 0) == 0)) continue;
    // Tasks are plain processes, not MPI ranks: hide the launcher's environment from them.
    if (v.rfind("OMPI_", 0) == 0 || v.rfind("PMIX_", 0) == 0) continue;
    env_s.push_back(v);
  }
  if (share.threads > 0) {
    env_s.push_back("DUSTAGG_THREADS=" + std::to_string(share.threads));
    env_s.push_back("DUSTAGG_THREADS_REASON=" + share.reason);
  }
  std::vector<char*> envp;
  for (auto& e : env_s) envp.push_back(e.data());
  envp.push_back(nullptr);
  // The grant signal blocked until the task has its handler (study/thread_grant.hpp).
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t mask;
  pthread_sigmask(SIG_BLOCK, nullptr, &mask);
  sigaddset(&mask, thread_grant_signal());
  posix_spawnattr_setsigmask(&attr, &mask);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK);
  pid_t pid = -1;
  if (posix_spawn(&pid, opt.program.c_str(), &fa, &attr, argv.data(), envp.data()) != 0) pid = -1;
  posix_spawnattr_destroy(&attr);
  posix_spawn_file_actions_destroy(&fa);
  return pid;
}

int wait_for(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

using Clock = std::chrono::steady_clock;

struct Scheduler {
  std::vector<StudyTask> tasks;
  std::vector<int> state;  // 0 waiting, 1 running, 2 done, 3 failed, 4 blocked by a failure
  std::vector<double> priority;  // critical_path_work (study/schedule.hpp)
  explicit Scheduler(const std::vector<StudyTask>& t) { replan(t); }
  // A new plan of the same study (ids are stable; it holds every task of the old one): the tasks
  // keep their states, the new ones start waiting unless their outputs exist.
  void replan(std::vector<StudyTask> t) {
    std::map<std::string, int> kept;
    for (std::size_t i = 0; i < tasks.size(); ++i) kept[tasks[i].id] = state[i];
    tasks = std::move(t);
    state.assign(tasks.size(), 0);
    for (std::size_t i = 0; i < tasks.size(); ++i) {
      const auto it = kept.find(tasks[i].id);
      if (it != kept.end() && it->second != 2) state[i] = it->second;
      else if (task_done(tasks[i])) state[i] = 2;
    }
    priority = critical_path_work(tasks);
  }
  // After task `after` finished: a threshold search's next cells are known as soon as a column's
  // last sample is in. A plan that cannot be made now (an unreadable result) leaves this one to
  // finish, and no other is asked for in this call; the study's next round plans again.
  void renew(const Replanner& replanner, const std::string& after) {
    if (!replanner || renewal_failed) return;
    try {
      replan(replanner());
    } catch (const std::exception& e) {
      renewal_failed = true;
      fmt::print(stderr, "dustagg: warning: study plan not renewed after {}: {}; finishing the tasks planned\n", after, e.what());
    }
  }
  bool renewal_failed = false;
  // The runnable task with the longest chain of work ahead (the first listed among equals), or -1;
  // marks tasks whose dependencies failed. Does not start it.
  long best_ready() {
    long best = -1;
    for (std::size_t i = 0; i < tasks.size(); ++i) {
      if (state[i] != 0) continue;
      bool ready = true;
      for (std::size_t d : tasks[i].deps) {
        if (state[d] == 3 || state[d] == 4) { state[i] = 4; ready = false; break; }
        if (state[d] != 2) ready = false;
      }
      if (ready && (best < 0 || priority[i] > priority[static_cast<std::size_t>(best)])) best = static_cast<long>(i);
    }
    return best;
  }
  long index_of(const std::string& id) const {
    for (std::size_t i = 0; i < tasks.size(); ++i) if (tasks[i].id == id) return static_cast<long>(i);
    return -1;
  }
  std::size_t count(int s) const { std::size_t n = 0; for (int x : state) n += (x == s); return n; }
  // When this run started each task, and how long each that finished took: the ETA's pace.
  std::map<std::string, Clock::time_point> started;
  std::map<std::string, double> took_s;
  void mark_started(std::size_t k) { state[k] = 1; started[tasks[k].id] = Clock::now(); }
  void mark_finished(std::size_t k) {
    const auto it = started.find(tasks[k].id);
    if (it != started.end()) took_s[tasks[k].id] = std::chrono::duration<double>(Clock::now() - it->second).count();
  }
  std::vector<EtaTask> eta_tasks(Clock::time_point now) const {
    std::vector<EtaTask> e(tasks.size());
    for (std::size_t i = 0; i < tasks.size(); ++i) {
      e[i].stage = tasks[i].stage;
      e[i].work = estimated_work(tasks[i], tasks);
      e[i].deps = tasks[i].deps;
      const auto it = started.find(tasks[i].id);
      const auto took = took_s.find(tasks[i].id);
      if (state[i] == 0) e[i].state = EtaState::Waiting;
      else if (state[i] == 1 && it != started.end()) {
        e[i].state = EtaState::Running;
        e[i].seconds = std::chrono::duration<double>(now - it->second).count();
      } else if (state[i] == 2 && took != took_s.end()) {
        e[i].state = EtaState::Finished;
        e[i].seconds = took->second;
      } else e[i].state = EtaState::Other;
    }
    return e;
  }
};

// The study's progress line (io/progress_line.hpp, as every long command's): tasks done, running
// and failed, the time since this run started and the ETA of study_eta_s (study/schedule.hpp)
// over the scheduler's estimates and the pace measured here.
class Progress {
 public:
  Progress(bool on, int slots) : on_(on), slots_(slots) {}
  void update(const Scheduler& s, std::size_t running, bool force = false) {
    if (!on_ || (!force && !line_.due())) return;
    line_.update(fmt::format("{}/{} tasks done, {} running, {} failed, elapsed {}, ETA {}", s.count(2), s.tasks.size(), running,
                             s.count(3), format_duration(line_.elapsed_s()),
                             format_duration(study_eta_s(s.eta_tasks(Clock::now()), slots_))),
                 force);
  }
  void finish() { if (on_) line_.finish(); }

 private:
  bool on_;
  int slots_;
  ProgressLine line_{"study"};
};

RunnerReport report_of(const Scheduler& s, std::size_t done_before) {
  RunnerReport r;
  r.already_done = done_before;
  r.ran = s.count(2) - done_before;
  r.failed = s.count(3);
  r.skipped_after_failure = s.count(4);
  for (std::size_t i = 0; i < s.tasks.size(); ++i) if (s.state[i] == 3) r.failed_ids.push_back(s.tasks[i].id);
  return r;
}

}  // namespace

int run_task_now(const StudyTask& task, const RunnerOptions& opt) {
  if (task_done(task)) return 0;
  const pid_t pid = spawn_task(task.id, opt, ThreadBudget{0, ""});
  if (pid < 0) return 127;
  return wait_for(pid);
}

RunnerReport run_tasks_locally(const std::vector<StudyTask>& tasks, const RunnerOptions& opt, const std::atomic<bool>& stop,
                               const Replanner& replan) {
  Scheduler s(tasks);
  const std::size_t before = s.count(2);
  Progress prog(opt.progress, opt.jobs);
  struct Running {
    std::string id;
    int team = 0;       // threads granted now (its share until something is lent)
    double work = 0;    // its critical path (the remainder of lent threads goes to the most)
  };
  std::map<pid_t, Running> running;
  const ThreadBudget share = opt.jobs > 1 ? task_share(opt.jobs, "study run --jobs " + std::to_string(opt.jobs)) : ThreadBudget{0, ""};
  // Threads the runner hands out: its tasks' shares, never more than its CPUs (under an affinity
  // mask each task's share is the whole mask: nothing to lend). With --jobs 1 the one task takes
  // them all. Where the user's OMP_NUM_THREADS or Slurm's CPUs per task set the tasks' threads
  // (thread_budget.hpp), their teams are not the share, so nothing is lent either.
  const bool budget_is_share = !std::getenv("OMP_NUM_THREADS") && !std::getenv("SLURM_CPUS_PER_TASK");
  const int base = budget_is_share ? share.threads : 0;
  const int pool = std::min(base * opt.jobs, usable_cpus());
  // Grants each running task the threads granted_teams says, signalling only those that change.
  // A grant that cannot be queued (the pending-signal limit) leaves that task's team as it was.
  auto grant = [&](bool task_waiting) {
    if (base <= 0 || running.empty()) return;
    std::vector<double> work;
    for (const auto& [pid, r] : running) work.push_back(r.work);
    const std::vector<int> team = granted_teams(pool, base, work, task_waiting);
    std::size_t k = 0;
    for (auto& [pid, r] : running) {
      if (team[k] != r.team && send_thread_grant(pid, team[k])) r.team = team[k];
      ++k;
    }
  };
  bool interrupted = false;
  while (true) {
    while (!stop.load() && static_cast<int>(running.size()) < opt.jobs) {
      const long i = s.best_ready();
      if (i < 0) break;
      grant(true);  // lent threads back before another task starts
      const auto k = static_cast<std::size_t>(i);
      const pid_t pid = spawn_task(s.tasks[k].id, opt, share);
      if (pid < 0) { s.state[k] = 3; continue; }
      s.mark_started(k);
      running[pid] = Running{s.tasks[k].id, base, s.priority[k]};
    }
    if (!stop.load()) grant(static_cast<int>(running.size()) >= opt.jobs && s.best_ready() >= 0);
    prog.update(s, running.size());
    if (stop.load() && !interrupted) {
      interrupted = true;
      // Each task checkpoints on SIGTERM and resumes on the next `study run`.
      for (const auto& [pid, r] : running) { (void)r; kill(pid, SIGTERM); }
    }
    if (running.empty()) break;
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid == 0) {
      // None has ended: a short wait and round again, so that the progress line (its ETA counts
      // down while a long task runs) and an interrupt are seen between the tasks' ends.
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      continue;
    }
    if (pid < 0) {
      if (errno == EINTR) continue;
      break;
    }
    auto it = running.find(pid);
    if (it == running.end()) continue;
    const std::string it_id = it->second.id;
    const long i = s.index_of(it_id);
    running.erase(it);
    if (i < 0) continue;
    const auto k = static_cast<std::size_t>(i);
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0 && task_done(s.tasks[k]);
    s.state[k] = ok ? 2 : (interrupted ? 0 : 3);
    if (ok) s.mark_finished(k);
    if (ok && !stop.load()) s.renew(replan, it_id);
  }
  prog.update(s, 0, true);
  prog.finish();
  RunnerReport r = report_of(s, before);
  r.interrupted = interrupted;
  return r;
}

bool mpi_farm_built() { return DUSTAGG_HAVE_MPI; }

#if DUSTAGG_HAVE_MPI
int mpi_farm_start() {
  MPI_Init(nullptr, nullptr);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  return rank;
}
void mpi_farm_barrier() { MPI_Barrier(MPI_COMM_WORLD); }
void mpi_farm_broadcast(int& value) { MPI_Bcast(&value, 1, MPI_INT, 0, MPI_COMM_WORLD); }
void mpi_farm_end() { MPI_Finalize(); }

RunnerReport run_tasks_mpi(const std::vector<StudyTask>& tasks, const RunnerOptions& opt, const std::atomic<bool>& stop,
                           const Replanner& replan) {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  constexpr int kWork = 1, kDone = 2, kQuit = 3;
  if (size < 2) return run_tasks_locally(tasks, opt, stop, replan);
  // Ranks on one node share its CPUs (the master, rank 0, only schedules).
  MPI_Comm node;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank, MPI_INFO_NULL, &node);
  int node_ranks = 1, master_here = rank == 0 ? 1 : 0;
  MPI_Comm_size(node, &node_ranks);
  MPI_Allreduce(MPI_IN_PLACE, &master_here, 1, MPI_INT, MPI_MAX, node);
  MPI_Comm_free(&node);
  const int node_workers = std::max(1, node_ranks - master_here);
  if (rank != 0) {
    const ThreadBudget share = task_share(node_workers, "study run --mpi, " + std::to_string(node_workers) + " worker ranks on this node");
    // Worker: ask for work ({0, 0}) first, then report each task's exit status ({1, rc}). A task is
    // sent by its id, which names it in every plan of the study (the master's grows as a search's
    // results come in); its process plans the study itself (`study task --id`).
    long msg[2] = {0, 0};
    MPI_Send(msg, 2, MPI_LONG, 0, kDone, MPI_COMM_WORLD);
    while (true) {
      MPI_Status st;
      MPI_Probe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &st);
      int length = 0;
      MPI_Get_count(&st, MPI_CHAR, &length);
      std::string id(static_cast<std::size_t>(std::max(length, 0)), '\0');
      MPI_Recv(id.data(), length, MPI_CHAR, 0, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (st.MPI_TAG == kQuit) break;
      const pid_t pid = spawn_task(id, opt, share);
      msg[0] = 1;
      msg[1] = pid < 0 ? 127 : wait_for(pid);
      MPI_Send(msg, 2, MPI_LONG, 0, kDone, MPI_COMM_WORLD);
    }
    return {};
  }
  Scheduler s(tasks);
  const std::size_t before = s.count(2);
  Progress prog(opt.progress, size - 1);
  std::vector<int> idle;
  std::map<int, std::string> assigned;  // worker rank -> the id of its task
  int quit_sent = 0;
  while (quit_sent < size - 1) {
    long msg[2];
    MPI_Status st;
    MPI_Recv(msg, 2, MPI_LONG, MPI_ANY_SOURCE, kDone, MPI_COMM_WORLD, &st);
    if (msg[0] == 1) {
      const std::string id = assigned[st.MPI_SOURCE];
      assigned.erase(st.MPI_SOURCE);
      const long i = s.index_of(id);
      const bool ok = i >= 0 && msg[1] == 0 && task_done(s.tasks[static_cast<std::size_t>(i)]);
      if (i >= 0) s.state[static_cast<std::size_t>(i)] = ok ? 2 : 3;
      if (ok) s.mark_finished(static_cast<std::size_t>(i));
      if (ok && !stop.load()) s.renew(replan, id);
    }
    idle.push_back(st.MPI_SOURCE);
    // Hand out whatever is ready; idle workers wait while dependencies are still running.
    while (!idle.empty()) {
      const long i = stop.load() ? -1 : s.best_ready();
      if (i >= 0) {
        const auto k = static_cast<std::size_t>(i);
        s.mark_started(k);
        const std::string& id = s.tasks[k].id;
        MPI_Send(id.data(), static_cast<int>(id.size()), MPI_CHAR, idle.back(), kWork, MPI_COMM_WORLD);
        assigned[idle.back()] = id;
        idle.pop_back();
        continue;
      }
      if (assigned.empty()) {
        for (int w : idle) { MPI_Send(nullptr, 0, MPI_CHAR, w, kQuit, MPI_COMM_WORLD); ++quit_sent; }
        idle.clear();
      }
      break;
    }
    prog.update(s, assigned.size());
  }
  prog.update(s, 0, true);
  prog.finish();
  RunnerReport r = report_of(s, before);
  r.interrupted = stop.load();
  return r;
}
#else
// Not reached: `study run --mpi` stops at mpi_farm_built() first.
[[noreturn]] static void no_mpi() { throw std::runtime_error("study run --mpi: this build has no MPI"); }
int mpi_farm_start() { no_mpi(); }
void mpi_farm_barrier() { no_mpi(); }
void mpi_farm_broadcast(int&) { no_mpi(); }
void mpi_farm_end() { no_mpi(); }
RunnerReport run_tasks_mpi(const std::vector<StudyTask>&, const RunnerOptions&, const std::atomic<bool>&, const Replanner&) {
  no_mpi();
}
#endif

}  // namespace dustagg
