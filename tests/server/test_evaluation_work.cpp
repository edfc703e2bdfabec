#include <catch2/catch.hpp>

#include "core/home.h"
#include "core/metrics_json.h"
#include "evaluation_test_support.h"
#include "server/evaluation/evaluation_runner.h"
#include "server/execution/evaluation_work.h"

using namespace locomod;

namespace {

EvaluationWork tree_work() {
  return evaluation_work(parse_eval_plan(test::tree_plan(), "plan.json", locomod_home()));
}

}  // namespace

TEST_CASE("evaluation work lists its rollouts setup by setup, point by point, seed by seed", "[evaluation_work]") {
  const EvaluationWork work = tree_work();
  REQUIRE(work.setups.size() == 4);  // 2 controllers x 2 cases
  const std::vector<EvaluationRolloutIndex> r = work.rollouts();
  REQUIRE(r.size() == 12);
  CHECK(r[0].setup == 0);
  CHECK(r[0].seed == 101);
  CHECK(r[1].seed == 102);
  CHECK(r[2].point == 1);
  CHECK(r[4].setup == 1);
  CHECK(r[11].setup == 3);
  CHECK(work.setups[1].remove_at.at("obstacle") == 0.5);
  CHECK(work.setups[3].remove_at.empty());  // the baseline has no obstacle module to lose
}

TEST_CASE("evaluation work survives JSON with its weights inline and is told from a training job",
          "[evaluation_work]") {
  const EvaluationWork work = tree_work();
  const nlohmann::json j = nlohmann::json::parse(to_json(work).dump());
  CHECK(is_evaluation_work(j));
  CHECK_FALSE(is_evaluation_work(nlohmann::json::parse(R"({"behaviour": "base"})")));
  const EvaluationWork back = evaluation_work_from_json(j);
  CHECK(to_json(back) == to_json(work));
  CHECK(back.setups[0].controller.modules.at(0).weights.weights == work.setups[0].controller.modules.at(0).weights.weights);
  CHECK_FALSE(j["setups"][0].contains("randomise"));  // work that randomises nothing says nothing of it
  EvaluationWork randomised = work;
  randomised.setups[1].randomise.servo_latency_steps = {1, 2};
  const EvaluationWork randomised_back = evaluation_work_from_json(nlohmann::json::parse(to_json(randomised).dump()));
  CHECK(randomised_back.setups[1].randomise == randomised.setups[1].randomise);
  CHECK_FALSE(randomised_back.setups[0].randomise.any());
  nlohmann::json broken = j;
  broken["setups"][0].erase("seeds");
  CHECK_THROWS_WITH(evaluation_work_from_json(broken), Catch::Contains("seeds"));
}

TEST_CASE("an evaluation context runs rollout k to the same outcome every time, recorded when asked",
          "[evaluation_work]") {
  const EvaluationContext context(tree_work(), test::plugins());
  const RolloutOutcome a = context.run({"e", 0, 3, {}, 102}), b = context.run({"e", 7, 3, {}, 102});
  REQUIRE(a.failure.empty());
  CHECK(a.k == 3);
  CHECK(b.iteration == 7);
  CHECK(to_json(a.metrics) == to_json(b.metrics));
  CHECK(a.rewards.contains("base"));
  CHECK(a.rewards.contains("obstacle"));
  CHECK(a.recording.is_null());
  const RolloutOutcome recorded = context.run({"e", 0, 4, {}, 101});  // case "fault", seed 101
  CHECK(recorded.recording["frames"].size() == 60);
  const RolloutOutcome other_seed = context.run({"e", 0, 2, {}, 101});
  CHECK(to_json(other_seed.metrics) != to_json(a.metrics));  // the same point, another seed

  const RolloutOutcome none = context.run({"e", 0, 12, {}, 0});
  CHECK(none.metrics.failed == 1);
  CHECK_THAT(none.failure, Catch::Contains("no rollout 12"));
}

TEST_CASE("an evaluation context that cannot assemble a controller throws naming the weights", "[evaluation_work]") {
  EvaluationWork work = tree_work();
  work.setups[0].controller.modules[0].name = "no_such_plugin";
  CHECK_THROWS_WITH(EvaluationContext(work, test::plugins()), Catch::Contains("no_such_plugin"));
}
