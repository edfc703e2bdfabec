#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>

#include "evaluation_test_support.h"
#include "process_support.h"

using namespace locomod;

TEST_CASE("a job named by a relative path is found on the data search path, or the folders searched are named",
          "[data_path]") {
  test::TempDir dir("data-path");
  std::filesystem::create_directories(dir.path() + "/lab/jobs");
  test::write_json(dir.path() + "/lab/jobs/tiny.json",
                   nlohmann::json::parse(R"({"behaviour": "base", "iterations": 1, "rollouts": 2,
                                             "rollout_seconds": 0.5})"));
  setenv("LOCOMOD_PATH", (dir.path() + "/lab").c_str(), 1);
  const int found = test::run_locomod({"train", "jobs/tiny.json", "--out", dir.path() + "/out", "--quiet"},
                                      dir.path() + "/found.log");
  const int missing = test::run_locomod({"train", "jobs/none.json"}, dir.path() + "/missing.log");
  unsetenv("LOCOMOD_PATH");
  CHECK(found == 0);
  CHECK(std::filesystem::exists(dir.path() + "/out/best_mean.json"));
  CHECK(missing != 0);
  CHECK_THAT(test::read_text(dir.path() + "/missing.log"),
             Catch::Contains("jobs/none.json: no such file here or under .") &&
                 Catch::Contains(dir.path() + "/lab") && Catch::Contains("`locomod home` lists them"));
}
