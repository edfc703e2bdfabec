#include <catch2/catch.hpp>

#include "server/training/training_run.h"
#include "server_test_support.h"

using namespace locomod;

namespace {
TrainingJob small_job() {
  TrainingJob job;
  job.behaviour = "base";
  job.name = "test";
  job.iterations = 12;
  job.rollouts = 4;
  job.noise = 0.05;
  job.seed = 3;
  job.initial.robot = "morf";
  job.initial.joint_groups = {"BC", "CF", "FT"};
  job.initial.weights.assign(3 * kKernels, 0.0);
  job.learn = job.initial.joint_groups;
  return job;
}

/// test::fake_outcome for every task: lets the loop be tested without physics.
std::vector<RolloutOutcome> evaluate(const std::vector<RolloutTask>& tasks) {
  std::vector<RolloutOutcome> out;
  for (const RolloutTask& t : tasks) out.push_back(test::fake_outcome(t));
  return out;
}
}  // namespace

TEST_CASE("a training run improves a made-up reward and keeps its best weights") {
  TrainingRun run("job-1", small_job());
  std::vector<double> means;
  while (!run.finished()) means.push_back(run.complete(evaluate(run.tasks())).mean);
  CHECK(run.iteration() == 12);
  CHECK(means.back() > means.front());
  CHECK(run.best_mean().provenance.reward >= means.back());
  CHECK(run.best_mean().provenance.job == "test");  // the job's name, whatever the run's id
  CHECK(run.latest().behaviour == "base");
}

TEST_CASE("learned weight sets record the parameters the job overrode") {
  TrainingJob job = small_job();
  job.param_overrides = {{"w_slip", 0.25}};
  TrainingRun run("job-2", job);
  run.complete(evaluate(run.tasks()));
  const std::map<std::string, double> expected = {{"w_slip", 0.25}};
  CHECK(run.best_mean().params == expected);
  CHECK(run.latest().params == expected);
  CHECK(TrainingRun("job-3", small_job()).latest().params.empty());
}

TEST_CASE("a job learning only BC leaves the CF and FT weights where they start") {
  TrainingJob job = small_job();
  job.initial.weights.assign(3 * kKernels, 0.25);
  job.learn = {"BC"};
  TrainingRun run("job-4", job);
  while (!run.finished()) run.complete(evaluate(run.tasks()));
  const WeightSet w = run.latest();
  for (int i = 0; i < kKernels; ++i) {
    INFO("kernel " << i);
    CHECK(w.weights[i] != 0.25);
    CHECK(w.weights[kKernels + i] == 0.25);
    CHECK(w.weights[2 * kKernels + i] == 0.25);
  }
}

TEST_CASE("tasks carry seeds that depend only on job seed, iteration and rollout") {
  TrainingRun a("a", small_job()), b("b", small_job());
  const auto ta = a.tasks(), tb = b.tasks();
  REQUIRE(ta.size() == 4);
  for (size_t k = 0; k < ta.size(); ++k) {
    CHECK(ta[k].seed == tb[k].seed);
    CHECK(ta[k].seed == rollout_seed(3, 0, static_cast<int>(k)));
    CHECK(ta[k].weights == tb[k].weights);
  }
  CHECK(rollout_seed(3, 0, 1) != rollout_seed(3, 1, 0));
  CHECK(a.tasks()[2].weights == ta[2].weights);  // asking again gives the same candidates
}

TEST_CASE("with shared_world every candidate of an iteration gets the same world, a new one each iteration") {
  TrainingJob job = small_job();
  job.shared_world = true;
  TrainingRun run("shared", job);
  const auto first = run.tasks();
  for (const RolloutTask& t : first) CHECK(t.seed == rollout_seed(3, 0, 0));
  CHECK(first[1].weights != first[2].weights);  // the candidates still differ
  run.complete(evaluate(first));
  const auto second = run.tasks();
  for (const RolloutTask& t : second) CHECK(t.seed == rollout_seed(3, 1, 0));
}

