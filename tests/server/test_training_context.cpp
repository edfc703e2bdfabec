#include <catch2/catch.hpp>

#include "server/execution/training_context.h"
#include "server/training/training_run.h"
#include "server_test_support.h"

using namespace locomod;

namespace {

TrainingJob short_base_job() {
  return parse_job(nlohmann::json::parse(R"({"behaviour": "base", "iterations": 1, "rollouts": 2, "rollout_seconds": 1.5})"),
                   "test", *test::plugins(), {});
}

}  // namespace

TEST_CASE("a training context draws a ranged scene parameter per rollout and refuses an unknown one", "[training_context]") {
  TrainingJob job = parse_job(nlohmann::json::parse(R"({"behaviour": "base", "iterations": 1, "rollouts": 2,
      "rollout_seconds": 2, "scene": "posture", "scene_ranges": {"plate_height": [0.02, 0.06]}})"),
                              "test", *test::plugins(), {});
  const TrainingContext context(job, test::plugins());
  TrainingRun run("ranges", job);
  // Same weights, same seed, so only the drawn start differs from the fixed scene's.
  const RolloutTask task = run.tasks()[0];
  const RolloutOutcome drawn = context.run(task);
  REQUIRE(drawn.failure.empty());
  TrainingJob fixed = job;
  fixed.scene_ranges.clear();
  fixed.scene_params["plate_height"] = rollout_scene_params(job, task.seed).at("plate_height");
  CHECK(TrainingContext(fixed, test::plugins()).run(task).metrics.tilt_abs_mean_deg == drawn.metrics.tilt_abs_mean_deg);
  fixed.scene_params["plate_height"] = 0.04;
  CHECK(TrainingContext(fixed, test::plugins()).run(task).metrics.tilt_abs_mean_deg != drawn.metrics.tilt_abs_mean_deg);

  job.scene_ranges = {{"no_such_parameter", {0, 1}}};
  CHECK_THROWS_WITH(TrainingContext(job, test::plugins()), Catch::Contains("no_such_parameter"));
}

TEST_CASE("a training context runs the same task to the same outcome - bad weights fail the rollout, not the call",
          "[training_context]") {
  const TrainingJob job = short_base_job();
  const TrainingContext context(job, test::plugins());
  TrainingRun run("ctx", job);
  const RolloutTask task = run.tasks()[1];
  const RolloutOutcome a = context.run(task), b = context.run(task);
  REQUIRE(a.failure.empty());
  CHECK(a.k == 1);
  CHECK(a.reward.total == b.reward.total);
  CHECK(a.metrics.distance_m == b.metrics.distance_m);
  CHECK(a.metrics.duration_s == Approx(1.5).margin(0.02));
  CHECK_FALSE(a.reward.terms.empty());

  RolloutTask short_task = task;
  short_task.weights.resize(10);
  const RolloutOutcome bad = context.run(short_task);
  CHECK_THAT(bad.failure, Catch::Contains("10 weights, expected 60"));
}

TEST_CASE("a training context randomises every rollout from its seed when the job asks", "[training_context]") {
  const TrainingJob plain = short_base_job();
  TrainingJob job = plain;
  job.randomise.start_yaw_deg = 10;
  job.randomise.servo_gain_scale = {0.8, 1.2};
  TrainingRun run("randomised", job);
  const std::vector<RolloutTask> tasks = run.tasks();
  const TrainingContext context(job, test::plugins());
  const RolloutOutcome a = context.run(tasks[0]);
  REQUIRE(a.failure.empty());
  CHECK(to_json(a) == to_json(TrainingContext(job, test::plugins()).run(tasks[0])));  // another worker, same result
  CHECK(to_json(a) != to_json(TrainingContext(plain, test::plugins()).run(tasks[0])));
  CHECK(to_json(a) != to_json(context.run(tasks[1])));
}

TEST_CASE("a training context refuses modules_off naming a module the job does not have", "[training_context]") {
  TrainingJob job = short_base_job();
  job.randomise.modules_off = {{"posture", 0.5}};
  CHECK_THROWS_WITH(TrainingContext(job, test::plugins()),
                    "field 'randomise.modules_off.posture': the job has no module 'posture' (its modules: none)");
}
