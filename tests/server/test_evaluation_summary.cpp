#include <catch2/catch.hpp>
#include <cmath>

#include "server/evaluation/evaluation_summary.h"

using namespace locomod;

namespace {

EvalRollout rollout(size_t point, bool goal, bool fell, bool failed, double distance) {
  EvalRollout r;
  r.point = point;
  r.metrics.reached_goal = goal;
  r.metrics.fell = fell;
  r.metrics.failed = failed;
  r.metrics.distance_m = distance;
  return r;
}

double metric(const EvalGroup& g, const std::string& name) {
  for (const auto& [n, s] : g.metrics)
    if (n == name) return s.mean;
  FAIL("no metric " << name);
  return 0;
}

}  // namespace

TEST_CASE("success means goal reached, not fallen, physics sane") {
  CHECK(rollout_succeeded(rollout(0, true, false, false, 0).metrics));
  CHECK_FALSE(rollout_succeeded(rollout(0, false, false, false, 0).metrics));
  CHECK_FALSE(rollout_succeeded(rollout(0, true, true, false, 0).metrics));
  CHECK_FALSE(rollout_succeeded(rollout(0, true, false, true, 0).metrics));
}

TEST_CASE("groups count successes and leave failed physics out of the statistics") {
  const std::vector<EvalRollout> r = {rollout(0, true, false, false, 0.4),  rollout(0, true, true, false, 0.2),
                                      rollout(0, false, false, false, 0.3), rollout(0, true, false, true, 99.0),
                                      rollout(1, true, false, false, 0.5),  rollout(1, true, false, false, 0.7)};
  const std::vector<EvalGroup> g = summarise(r);
  REQUIRE(g.size() == 2);
  CHECK(g[0].rollouts == 4);
  CHECK(g[0].successes == 1);
  CHECK(g[0].failed == 1);
  CHECK(g[0].success_rate == Approx(0.25));
  CHECK(g[0].success_ci95.lo == Approx(wilson_interval(1, 4).lo));  // 1 of 4: [0.046, 0.699]
  CHECK(g[0].success_ci95.hi == Approx(0.6994).margin(5e-4));
  CHECK(metric(g[0], "distance_m") == Approx(0.3));  // 0.4, 0.2, 0.3 without the failed 99
  CHECK(g[1].success_rate == 1.0);
  CHECK(g[1].success_ci95.hi == 1.0);
  CHECK(g[1].success_ci95.lo == Approx(wilson_interval(2, 2).lo));
  CHECK(metric(g[1], "distance_m") == Approx(0.6));
  CHECK(g[1].metrics.size() == summary_metrics().size());
}

TEST_CASE("a group whose every rollout failed has no statistics") {
  const std::vector<EvalGroup> g = summarise({rollout(0, false, false, true, 1.0)});
  REQUIRE(g.size() == 1);
  CHECK(g[0].success_rate == 0);
  CHECK(std::isnan(metric(g[0], "distance_m")));
}