TEST_CASE("a run resumed from its state ends bit-identical to an uninterrupted one") {
  TrainingRun straight("j", small_job());
  while (!straight.finished()) straight.complete(evaluate(straight.tasks()));

  TrainingRun first("j", small_job());
  for (int i = 0; i < 5; ++i) first.complete(evaluate(first.tasks()));
  const nlohmann::json saved = nlohmann::json::parse(first.state().dump());
  TrainingRun resumed = TrainingRun::resume("j", small_job(), saved);
  CHECK(resumed.iteration() == 5);
  while (!resumed.finished()) resumed.complete(evaluate(resumed.tasks()));
  CHECK(resumed.latest().weights == straight.latest().weights);
  CHECK(resumed.best_mean().weights == straight.best_mean().weights);
  CHECK(resumed.best_max().weights == straight.best_max().weights);
}

TEST_CASE("failed rollouts rank with the worst sane one and are counted") {
  TrainingRun run("j", small_job());
  std::vector<RolloutOutcome> out = evaluate(run.tasks());
  out[1].failure = "physics blew up";
  out[1].reward.total = 1e9;  // whatever it says, it must not win
  const IterationRecord r = run.complete(out);
  CHECK(r.failures == 1);
  CHECK(r.max < 1e9);
  double worst = 1e300;
  for (size_t k = 0; k < out.size(); ++k)
    if (k != 1) worst = std::min(worst, out[k].reward.total);
  CHECK(r.min == worst);
  CHECK(r.term_names == std::vector<std::string>{"cost", "seed_bit"});
}

TEST_CASE("best_mean takes the iteration with the fewest failed rollouts before the best mean") {
  TrainingRun run("j", small_job());
  // Iteration 0: nothing fails, every rollout scores 1.
  std::vector<RolloutOutcome> out = evaluate(run.tasks());
  for (RolloutOutcome& o : out) o.reward.total = 1.0;
  run.complete(out);
  // Iteration 1: all but one fail; the sane one scores 5, so the ranked mean is 5.
  out = evaluate(run.tasks());
  for (size_t k = 0; k < out.size(); ++k) {
    out[k].reward.total = 5.0;
    if (k > 0) out[k].failure = "fell off the scene";
  }
  CHECK(run.complete(out).mean == Approx(5.0));
  CHECK(run.best_mean().provenance.iteration == 0);
  // Iteration 2: no failures and a better mean than iteration 0 replace it.
  out = evaluate(run.tasks());
  for (RolloutOutcome& o : out) o.reward.total = 2.0;
  run.complete(out);
  CHECK(run.best_mean().provenance.iteration == 2);
  CHECK(run.best_max().provenance.iteration == 1);  // best_max is the best sane rollout
}

TEST_CASE("complete() checks it gets one outcome per task") {
  TrainingRun run("j", small_job());
  std::vector<RolloutOutcome> out = evaluate(run.tasks());
  out.pop_back();
  CHECK_THROWS_AS(run.complete(out), std::invalid_argument);
}

