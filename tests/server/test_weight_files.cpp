#include <catch2/catch.hpp>

#include <filesystem>

#include "core/weight_set_io.h"
#include "server/jobs/weight_files.h"
#include "server_test_support.h"

using namespace locomod;

namespace {
TrainingRun run_with_iterations(const std::string& id, int n) {
  const TrainingJob job =
      parse_job(nlohmann::json::parse(R"({"behaviour": "base", "iterations": 10, "rollouts": 3})"), "test",
                *test::plugins(), {});
  TrainingRun run(id, job);
  for (int i = 0; i < n; ++i) {
    std::vector<RolloutOutcome> out;
    for (const RolloutTask& t : run.tasks()) out.push_back(test::fake_outcome(t));
    run.complete(out);
  }
  return run;
}
}  // namespace

TEST_CASE("weight files: written later in the background, newest version wins", "[weight_files]") {
  test::TempDir dir("weights");
  TrainingRun run = run_with_iterations("j1", 1);
  {
    WeightFiles files(dir.path());
    files.write_later(run);
    TrainingRun later = run_with_iterations("j1", 3);
    files.write_later(later);
  }  // the destructor writes what is pending
  const WeightSet latest = read_weight_set(dir.path() + "/j1/latest.json");
  CHECK(latest.provenance.iteration == 3);
  CHECK(latest.weights == run_with_iterations("j1", 3).latest().weights);
  CHECK(read_weight_set(dir.path() + "/j1/best_max.json").provenance.job == "base");  // the job's name
  for (const auto& e : std::filesystem::directory_iterator(dir.path() + "/j1"))
    CHECK(e.path().extension() == ".json");  // no temporary file left behind
}

TEST_CASE("weight files: write_now is on disk on return - remove deletes the folder", "[weight_files]") {
  test::TempDir dir("weights");
  WeightFiles files(dir.path());
  const TrainingRun run = run_with_iterations("j2", 2);
  files.write_now(run);
  CHECK(read_weight_set(files.path("j2", "best_mean")).weights == run.best_mean().weights);
  files.remove("j2");
  CHECK_FALSE(std::filesystem::exists(dir.path() + "/j2"));
  CHECK_THROWS_WITH(files.path("j2", "../../etc/passwd"), Catch::Contains("unknown weight set"));
}

TEST_CASE("weight files: best_holdout only for a job scored on held-out seeds", "[weight_files]") {
  test::TempDir dir("weights");
  WeightFiles files(dir.path());
  files.write_now(run_with_iterations("plain", 1));
  CHECK_FALSE(std::filesystem::exists(files.path("plain", "best_holdout")));
  const TrainingJob job = parse_job(
      nlohmann::json::parse(R"({"behaviour": "base", "iterations": 2, "rollouts": 3, "holdout": {"seeds": [9001]}})"),
      "test", *test::plugins(), {});
  TrainingRun run("held", job);
  while (!run.finished()) {
    std::vector<RolloutOutcome> out;
    for (const RolloutTask& t : run.tasks()) out.push_back(test::fake_outcome(t));
    run.complete(out);
  }
  files.write_now(run);
  REQUIRE(run.best_holdout());
  CHECK(read_weight_set(files.path("held", "best_holdout")).weights == run.best_holdout()->weights);
}
