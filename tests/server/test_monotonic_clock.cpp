#include <catch2/catch.hpp>

#include "server/deploy/monotonic_clock.h"

using namespace locomod::deploy;

TEST_CASE("sleeping until a monotonic deadline wakes after it, and at once for a past one", "[monotonic_clock]") {
  const double t0 = monotonic_now_s();
  monotonic_sleep_until(t0 + 0.02);
  CHECK(monotonic_now_s() >= t0 + 0.02);
  const double t1 = monotonic_now_s();
  monotonic_sleep_until(t1 - 1.0);
  CHECK(monotonic_now_s() - t1 < 0.01);
}
