#include <catch2/catch.hpp>

#include <filesystem>

#include "core/weight_set_io.h"
#include "evaluation_test_support.h"
#include "process_support.h"

using namespace locomod;

namespace {

const char* const kTinyJob = R"({"behaviour": "base", "iterations": 3, "rollouts": 2, "rollout_seconds": 0.5, "seed": 4})";

size_t line_count(const std::string& path) {
  const std::string text = test::read_text(path);
  return static_cast<size_t>(std::count(text.begin(), text.end(), '\n'));
}

}  // namespace

TEST_CASE("locomod train --runs 2 writes both runs, a summary and progress lines", "[cmd_train]") {
  test::TempDir dir("cmd-train");
  const std::string job = test::write_json(dir.path() + "/job.json", nlohmann::json::parse(kTinyJob));
  const std::string out = dir.path() + "/out", log = dir.path() + "/train.log";
  REQUIRE(test::run_locomod({"train", job, "--runs", "2", "--out", out}, log) == 0);
  const std::string printed = test::read_text(log);
  CHECK_THAT(printed, Catch::Contains("iteration   3/3") && Catch::Contains("summary: " + out + "/summary.csv"));
  for (const char* run : {"/run_1", "/run_2"}) {
    CHECK(line_count(out + run + "/log.csv") == 4);  // header + 3 iterations
    CHECK(std::filesystem::exists(out + run + "/best_mean.json"));
  }
  CHECK(line_count(out + "/summary.csv") == 4);
  const nlohmann::json summary = nlohmann::json::parse(test::read_text(out + "/summary.json"));
  CHECK(summary["runs"][0]["seed"] == 4);  // run 1 keeps the job's seed, run 2 gets a derived one
  CHECK(summary["runs"][1]["seed"] != 4);
  CHECK(read_weight_set(out + "/run_1/latest.json").weights != read_weight_set(out + "/run_2/latest.json").weights);
}

TEST_CASE("locomod train gives the same weights on one worker and on two", "[cmd_train]") {
  test::TempDir dir("cmd-train");
  const std::string job = test::write_json(dir.path() + "/job.json", nlohmann::json::parse(kTinyJob));
  REQUIRE(test::run_locomod({"train", job, "--workers", "1", "--out", dir.path() + "/one", "--quiet"},
                            dir.path() + "/one.log") == 0);
  REQUIRE(test::run_locomod({"train", job, "--workers", "2", "--out", dir.path() + "/two", "--quiet"},
                            dir.path() + "/two.log") == 0);
  CHECK(test::read_text(dir.path() + "/one/latest.json") == test::read_text(dir.path() + "/two/latest.json"));
  CHECK(test::read_text(dir.path() + "/one/log.csv") == test::read_text(dir.path() + "/two/log.csv"));
}

TEST_CASE("locomod train names the set that stands for a shared_world job: its latest", "[cmd_train]") {
  test::TempDir dir("cmd-train");
  nlohmann::json shared = nlohmann::json::parse(kTinyJob);
  shared["shared_world"] = true;
  const std::string job = test::write_json(dir.path() + "/job.json", shared);
  REQUIRE(test::run_locomod({"train", job, "--out", dir.path() + "/out", "--quiet"}, dir.path() + "/train.log") == 0);
  CHECK_THAT(test::read_text(dir.path() + "/train.log"),
             Catch::Contains("the set that stands for this job (a campaign's @step, job:<id>): " + dir.path() +
                             "/out/latest.json"));
}

TEST_CASE("locomod train refuses a bad job file, naming the file and every bad field", "[cmd_train]") {
  test::TempDir dir("cmd-train");
  const std::string job = test::write_json(dir.path() + "/job.json",
                                           nlohmann::json::parse(R"({"behaviour": "base", "iterations": "many", "sede": 1})"));
  const std::string out = dir.path() + "/out", log = dir.path() + "/train.log";
  CHECK(test::run_locomod({"train", job, "--out", out}, log) != 0);
  CHECK_THAT(test::read_text(log), Catch::Contains("job.json") && Catch::Contains("iterations") && Catch::Contains("sede"));
  CHECK_FALSE(std::filesystem::exists(out));
}

TEST_CASE("locomod train refuses jobs that crashed it or could only fail, before any rollout", "[cmd_train]") {
  test::TempDir dir("cmd-train");
  const std::string out = dir.path() + "/out", log = dir.path() + "/train.log";
  const auto refused = [&](const std::string& text, const std::string& says) {
    const std::string job = dir.path() + "/job.json";
    std::ofstream(job) << text;
    CHECK(test::run_locomod({"train", job, "--out", out}, log) == 1);  // 139 (SIGSEGV) for the deep one
    CHECK_THAT(test::read_text(log), Catch::Contains("job.json") && Catch::Contains(says));
    CHECK_FALSE(std::filesystem::exists(out));
  };
  refused(R"({"behaviour": "base", "params": )" + std::string(100000, '[') + std::string(100000, ']') + "}",
          "nested deeper than 64");
  // It stopped after iteration 0: every rollout failed on NaN weights.
  refused(R"({"behaviour": "base", "params": {"w_slip": 1e308, "w_distance": 1e308}})", "[-1e6, 1e6]");
  refused(R"({"behaviour": "obstacle", "modules": ["weights/morf/posture.json", "weights/morf/posture.json"]})",
          "a second 'posture' module");
}
