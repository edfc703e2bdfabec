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

TEST_CASE("locomod rollout takes only finite durations and non-negative seeds, with readable bounds", "[cmd_rollout]") {
  test::TempDir dir("cmd-rollout");
  test::write_weight_files(dir.path());
  const std::string log = dir.path() + "/r.log";
  const auto refused = [&](std::vector<std::string> extra, const std::string& says) {
    std::vector<std::string> args = {"rollout", "--scene", "base", "--controller", dir.path() + "/base.json"};
    args.insert(args.end(), extra.begin(), extra.end());
    INFO(extra.back());
    CHECK(test::run_locomod(args, log) != 0);
    const std::string text = test::read_text(log);
    CHECK_THAT(text, Catch::Contains(says));
    CHECK(text.find("179769313486231") == std::string::npos);  // DBL_MAX written out in 309 digits
  };
  // Each ran before: `--seconds nan` as 0 steps, `--seed -1` as 18446744073709551615.
  refused({"--seconds", "nan"}, "(0, 3600]");
  refused({"--seconds", "inf"}, "(0, 3600]");
  refused({"--seconds", "-1"}, "(0, 3600]");
  refused({"--seconds", "1e9"}, "(0, 3600]");
  refused({"--seed", "-1"}, "not a seed");
  refused({"--seed", "1e3"}, "not a seed");
  refused({"--seed", "18446744073709551616"}, "not a seed");
  refused({"--remove-module", "obstacle@nan"}, "[0, 3600]");
  CHECK(test::run_locomod({"rollout", "--scene", "base", "--controller", dir.path() + "/base.json", "--seconds", "0.1",
                           "--seed", "18446744073709551615"},
                          log) == 0);
}

TEST_CASE("locomod rollout --robot runs another robot, and names a robot it cannot find", "[cmd_rollout]") {
  test::TempDir dir("cmd-rollout-robot");
  const std::string log = dir.path() + "/r.log", weights = std::string(LOCOMOD_TEST_SOURCE_DIR) + "/weights/";
  REQUIRE(test::run_locomod({"rollout", "--robot", "quad", "--scene", "base", "--controller", weights + "quad/base.json",
                             "--seconds", "1", "--json"},
                            log) == 0);
  CHECK(printed_json(log)["duration_s"].get<double>() == Approx(1.0).margin(0.02));
  // MORF's base fits the quadruped's legs (three joints of the same names): it runs, with a note.
  REQUIRE(test::run_locomod({"rollout", "--robot", "quad", "--scene", "base", "--controller", weights + "morf/base.json",
                             "--seconds", "1"},
                            log) == 0);
  CHECK_THAT(test::read_text(log), Catch::Contains("learned on robot 'morf'") && Catch::Contains("'quad'"));
  CHECK(test::run_locomod({"rollout", "--robot", "nope", "--scene", "base", "--controller", weights + "quad/base.json"}, log) != 0);
  CHECK_THAT(test::read_text(log), Catch::Contains("nope.json"));
  CHECK(test::run_locomod({"eval", std::string(LOCOMOD_TEST_SOURCE_DIR) + "/plans/robots/quad_base.json", "--robot",
                           "nope", "--out", dir.path() + "/eval"},
                          log) != 0);
  CHECK_THAT(test::read_text(log), Catch::Contains("nope.json"));
}
