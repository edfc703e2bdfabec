#include <catch2/catch.hpp>

#include "server/deploy/monotonic_clock.h"
#include "server/deploy/paced_clock.h"

using namespace locomod::deploy;

TEST_CASE("a paced clock's steps last dt / speed wall seconds and are never early", "[paced_clock]") {
  PacedClock clock(0.1, 10);  // 10 ms per step
  CHECK(clock.wall_period_s() == Approx(0.01));
  clock.start();
  const double t0 = monotonic_now_s();
  clock.sleep_until_step(3);
  CHECK(monotonic_now_s() - t0 >= 0.03 - 1e-4);  // never early; how late depends on the machine
  CHECK(clock.simulated_since_start() >= 0.3 - 1e-3);
  const double one = monotonic_now_s();
  clock.sleep_one_period();
  CHECK(monotonic_now_s() - one >= 0.01 - 1e-4);
}
