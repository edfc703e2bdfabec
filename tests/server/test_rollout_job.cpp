#include <catch2/catch.hpp>

#include "core/home.h"
#include "evaluation_test_support.h"
#include "server/evaluation/evaluation_runner.h"
#include "server/execution/rollout_job.h"
#include "server/execution/training_context.h"

using namespace locomod;

TEST_CASE("a rollout job is a training job or an evaluation, and a worker rebuilds the right context from its JSON",
          "[rollout_job]") {
  const TrainingJob job = parse_job(nlohmann::json::parse(R"({"behaviour": "base", "rollout_seconds": 1})"), "test",
                                    *test::plugins(), {});
  const EvaluationWork work = evaluation_work(parse_eval_plan(test::tree_plan(), "plan.json", locomod_home()));
  const RolloutJob training(job), evaluation(work);
  CHECK(training.training() == &job);
  CHECK(evaluation.training() == nullptr);
  CHECK(training.to_json() == to_json(job));
  CHECK(evaluation.to_json() == to_json(work));

  const auto from_training = rollout_context_from_json(training.to_json(), test::plugins());
  const auto from_evaluation = rollout_context_from_json(evaluation.to_json(), test::plugins());
  CHECK(dynamic_cast<const TrainingContext*>(from_training.get()));
  CHECK(dynamic_cast<const EvaluationContext*>(from_evaluation.get()));
  // The rebuilt evaluation runs its rollouts as the original does.
  const RolloutOutcome here = evaluation.context(test::plugins())->run({"e", 0, 1, {}, 102});
  const RolloutOutcome there = from_evaluation->run({"e", 0, 1, {}, 102});
  CHECK(to_json(here) == to_json(there));
}
