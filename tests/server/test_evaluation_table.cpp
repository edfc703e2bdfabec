#include <catch2/catch.hpp>

#include "server/evaluation_table.h"

using namespace locomod;

TEST_CASE("the table has a block per case with its plotted metrics and success counts") {
  EvalPlan plan;
  plan.controller = {"with module", "c.json", {}};
  EvalCase c;
  c.name = "plates";
  c.scene = "obstacle";
  c.seeds = {1, 2};
  c.sweep = {{"plate_height", {0.04, 0.06}}};
  c.plot = {"success_rate", "height_gained_m"};
  plan.cases = {c};
  std::vector<EvalRollout> r(4);
  for (size_t i = 0; i < 4; ++i) {
    r[i].point = i / 2;
    r[i].metrics.reached_goal = i != 3;
    r[i].metrics.height_gained_m = 0.01 * i;
  }
  const std::string t = report_table(plan, summarise(r));
  CHECK_THAT(t, Catch::Contains("case plates (obstacle, 2 seeds)"));
  CHECK_THAT(t, Catch::Contains("height_gained_m") && Catch::Contains("distance_m"));
  CHECK_THAT(t, Catch::Contains("plate_height=0.04") && Catch::Contains("2/2"));
  CHECK_THAT(t, Catch::Contains("plate_height=0.06") && Catch::Contains("1/2"));
  CHECK_THAT(t, Catch::Contains("0.025 +-"));  // mean height gained at 0.06: (0.02 + 0.03) / 2
}
