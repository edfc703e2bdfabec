#include <catch2/catch.hpp>

#include "evaluation_test_support.h"
#include "process_support.h"

using namespace locomod;

namespace {

/// The JSON object locomod rollout --json printed last.
nlohmann::json printed_json(const std::string& log) {
  const std::string text = test::read_text(log);
  return nlohmann::json::parse(text.substr(text.rfind("\n{") + 1));
}

}  // namespace

TEST_CASE("locomod rollout --json prints every metric, the same for the same seed", "[cmd_rollout]") {
  test::TempDir dir("cmd-rollout");
  test::write_weight_files(dir.path());
  const std::vector<std::string> args = {"rollout", "--scene", "obstacle", "--controller", dir.path() + "/base.json",
                                         "--module", dir.path() + "/obstacle.json", "--seconds", "1.5",
                                         "--seed", "3", "--remove-module", "obstacle@1", "--json"};
  REQUIRE(test::run_locomod(args, dir.path() + "/a.log") == 0);
  REQUIRE(test::run_locomod(args, dir.path() + "/b.log") == 0);
  const nlohmann::json a = printed_json(dir.path() + "/a.log");
  CHECK(a["duration_s"].get<double>() == Approx(1.5).margin(0.02));
  CHECK(a.contains("distance_m"));
  CHECK(a.contains("tilt_abs_mean_deg"));
  CHECK(a == printed_json(dir.path() + "/b.log"));
}

TEST_CASE("locomod rollout names what is wrong with its input", "[cmd_rollout]") {
  test::TempDir dir("cmd-rollout");
  test::write_weight_files(dir.path());
  const std::string base = dir.path() + "/base.json", log = dir.path() + "/r.log";
  CHECK(test::run_locomod({"rollout", "--scene", "obstacle", "--controller", base, "--set", "plate_hight=0.05"}, log) != 0);
  CHECK_THAT(test::read_text(log), Catch::Contains("plate_hight") && Catch::Contains("plate_height"));
  CHECK(test::run_locomod({"rollout", "--scene", "no_such_scene", "--controller", base}, log) != 0);
  CHECK_THAT(test::read_text(log), Catch::Contains("no_such_scene"));
  CHECK(test::run_locomod({"rollout", "--scene", "obstacle", "--controller", base, "--remove-module", "posture@1"}, log) != 0);
  CHECK_THAT(test::read_text(log), Catch::Contains("posture"));
}
