#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "evaluation_test_support.h"
#include "process_support.h"

using namespace locomod;

TEST_CASE("locomod view writes one page with every frame of a recording from locomod rollout", "[cmd_view]") {
  test::TempDir dir("cmd-view");
  test::write_weight_files(dir.path());
  const std::string rec = dir.path() + "/run.json", log = dir.path() + "/v.log";
  REQUIRE(test::run_locomod({"rollout", "--scene", "obstacle", "--controller", dir.path() + "/base.json", "--module",
                             dir.path() + "/obstacle.json", "--seconds", "0.5", "--record", rec},
                            log) == 0);
  const nlohmann::json recording = nlohmann::json::parse(test::read_text(rec));
  REQUIRE(recording["frames"].size() == 30);
  CHECK(recording["modules"] == nlohmann::json({"base", "obstacle"}));

  REQUIRE(test::run_locomod({"view", rec}, log) == 0);
  const std::string html = test::read_text(dir.path() + "/run.html");
  CHECK_THAT(html, Catch::Contains("id=\"replay-data\""));
  CHECK_THAT(html, Catch::Contains(recording["frames"][29]["poses"][3].dump()));
  REQUIRE(test::run_locomod({"view", rec, "--out", dir.path() + "/elsewhere.html"}, log) == 0);
  CHECK(std::filesystem::is_regular_file(dir.path() + "/elsewhere.html"));
}

TEST_CASE("locomod view refuses a broken recording, naming the file", "[cmd_view]") {
  test::TempDir dir("cmd-view");
  const std::string rec = dir.path() + "/broken.json", log = dir.path() + "/v.log";
  std::ofstream(rec) << R"({"format": "locomod.recording", "version": 2, "frames": [)";
  CHECK(test::run_locomod({"view", rec}, log) == 1);
  CHECK_THAT(test::read_text(log), Catch::Contains("broken.json"));
  std::ofstream(rec) << R"({"format": "locomod.recording", "version": 2, "scene": {"ground": true, "bodies": []},
                           "links": [], "joints": [], "modules": ["base"], "frames": []})";
  CHECK(test::run_locomod({"view", rec}, log) == 1);
  CHECK_THAT(test::read_text(log), Catch::Contains("broken.json") && Catch::Contains("links"));
  CHECK_FALSE(std::filesystem::exists(dir.path() + "/broken.html"));
}
