#include <catch2/catch.hpp>
#include <fstream>

#include "evaluation_test_support.h"
#include "server/evaluation/evaluation_learning.h"
#include "server/training/run_directory.h"
#include "server/training/training_loop.h"
#include "server_test_support.h"

using namespace locomod;

namespace {

/// Trains a made-up job (no physics) into `folder` through RunDirectory; returns the mean
/// reward of every iteration as the loop saw it.
std::vector<double> train_into(const std::string& folder, uint64_t seed) {
  TrainingJob job;
  job.behaviour = "base";
  job.name = "curve";
  job.iterations = 15;
  job.rollouts = 4;
  job.noise = 0.05;
  job.seed = seed;
  job.initial = test::walking_weights();
  struct Curve : TrainingObserver {
    RunDirectory dir;
    std::vector<double> means;
    Curve(const std::string& f, const TrainingJob& j) : dir(f, j) {}
    void iteration_done(const TrainingRun& run, const IterationRecord& r) override {
      dir.iteration_done(run, r);
      means.push_back(r.mean);
    }
  } observer(folder, job);
  TrainingRun run("curve", job);
  test::FakeExecutor executor;
  run_training(run, executor, observer);
  return observer.means;
}

}  // namespace

TEST_CASE("learning curves are read back from the log.csv a RunDirectory writes, runs named as written") {
  test::TempDir dir("learning");
  const std::vector<double> a = train_into(dir.path() + "/run_1", 1), b = train_into(dir.path() + "/run_2", 2);
  const std::vector<double> read = read_reward_curve(dir.path() + "/run_1/log.csv");
  REQUIRE(read.size() == a.size());
  for (size_t i = 0; i < a.size(); ++i) CHECK(read[i] == Approx(a[i]).epsilon(1e-8));

  EvalPlan files, written;
  files.learning = {{"made up", {dir.path() + "/run_1", dir.path() + "/run_2"}}};
  written.learning = {{"made up", {"run_1", "run_2"}}};
  const std::vector<LearningCurves> all = plan_learning(files, written);
  REQUIRE(all.size() == 1);
  const LearningCurves& c = all[0];
  CHECK(c.runs == std::vector<std::string>{"run_1", "run_2"});  // named as the plan writes them
  REQUIRE(c.band.mean.size() == 15);
  CHECK(c.band.mean[3] == Approx((a[3] + b[3]) / 2).epsilon(1e-8));
  CHECK(c.band.sd[3] == Approx(std::abs(a[3] - b[3]) / std::sqrt(2.0)).epsilon(1e-6));
  CHECK(c.iterations_to_90pct[0] == iterations_to_fraction(read));
  const nlohmann::json j = to_json(c);
  CHECK(j["label"] == "made up");
  CHECK(j["runs"].size() == 2);
  CHECK(j["reward_mean"].size() == 15);
}

TEST_CASE("a broken log.csv is named with its line") {
  test::TempDir dir("learning");
  const std::string path = dir.path() + "/log.csv";
  std::ofstream(path) << "iteration,sigma,reward_max\n0,0.1,2\n";
  CHECK_THROWS_WITH(read_reward_curve(path),
                    Catch::Contains(path) && Catch::Contains("line 1") && Catch::Contains("reward_mean"));
  std::ofstream(path) << "iteration,reward_mean\n0,1.5\n1,oops\n";
  CHECK_THROWS_WITH(read_reward_curve(path), Catch::Contains("line 3") && Catch::Contains("oops"));
  CHECK_THROWS_WITH(read_reward_curve(dir.path() + "/none.csv"), Catch::Contains("none.csv"));
}
