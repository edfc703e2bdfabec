#include <catch2/catch.hpp>

#include "server/evaluation/evaluation_table.h"

using namespace locomod;

namespace {
/// A plan of one case: seeds 1 and 2 at two values of one scene parameter (four rollouts).
EvalPlan two_point_plan(const std::string& name, const std::string& scene, const std::string& param,
                        std::vector<double> values) {
  EvalPlan plan;
  plan.controller = {"with module", "c.json", {}, {}};
  EvalCase c;
  c.name = name;
  c.scene = scene;
  c.seeds = {1, 2};
  c.sweep = {{param, std::move(values)}};
  plan.cases = {c};
  return plan;
}
}  // namespace

TEST_CASE("the table has a block per case with its plotted metrics and success counts") {
  EvalPlan plan = two_point_plan("plates", "obstacle", "plate_height", {0.04, 0.06});
  plan.cases[0].plot = {"success_rate", "height_gained_m"};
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
  CHECK_THAT(t, Catch::Contains("plate_height=0.06") && Catch::Contains("1/2 [9-91%]"));  // Wilson, 95 %
  CHECK_THAT(t, Catch::Contains("2/2 [34-100%]"));
  CHECK_THAT(t, Catch::Contains("0.025 +-"));  // mean height gained at 0.06: (0.02 + 0.03) / 2
}

TEST_CASE("the table counts failed rollouts and shows no metric where every rollout failed") {
  const EvalPlan plan = two_point_plan("course", "advanced_course", "gap_length", {0.3, 0.8});
  std::vector<EvalRollout> r(4);
  for (size_t i = 0; i < 4; ++i) {
    r[i].point = i / 2;
    r[i].metrics.distance_m = 2.0;
    r[i].metrics.failed = i != 0;
    if (i != 0) r[i].failure = "fell off the scene";
  }
  const std::string t = report_table(plan, summarise(r));
  CHECK_THAT(t, Catch::Contains("0/2 [0-66%] (1 failed)") && Catch::Contains("0/2 [0-66%] (2 failed)"));
  CHECK_THAT(t, Catch::Contains("2 +- "));  // the one sane rollout of gap 0.3
  CHECK_THAT(t, !Catch::Contains("nan"));
}

TEST_CASE("an exact case says so and gives its counts without an interval") {
  EvalPlan plan = two_point_plan("course", "advanced_course", "gap_length", {0.3, 0.8});
  plan.cases[0].exact = true;
  std::vector<EvalRollout> r(4);
  for (size_t i = 0; i < 4; ++i) {
    r[i].point = i / 2;
    r[i].metrics.reached_goal = i != 1;
  }
  const std::string t = report_table(plan, summarise(r));
  CHECK_THAT(t, Catch::Contains("case course (advanced_course, 2 seeds: every start phase, rates exact)"));
  CHECK_THAT(t, Catch::Contains("1/2 exact") && Catch::Contains("2/2 exact"));
  CHECK_THAT(t, Catch::Contains("success (exact)") && !Catch::Contains("95% CI"));
  CHECK_THAT(t, !Catch::Contains("%]"));
}
