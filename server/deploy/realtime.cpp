#include "server/deploy/realtime.h"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <cstring>

namespace locomod::deploy {
namespace {

// Pre-faulted at the loop's start: deeper than the loop's calls go.
constexpr size_t kStackPrefault = 256 * 1024;

void touch_stack() {
  unsigned char pages[kStackPrefault];
  for (size_t i = 0; i < kStackPrefault; i += 4096) pages[i] = 0;
  // Keeps the writes: the compiler may not drop stores whose memory escapes.
  asm volatile("" : : "r"(pages) : "memory");
}

}  // namespace

std::string go_realtime(int priority) {
  std::string why;
  if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0) why = std::string("memory not locked (") + std::strerror(errno) + ")";
  sched_param p{};
  p.sched_priority = priority;
  if (sched_setscheduler(0, SCHED_FIFO, &p) != 0)
    why += (why.empty() ? "" : "; ") + std::string("SCHED_FIFO refused (") + std::strerror(errno) + ")";
  return why;
}

std::string raise_this_thread(int priority) {
  sched_param p{};
  p.sched_priority = priority;
  const int err = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p);
  touch_stack();
  return err == 0 ? "" : std::string("SCHED_FIFO refused (") + std::strerror(err) + ")";
}

}  // namespace locomod::deploy
