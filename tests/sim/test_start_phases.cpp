#include "sim/start_phases.h"

#include <catch2/catch.hpp>
#include <set>

#include "sim/rollout.h"

using namespace locomod::sim;

TEST_CASE("a seed's start phase is the warm-up a rollout of it draws", "[start_phases]") {
  for (uint64_t seed : {0ull, 7ull, 40019ull, 83001ull, 18446744073709551615ull}) {
    const int phase = start_phase(seed);
    CHECK(phase >= 1);
    CHECK(phase <= kStartPhases);
    CHECK(start_draws(seed, 0.01).warmup_steps == 300 + phase);
  }
}

TEST_CASE("every start phase once: one seed per phase, each the first from `from` that draws it", "[start_phases]") {
  const std::vector<uint64_t> seeds = every_start_phase_seeds(1000);
  REQUIRE(seeds.size() == size_t(kStartPhases));
  std::set<int> phases;
  for (size_t i = 0; i < seeds.size(); ++i) {
    CHECK(start_phase(seeds[i]) == int(i) + 1);  // in phase order
    CHECK(seeds[i] >= 1000);
    phases.insert(start_phase(seeds[i]));
    for (uint64_t earlier = 1000; earlier < seeds[i]; ++earlier) REQUIRE(start_phase(earlier) != int(i) + 1);
  }
  CHECK(phases.size() == size_t(kStartPhases));
  CHECK(covers_every_start_phase(seeds));
  CHECK(every_start_phase_seeds(1000) == seeds);  // the same list every time
  CHECK(every_start_phase_seeds(0) != seeds);     // another start, other seeds, the same phases
}

TEST_CASE("40 consecutive seeds draw fewer than 40 phases and do not cover them all", "[start_phases]") {
  std::vector<uint64_t> seeds;
  std::set<int> phases;
  for (uint64_t s = 83001; s < 83041; ++s) {
    seeds.push_back(s);
    phases.insert(start_phase(s));
  }
  CHECK(start_phase(83001) == start_phase(83023));  // two seeds, one rollout
  CHECK(phases.size() < seeds.size());
  CHECK_FALSE(covers_every_start_phase(seeds));
}

TEST_CASE("the seeds may not run past 2^64 - 1", "[start_phases]") {
  CHECK_THROWS_AS(every_start_phase_seeds(18446744073709551615ull - 10), std::overflow_error);
}
