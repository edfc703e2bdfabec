#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/weight_set_io.h"
#include "process_support.h"
#include "server/training/run_directory.h"
#include "server/training/training_loop.h"
#include "server_test_support.h"

using namespace locomod;

namespace {

std::vector<std::string> lines_of(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

}  // namespace

TEST_CASE("run directory: job, one log row per iteration with every term, and the weight files", "[run_directory]") {
  test::TempDir dir("run-dir");
  const std::string folder = dir.path() + "/run";
  std::filesystem::create_directories(folder);
  std::ofstream(folder + "/log.csv") << "left over from an earlier run\n";

  const TrainingJob job = parse_job(nlohmann::json::parse(R"({"behaviour": "base", "iterations": 3, "rollouts": 4})"),
                                    "test", *test::plugins(), {});
  TrainingRun run("run", job);
  test::FakeExecutor executor;
  RunDirectory out(folder, job);
  REQUIRE(run_training(run, executor, out));

  CHECK(nlohmann::json::parse(test::read_text(folder + "/job.json"))["behaviour"] == "base");
  const std::vector<std::string> log = lines_of(folder + "/log.csv");
  REQUIRE(log.size() == 4);  // the old content is gone: header + 3 iterations
  CHECK(log[0] ==
        "iteration,sigma,reward_mean,reward_max,reward_min,failures,cost_mean,cost_max,cost_min,"
        "seed_bit_mean,seed_bit_max,seed_bit_min");
  for (int i = 0; i < 3; ++i) CHECK(log[i + 1].rfind(std::to_string(i) + ",", 0) == 0);

  CHECK(read_weight_set(folder + "/latest.json").weights == run.latest().weights);
  CHECK(read_weight_set(folder + "/best_mean.json").weights == run.best_mean().weights);
  CHECK(read_weight_set(folder + "/best_max.json").weights == run.best_max().weights);
  CHECK(nlohmann::json::parse(test::read_text(folder + "/state.json")) == run.state());
}

TEST_CASE("run directory: a folder that cannot be made is an error naming it", "[run_directory]") {
  test::TempDir dir("run-dir");
  std::ofstream(dir.path() + "/file") << "not a folder\n";
  const TrainingJob job = parse_job(nlohmann::json::parse(R"({"behaviour": "base"})"), "test", *test::plugins(), {});
  try {
    RunDirectory out(dir.path() + "/file/run", job);
    FAIL("no error");
  } catch (const std::exception& e) {
    CHECK_THAT(e.what(), Catch::Contains("file/run"));
  }
}

namespace {

/// Runs `job` whole into <dir>/whole and, stopped after two iterations and resumed from its
/// state.json, into <dir>/parts; returns the folder of the parts.
std::string run_whole_and_in_parts(const TrainingJob& job, const std::string& dir) {
  test::FakeExecutor executor;
  TrainingRun whole("run", job);
  RunDirectory whole_dir(dir + "/whole", job);
  REQUIRE(run_training(whole, executor, whole_dir));

  const std::string folder = dir + "/parts";
  {
    TrainingRun first("run", job);
    RunDirectory out(folder, job);
    std::atomic<bool> stop{false};
    struct StopAfterTwo : TrainingObserver {
      RunDirectory& out;
      std::atomic<bool>& stop;
      StopAfterTwo(RunDirectory& o, std::atomic<bool>& s) : out(o), stop(s) {}
      void iteration_done(const TrainingRun& run, const IterationRecord& r) override {
        out.iteration_done(run, r);
        if (run.iteration() == 2) stop = true;
      }
    } observer(out, stop);
    REQUIRE_FALSE(run_training(first, executor, observer, &stop));
  }
  std::ofstream(folder + "/log.csv", std::ios::app) << "2,a row written after the state\n";
  TrainingRun rest = TrainingRun::resume("run", job, nlohmann::json::parse(test::read_text(folder + "/state.json")));
  RunDirectory out(folder, job, rest.iteration());
  REQUIRE(run_training(rest, executor, out));
  return folder;
}

}  // namespace

TEST_CASE("run directory: a resumed run keeps the log of the iterations its state holds and continues it",
          "[run_directory]") {
  test::TempDir dir("run-dir");
  const TrainingJob job = parse_job(nlohmann::json::parse(R"({"behaviour": "base", "iterations": 4, "rollouts": 4})"),
                                    "test", *test::plugins(), {});
  const std::string folder = run_whole_and_in_parts(job, dir.path());
  CHECK(lines_of(folder + "/log.csv") == lines_of(dir.path() + "/whole/log.csv"));
  CHECK(test::read_text(folder + "/best_mean.json") == test::read_text(dir.path() + "/whole/best_mean.json"));
  CHECK_FALSE(std::filesystem::exists(folder + "/best_holdout.json"));  // a job without held-out seeds
}

TEST_CASE("run directory: held-out scores go to the log and best_holdout.json, the same after a resume",
          "[run_directory]") {
  test::TempDir dir("run-dir");
  const TrainingJob job = parse_job(nlohmann::json::parse(R"({"behaviour": "base", "iterations": 5, "rollouts": 4,
                                                              "holdout": {"seeds": [9001, 9002], "every": 2}})"),
                                    "test", *test::plugins(), {});
  const std::string folder = run_whole_and_in_parts(job, dir.path());
  const std::vector<std::string> log = lines_of(folder + "/log.csv");
  REQUIRE(log.size() == 6);
  CHECK_THAT(log[0], Catch::EndsWith(",holdout_mean,holdout_failures,holdout_successes"));
  CHECK_THAT(log[1], Catch::EndsWith(",,,"));  // iteration 0: not scored with every 2
  CHECK_THAT(log[2], !Catch::EndsWith(",,,") && Catch::EndsWith(",0,0"));  // scored: no failure, no goal
  CHECK_THAT(log[5], !Catch::EndsWith(",,,"));  // the last iteration is always scored
  CHECK(log == lines_of(dir.path() + "/whole/log.csv"));
  REQUIRE(std::filesystem::exists(folder + "/best_holdout.json"));
  CHECK(test::read_text(folder + "/best_holdout.json") == test::read_text(dir.path() + "/whole/best_holdout.json"));
  CHECK(test::read_text(folder + "/state.json") == test::read_text(dir.path() + "/whole/state.json"));
  const WeightSet held = read_weight_set(folder + "/best_holdout.json");
  CHECK((held.provenance.iteration == 1 || held.provenance.iteration == 3 || held.provenance.iteration == 4));
}
