#include "dustagg/study/thread_grant.hpp"

#include <signal.h>

#include "dustagg/engine/thread_budget.hpp"

namespace dustagg {

namespace {
void on_grant(int, siginfo_t* info, void*) {
  if (info && info->si_code == SI_QUEUE) set_granted_threads(info->si_value.sival_int);
}
}  // namespace

// Real-time signals queue (each grant is delivered, in order) and carry a value; glibc's SIGRTMIN
// already excludes the ones its threads use.
int thread_grant_signal() { return SIGRTMIN; }

sigset_t thread_grant_mask() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, thread_grant_signal());
  return set;
}

void accept_thread_grants() {
  struct sigaction sa {};
  sa.sa_sigaction = on_grant;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_SIGINFO | SA_RESTART;
  sigaction(thread_grant_signal(), &sa, nullptr);
  const sigset_t set = thread_grant_mask();
  pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
}

bool send_thread_grant(pid_t pid, int threads) {
  union sigval value {};
  value.sival_int = threads;
  return sigqueue(pid, thread_grant_signal(), value) == 0;
}

}  // namespace dustagg