TEST_CASE("held-out seeds add the mean candidate's rollouts to the iterations they score") {
  TrainingJob job = small_job();
  job.iterations = 5;
  job.holdout = {{9001, 9002, 9003}, 2};
  CHECK_FALSE(job.holdout_due(0));
  CHECK(job.holdout_due(1));
  CHECK(job.holdout_due(4));  // the last iteration always
  TrainingRun run("h", job);
  const std::vector<RolloutTask> first = run.tasks();
  CHECK(first.size() == 4);
  CHECK_FALSE(run.complete(evaluate(first)).holdout);
  CHECK_FALSE(run.best_holdout());
  const std::vector<double> mean = nlohmann::json::parse(run.state().dump())["pibb"]["theta"];
  const std::vector<RolloutTask> second = run.tasks();
  REQUIRE(second.size() == 7);
  for (size_t h = 0; h < 3; ++h) {
    CHECK(second[4 + h].k == int(4 + h));
    CHECK(second[4 + h].seed == job.holdout.seeds[h]);  // as an eval plan's seed: no derivation
    CHECK(second[4 + h].weights == mean);               // the mean candidate, not an explored one
  }
  std::vector<RolloutOutcome> out = evaluate(second);
  out[5].failure = "fell off the scene";
  out[6].metrics.reached_goal = true;
  CHECK_THROWS_AS(run.complete({out.begin(), out.begin() + 4}), std::invalid_argument);
  const IterationRecord r = run.complete(out);
  REQUIRE(r.holdout);
  CHECK(r.outcomes.size() == 4);  // the held-out rollouts never reach the learner's record
  CHECK(r.holdout->rollouts == 3);
  CHECK(r.holdout->failures == 1);
  CHECK(r.holdout->successes == 1);
  CHECK(r.holdout->mean == Approx(out[4].reward.total));  // every held-out rollout of one candidate scores alike here
  REQUIRE(run.best_holdout());
  CHECK(run.best_holdout()->weights == mean);
  CHECK(run.best_holdout()->provenance.iteration == 1);
  CHECK(run.best_holdout()->provenance.reward == r.holdout->mean);
}

TEST_CASE("a run with held-out seeds resumed from its state keeps the same best_holdout") {
  TrainingJob job = small_job();
  job.holdout = {{9001, 9002}, 1};
  TrainingRun straight("j", job);
  while (!straight.finished()) straight.complete(evaluate(straight.tasks()));

  TrainingRun first("j", job);
  for (int i = 0; i < 5; ++i) first.complete(evaluate(first.tasks()));
  TrainingRun resumed = TrainingRun::resume("j", job, nlohmann::json::parse(first.state().dump()));
  while (!resumed.finished()) resumed.complete(evaluate(resumed.tasks()));
  REQUIRE(resumed.best_holdout());
  CHECK(resumed.best_holdout()->weights == straight.best_holdout()->weights);
  CHECK(resumed.best_holdout()->provenance.iteration == straight.best_holdout()->provenance.iteration);
  CHECK(resumed.state() == straight.state());
  CHECK_FALSE(TrainingRun("k", small_job()).state().contains("best_holdout"));  // other jobs' states as they were
}

TEST_CASE("a run whose seed makes a held-out seed a training seed is refused") {
  TrainingJob job = small_job();
  job.holdout = {{rollout_seed(job.seed, 3, 2)}, 1};
  CHECK_THAT(holdout_overlap(job), Catch::Contains("rollout 2 of iteration 3"));
  CHECK_THROWS_WITH(TrainingRun("j", job), Catch::Contains("disjoint from the training seeds"));
  job.seed += 1000;  // (seed + 1 would not do: rollout_seed(s + 1, i, k) == rollout_seed(s, i + 1, k))
  CHECK(holdout_overlap(job).empty());
}

TEST_CASE("best_holdout takes the iteration with the most held-out rollouts at the goal, then the fewest failures") {
  TrainingJob job = small_job();
  job.iterations = 3;
  job.holdout = {{9001, 9002, 9003, 9004}, 1};
  TrainingRun run("h", job);
  const auto iterate = [&](int goals, int failures) {
    std::vector<RolloutOutcome> out = evaluate(run.tasks());
    for (int h = 0; h < goals; ++h) out[4 + h].metrics.reached_goal = true;
    for (int h = 0; h < failures; ++h) out[7 - h].failure = "fell off the scene";
    run.complete(out);
  };
  iterate(1, 0);
  iterate(3, 1);  // more at the goal wins despite a failure
  iterate(3, 0);  // as many at the goal and fewer failures wins
  REQUIRE(run.best_holdout());
  CHECK(run.best_holdout()->provenance.iteration == 2);
  CHECK(run.state()["best_holdout"]["successes"] == 3);
}
