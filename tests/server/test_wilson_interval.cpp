#include <catch2/catch.hpp>

#include "server/evaluation/wilson_interval.h"

using namespace locomod;

TEST_CASE("the Wilson interval matches published values") {
  // 36/40: [0.7695, 0.9604] (Wilson 1927; the acceptance line).
  const RateInterval a = wilson_interval(36, 40);
  CHECK(a.lo == Approx(0.7695).margin(5e-4));
  CHECK(a.hi == Approx(0.9604).margin(5e-4));
  // 8/10: [0.4902, 0.9433].
  const RateInterval b = wilson_interval(8, 10);
  CHECK(b.lo == Approx(0.4902).margin(5e-4));
  CHECK(b.hi == Approx(0.9433).margin(5e-4));
}

TEST_CASE("the Wilson interval is not empty at the edges and stays between 0 and 1") {
  const RateInterval none = wilson_interval(0, 10), all = wilson_interval(10, 10);
  CHECK(none.lo == 0.0);
  CHECK(none.hi == Approx(0.2775).margin(5e-4));
  CHECK(all.lo == Approx(0.7225).margin(5e-4));
  CHECK(all.hi == 1.0);
  const RateInterval one = wilson_interval(1, 1);
  CHECK(one.lo > 0.0);
  CHECK(one.hi == 1.0);
}

TEST_CASE("more trials at the same rate narrow the Wilson interval") {
  const RateInterval small = wilson_interval(9, 10), large = wilson_interval(36, 40);
  CHECK(large.hi - large.lo < small.hi - small.lo);
  CHECK(small.lo < 0.9);
  CHECK(small.hi > 0.9);
}

TEST_CASE("no trials give the whole range") {
  const RateInterval r = wilson_interval(0, 0);
  CHECK(r.lo == 0.0);
  CHECK(r.hi == 1.0);
}
