// The grants of `study run` to its tasks (study/thread_grant.hpp): a queued signal whose value
// becomes the engine's thread count (engine_threads), kept pending while the task has not yet
// installed its handler (the runner spawns tasks with the signal blocked).
#include <gtest/gtest.h>

#include <omp.h>
#include <pthread.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "dustagg/engine/thread_budget.hpp"
#include "dustagg/study/thread_grant.hpp"

using namespace dustagg;

namespace {

// Waits (up to a second) for the grant to arrive: a signal to the process may be delivered on
// another thread, after sigqueue has returned.
int granted_after_waiting(int expected) {
  for (int k = 0; k < 1000 && granted_threads() != expected; ++k) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  return granted_threads();
}

// Restores the signal's disposition and mask and the process's grant.
class GrantScope {
 public:
  GrantScope() {
    sigaction(thread_grant_signal(), nullptr, &saved_);
    pthread_sigmask(SIG_BLOCK, nullptr, &mask_);
  }
  ~GrantScope() {
    sigaction(thread_grant_signal(), &saved_, nullptr);
    pthread_sigmask(SIG_SETMASK, &mask_, nullptr);
    set_granted_threads(0);
  }

 private:
  struct sigaction saved_ {};
  sigset_t mask_;
};

}  // namespace

TEST(ThreadGrant, AGrantSetsTheEnginesThreadsAndZeroGivesTheBudgetBack) {
  GrantScope scope;
  const int budget = omp_get_max_threads();
  accept_thread_grants();
  ASSERT_TRUE(send_thread_grant(getpid(), budget + 3));
  EXPECT_EQ(granted_after_waiting(budget + 3), budget + 3);
  EXPECT_EQ(engine_threads(), budget + 3);
  ASSERT_TRUE(send_thread_grant(getpid(), 1));
  EXPECT_EQ(granted_after_waiting(1), 1);
  EXPECT_EQ(engine_threads(), 1);
  set_granted_threads(0);
  EXPECT_EQ(engine_threads(), budget);
}

// In a forked child, which has one thread as a task process has before its engine starts: a
// signal to the process while the test binary's other threads (OpenMP's) leave it unblocked
// would go to one of them, with the default action.
TEST(ThreadGrant, AGrantSentBeforeTheHandlerWaitsForIt) {
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const sigset_t grant = thread_grant_mask();
    pthread_sigmask(SIG_BLOCK, &grant, nullptr);  // as the runner spawns a task
    // A signal a one-thread process sends itself while blocking it is pending when sigqueue
    // returns: nothing to wait for before looking.
    if (!send_thread_grant(getpid(), 5)) _exit(10);
    if (granted_threads() != 0) _exit(11);  // delivered while blocked
    sigset_t pending;
    sigpending(&pending);
    if (!sigismember(&pending, thread_grant_signal())) _exit(12);  // lost instead of kept pending
    accept_thread_grants();
    _exit(granted_after_waiting(5) == 5 ? 0 : 13);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status)) << "the child died of a signal: " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  EXPECT_EQ(WEXITSTATUS(status), 0) << "10: not sent, 11: delivered while blocked, 12: not pending, 13: not applied";
}

// A signal without a value (kill -RTMIN by hand) is not a grant. In a forked child, which has one
// thread: a signal it sends itself, unblocked, is delivered before kill() returns (POSIX), so the
// child knows without waiting that the plain kill was handled, and that a real grant then is.
TEST(ThreadGrant, ASignalWithoutAValueIsIgnored) {
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    accept_thread_grants();
    set_granted_threads(4);
    if (kill(getpid(), thread_grant_signal()) != 0) _exit(10);
    if (granted_threads() != 4) _exit(11);  // a plain kill (value 0) taken as a grant
    if (!send_thread_grant(getpid(), 6)) _exit(12);
    _exit(granted_threads() == 6 ? 0 : 13);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status)) << "the child died of a signal: " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  EXPECT_EQ(WEXITSTATUS(status), 0) << "10: not sent, 11: a plain kill was taken as a grant, 12: grant not sent, "
                                       "13: the handler did not apply a grant sent after it";
}
