#include <catch2/catch.hpp>
#include <filesystem>

#include "evaluation_test_support.h"
#include "process_support.h"

using namespace locomod;

TEST_CASE("locomod eval writes report.json, report.csv and report.html and prints a table") {
  test::TempDir dir("cmd-eval");
  test::write_weight_files(dir.path());
  nlohmann::json plan = test::twelve_rollout_plan();
  plan["cases"][0]["plot"] = {"height_gained_m"};
  const std::string file = test::write_json(dir.path() + "/plan.json", plan);
  const std::string out = dir.path() + "/out", log = dir.path() + "/eval.log";
  REQUIRE(test::run_locomod({"eval", file, "--out", out, "--workers", "2"}, log) == 0);
  const std::string printed = test::read_text(log);
  CHECK_THAT(printed, Catch::Contains("case obstacle (obstacle, 3 seeds)") && Catch::Contains("height_gained_m"));
  CHECK_THAT(printed, Catch::Contains("eval 12/12"));

  const nlohmann::json report = nlohmann::json::parse(test::read_text(out + "/report.json"));
  CHECK(report["rollouts"].size() == 12);
  CHECK(report["summary"].size() == 4);
  const std::string csv = test::read_text(out + "/report.csv");
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 13);
  CHECK_THAT(test::read_text(out + "/report.html"), Catch::Contains("id=\"report-data\""));

  const std::string json_log = dir.path() + "/json.log";
  REQUIRE(test::run_locomod({"eval", file, "--out", dir.path() + "/again", "--json"}, json_log) == 0);
  // The same plan again: the same report.
  CHECK(test::read_text(dir.path() + "/again/report.json") == test::read_text(out + "/report.json"));
  const std::string text = test::read_text(json_log);
  const nlohmann::json printed_json = nlohmann::json::parse(text.substr(text.rfind("{\"out\"")));
  CHECK(printed_json["summary"] == report["summary"]);
}

TEST_CASE("locomod eval refuses a bad plan, naming the file and the field") {
  test::TempDir dir("cmd-eval");
  test::write_weight_files(dir.path());
  nlohmann::json plan = test::twelve_rollout_plan();
  plan["cases"][1]["seconds"] = "long";
  const std::string file = test::write_json(dir.path() + "/plan.json", plan), log = dir.path() + "/eval.log";
  CHECK(test::run_locomod({"eval", file, "--out", dir.path() + "/out"}, log) == 1);
  CHECK_THAT(test::read_text(log), Catch::Contains("plan.json") && Catch::Contains("cases[1].seconds"));
  CHECK_FALSE(std::filesystem::exists(dir.path() + "/out"));
}
