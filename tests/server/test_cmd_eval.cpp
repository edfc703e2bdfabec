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
  // Which files it ran, as resolved from the plan's folder.
  CHECK_THAT(printed, Catch::Contains(dir.path() + "/base.json + " + dir.path() + "/obstacle.json"));
  CHECK_THAT(printed, !Catch::Contains("runs with"));  // default parameters: nothing more to say

  const nlohmann::json report = nlohmann::json::parse(test::read_text(out + "/report.json"));
  CHECK(report["rollouts"].size() == 12);
  // The report names the files as the plan writes them, not where this machine found them.
  CHECK(report["controllers"][0]["path"] == "base.json");
  CHECK(report["controllers"][0]["modules"][0] == "obstacle.json");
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

TEST_CASE("locomod eval says with which parameters a module learned with others runs") {
  test::TempDir dir("cmd-eval");
  test::write_weight_files(dir.path());
  WeightSet obstacle = test::module_weights("obstacle");
  obstacle.params = {{"lpf_a3", 0.9}, {"w_slip", 0.25}};
  write_weight_set(dir.path() + "/obstacle.json", obstacle);
  nlohmann::json plan = test::twelve_rollout_plan();
  plan["cases"] = nlohmann::json::array({plan["cases"][0]});
  plan["cases"][0]["seeds"] = nlohmann::json::array({101});
  const std::string file = test::write_json(dir.path() + "/plan.json", plan);
  const std::string log = dir.path() + "/eval.log";
  REQUIRE(test::run_locomod({"eval", file, "--out", dir.path() + "/out"}, log) == 0);
  CHECK_THAT(test::read_text(log), Catch::Contains("obstacle runs with lpf_a3=0.9 w_slip=0.25"));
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

TEST_CASE("locomod eval writes the recordings a plan asks for and plots them in report.html") {
  test::TempDir dir("cmd-eval");
  test::write_weight_files(dir.path());
  nlohmann::json plan = test::twelve_rollout_plan();
  plan["baseline"] = {{"controller", "base.json"}, {"label", "base alone"}};
  plan["cases"][0]["set"]["plate_height"] = 0.05;
  plan["cases"][0]["record"] = {103};
  const std::string file = test::write_json(dir.path() + "/plan.json", plan);
  const std::string out = dir.path() + "/out", log = dir.path() + "/eval.log";
  REQUIRE(test::run_locomod({"eval", file, "--out", out, "--workers", "2"}, log) == 0);
  CHECK_THAT(test::read_text(log), Catch::Contains("recordings: 2 in"));
  const nlohmann::json report = nlohmann::json::parse(test::read_text(out + "/report.json"));
  REQUIRE(report["recordings"].size() == 2);
  const std::string stem = out + "/recordings/obstacle-plate_height_0.05-";
  const nlohmann::json with = nlohmann::json::parse(test::read_text(stem + "controller-103.json"));
  CHECK(with["modules"] == nlohmann::json({"base", "obstacle"}));
  CHECK(with["frames"].size() == 60);
  CHECK(nlohmann::json::parse(test::read_text(stem + "base_alone-103.json"))["modules"] == nlohmann::json({"base"}));
  CHECK_THAT(test::read_text(stem + "controller-103.html"), Catch::Contains("id=\"replay-data\""));
  CHECK(report.dump().find("\"trace\"") == std::string::npos);  // plot data only in the page

  // report.html holds the plot data of both rollouts and links their replay pages.
  const std::string html = test::read_text(out + "/report.html");
  const std::string data_open = "<script type=\"application/json\" id=\"report-data\">";
  const size_t from = html.find(data_open) + data_open.size();
  const nlohmann::json page = nlohmann::json::parse(html.substr(from, html.find("</script>", from) - from));
  REQUIRE(page["recordings"].size() == 2);
  const nlohmann::json& trace = page["recordings"][0]["trace"];
  CHECK(trace["label"] == "controller");
  CHECK(trace["t"].size() == 20);
  CHECK(trace["targets"][0][5].get<double>() == Approx(with["frames"][15]["targets"][0].get<double>()).margin(1e-4));
  CHECK(trace["modules"] == nlohmann::json({"obstacle"}));
  CHECK(page["recordings"][1]["trace"]["modules"].empty());
  CHECK_THAT(html, Catch::Contains("recordings/obstacle-plate_height_0.05-controller-103.html"));
}

TEST_CASE("locomod eval refuses a plan over its --max-eval-rollouts before running anything") {
  test::TempDir dir("cmd-eval");
  test::write_weight_files(dir.path());
  const std::string file = test::write_json(dir.path() + "/plan.json", test::twelve_rollout_plan());
  const std::string log = dir.path() + "/eval.log";
  CHECK(test::run_locomod({"eval", file, "--out", dir.path() + "/out", "--max-eval-rollouts", "11"}, log) == 1);
  CHECK_THAT(test::read_text(log), Catch::Contains("plan.json: field 'cases': 12 rollouts in all, at most 11 "
                                                   "(--max-eval-rollouts)"));
  CHECK_FALSE(std::filesystem::exists(dir.path() + "/out"));
}
