// The grants of `study run` to its tasks (study/thread_grant.hpp): a queued signal whose value
// becomes the engine's thread count (engine_threads), kept pending while the task has not yet
// installed its handler (the runner spawns tasks with the signal blocked).
#include <gtest/gtest.h>

#include <omp.h>
#include <pthread.h>
#include <signal.h>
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

TEST(ThreadGrant, AGrantSentBeforeTheHandlerWaitsForIt) {
  GrantScope scope;
  const sigset_t grant = thread_grant_mask();
  pthread_sigmask(SIG_BLOCK, &grant, nullptr);  // as the runner spawns a task
  ASSERT_TRUE(send_thread_grant(getpid(), 5));
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(granted_threads(), 0) << "delivered while blocked";
  sigset_t pending;
  sigpending(&pending);
  EXPECT_TRUE(sigismember(&pending, thread_grant_signal())) << "the grant was lost instead of kept pending";
  accept_thread_grants();
  EXPECT_EQ(granted_after_waiting(5), 5);
}

// A signal without a value (kill -RTMIN by hand) is not a grant.
TEST(ThreadGrant, ASignalWithoutAValueIsIgnored) {
  GrantScope scope;
  accept_thread_grants();
  ASSERT_EQ(kill(getpid(), thread_grant_signal()), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(granted_threads(), 0);
}
