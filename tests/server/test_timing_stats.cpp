#include <catch2/catch.hpp>

#include "server/deploy/timing_stats.h"

using locomod::deploy::TimingStats;

TEST_CASE("timing percentiles are by nearest rank", "[timing_stats]") {
  TimingStats t;
  CHECK(t.percentile(50) == 0);
  for (int i = 100; i >= 1; --i) t.add(i * 1e-3);
  CHECK(t.count() == 100);
  CHECK(t.percentile(50) == Approx(0.050));
  CHECK(t.percentile(99) == Approx(0.099));
  CHECK(t.percentile(100) == Approx(0.100));
  CHECK(t.max() == Approx(0.100));
}
