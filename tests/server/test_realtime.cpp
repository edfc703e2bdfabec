#include <catch2/catch.hpp>

#include <pthread.h>
#include <sched.h>

#include <thread>

#include "server/deploy/realtime.h"

using namespace locomod::deploy;

TEST_CASE("the loop's priority is above the bridge's, above the simulator's, and a refusal says why", "[realtime]") {
  static_assert(kLoopPriority > kBridgePriority && kBridgePriority > kSimulatorPriority);
  // In a thread of its own: the test's main thread keeps its scheduling.
  std::string why;
  int policy = -1;
  sched_param p{};
  std::thread([&] {
    why = raise_this_thread(kBridgePriority);
    pthread_getschedparam(pthread_self(), &policy, &p);
  }).join();
  if (why.empty()) {
    CHECK(policy == SCHED_FIFO);
    CHECK(p.sched_priority == kBridgePriority);
  } else {
    CHECK_THAT(why, Catch::Contains("SCHED_FIFO refused"));  // no CAP_SYS_NICE here
    CHECK(policy == SCHED_OTHER);
  }
}
