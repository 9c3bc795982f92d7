#include "dustagg/study/runner.hpp"

#include <fcntl.h>
#include <mpi.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <map>
#include <thread>

#include "dustagg/engine/thread_budget.hpp"

extern char** environ;

namespace fs = std::filesystem;

namespace dustagg {

std::string self_executable() { return fs::read_symlink("/proc/self/exe").string(); }

namespace {

// Starts the task's process with output to its log; returns the pid (or -1).
// `share`: the task's threads when several tasks share this node's CPUs (threads 0: the task takes
// the default of thread_budget.hpp, as a program run by hand would).
pid_t spawn_task(const StudyTask& t, const RunnerOptions& opt, const ThreadBudget& share) {
  fs::create_directories(opt.log_dir);
  const std::string log = (fs::path(opt.log_dir) / (t.id + ".log")).string();
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  std::vector<std::string> argv_s{opt.program, "study", "task", opt.study_file, "-o", opt.study_dir, "--id", t.id};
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
  pid_t pid = -1;
  if (posix_spawn(&pid, opt.program.c_str(), &fa, nullptr, argv.data(), envp.data()) != 0) pid = -1;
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

struct Scheduler {
  const std::vector<StudyTask>& tasks;
  std::vector<int> state;  // 0 waiting, 1 running, 2 done, 3 failed, 4 blocked by a failure
  explicit Scheduler(const std::vector<StudyTask>& t) : tasks(t), state(t.size(), 0) {
    for (std::size_t i = 0; i < t.size(); ++i) if (task_done(t[i])) state[i] = 2;
  }
  // The next runnable task, or -1; marks tasks whose dependencies failed.
  long next() {
    for (std::size_t i = 0; i < tasks.size(); ++i) {
      if (state[i] != 0) continue;
      bool ready = true;
      for (std::size_t d : tasks[i].deps) {
        if (state[d] == 3 || state[d] == 4) { state[i] = 4; ready = false; break; }
        if (state[d] != 2) ready = false;
      }
      if (ready) { state[i] = 1; return static_cast<long>(i); }
    }
    return -1;
  }
  bool all_settled() const {
    for (int s : state) if (s == 0 || s == 1) return false;
    return true;
  }
  std::size_t count(int s) const { std::size_t n = 0; for (int x : state) n += (x == s); return n; }
};

class Progress {
 public:
  Progress(std::size_t total, std::size_t done_before, bool on) : total_(total), before_(done_before), on_(on) {}
  void update(std::size_t done, std::size_t running, std::size_t failed, bool force = false) {
    if (!on_) return;
    const auto now = std::chrono::steady_clock::now();
    if (!force && std::chrono::duration<double>(now - last_).count() < (isatty(2) ? 1.0 : 20.0)) return;
    last_ = now;
    const double el = std::chrono::duration<double>(now - t0_).count();
    const std::size_t newly = done - before_;
    const double eta = newly ? el / newly * (total_ - done) : -1;
    fmt::print(stderr, "{}[study] {}/{} tasks done, {} running, {} failed, elapsed {:.0f} s, ETA {}{}", isatty(2) ? "\r" : "",
               done, total_, running, failed, el, eta < 0 ? std::string("?") : fmt::format("{:.0f} s", eta),
               isatty(2) ? "   " : "\n");
  }
  void finish() { if (on_ && isatty(2)) fmt::print(stderr, "\n"); }

 private:
  std::size_t total_, before_;
  bool on_;
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now(), last_{};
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
  const pid_t pid = spawn_task(task, opt, ThreadBudget{0, ""});
  if (pid < 0) return 127;
  return wait_for(pid);
}

RunnerReport run_tasks_locally(const std::vector<StudyTask>& tasks, const RunnerOptions& opt, const std::atomic<bool>& stop) {
  Scheduler s(tasks);
  const std::size_t before = s.count(2);
  Progress prog(tasks.size(), before, opt.progress);
  std::map<pid_t, std::size_t> running;
  const ThreadBudget share = opt.jobs > 1 ? task_share(opt.jobs, "study run --jobs " + std::to_string(opt.jobs)) : ThreadBudget{0, ""};
  bool interrupted = false;
  while (true) {
    while (!stop.load() && static_cast<int>(running.size()) < opt.jobs) {
      const long i = s.next();
      if (i < 0) break;
      const pid_t pid = spawn_task(tasks[static_cast<std::size_t>(i)], opt, share);
      if (pid < 0) { s.state[static_cast<std::size_t>(i)] = 3; continue; }
      running[pid] = static_cast<std::size_t>(i);
    }
    if (stop.load() && !interrupted) {
      interrupted = true;
      // Each task checkpoints on SIGTERM and resumes on the next `study run`.
      for (const auto& [pid, i] : running) { (void)i; kill(pid, SIGTERM); }
    }
    if (running.empty()) break;
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      break;
    }
    auto it = running.find(pid);
    if (it == running.end()) continue;
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0 && task_done(tasks[it->second]);
    s.state[it->second] = ok ? 2 : (interrupted ? 0 : 3);
    running.erase(it);
    prog.update(s.count(2), running.size(), s.count(3));
  }
  prog.update(s.count(2), 0, s.count(3), true);
  prog.finish();
  RunnerReport r = report_of(s, before);
  r.interrupted = interrupted;
  return r;
}

RunnerReport run_tasks_mpi(const std::vector<StudyTask>& tasks, const RunnerOptions& opt, const std::atomic<bool>& stop) {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  constexpr int kWork = 1, kDone = 2, kQuit = 3;
  if (size < 2) return run_tasks_locally(tasks, opt, stop);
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
    // Worker: ask for work by reporting (-1) first, then the result of each task.
    long msg[2] = {-1, 0};
    MPI_Send(msg, 2, MPI_LONG, 0, kDone, MPI_COMM_WORLD);
    while (true) {
      long task = -1;
      MPI_Status st;
      MPI_Recv(&task, 1, MPI_LONG, 0, MPI_ANY_TAG, MPI_COMM_WORLD, &st);
      if (st.MPI_TAG == kQuit) break;
      const pid_t pid = spawn_task(tasks[static_cast<std::size_t>(task)], opt, share);
      const int rc = pid < 0 ? 127 : wait_for(pid);
      msg[0] = task;
      msg[1] = rc;
      MPI_Send(msg, 2, MPI_LONG, 0, kDone, MPI_COMM_WORLD);
    }
    return {};
  }
  Scheduler s(tasks);
  const std::size_t before = s.count(2);
  Progress prog(tasks.size(), before, opt.progress);
  std::vector<int> idle;
  int busy = 0, quit_sent = 0;
  while (quit_sent < size - 1) {
    long msg[2];
    MPI_Status st;
    MPI_Recv(msg, 2, MPI_LONG, MPI_ANY_SOURCE, kDone, MPI_COMM_WORLD, &st);
    if (msg[0] >= 0) {
      --busy;
      const auto i = static_cast<std::size_t>(msg[0]);
      s.state[i] = (msg[1] == 0 && task_done(tasks[i])) ? 2 : 3;
    }
    idle.push_back(st.MPI_SOURCE);
    // Hand out whatever is ready; idle workers wait while dependencies are still running.
    while (!idle.empty()) {
      const long i = stop.load() ? -1 : s.next();
      if (i >= 0) {
        MPI_Send(&i, 1, MPI_LONG, idle.back(), kWork, MPI_COMM_WORLD);
        idle.pop_back();
        ++busy;
        continue;
      }
      if (busy == 0) {
        for (int w : idle) { long z = 0; MPI_Send(&z, 1, MPI_LONG, w, kQuit, MPI_COMM_WORLD); ++quit_sent; }
        idle.clear();
      }
      break;
    }
    prog.update(s.count(2), static_cast<std::size_t>(busy), s.count(3));
  }
  prog.update(s.count(2), 0, s.count(3), true);
  prog.finish();
  RunnerReport r = report_of(s, before);
  r.interrupted = stop.load();
  return r;
}

}  // namespace dustagg
