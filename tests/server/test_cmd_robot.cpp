#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "core/home.h"
#include "evaluation_test_support.h"
#include "process_support.h"

using namespace locomod;

TEST_CASE("locomod robot check describes each shipped robot and shows that it stands", "[cmd_robot]") {
  test::TempDir dir("cmd-robot");
  const std::string log = dir.path() + "/check.log";
  for (const std::string robot : {"morf", "quad", "hexa"}) {
    INFO(robot);
    REQUIRE(test::run_locomod({"robot", "check", robot}, log) == 0);
    const std::string out = test::read_text(log);
    CHECK_THAT(out, Catch::Contains("robot " + robot) && Catch::Contains("it stands") &&
                        Catch::Contains("standing height") && Catch::Contains("foot:") && Catch::Contains("phase"));
  }
  REQUIRE(test::run_locomod({"robot", "check", "quad"}, log) == 0);
  CHECK_THAT(test::read_text(log), Catch::Contains("4 legs of 3 joints") && Catch::Contains("gait trot") &&
                                       Catch::Contains("unnamed sphere, the lowest"));
}

TEST_CASE("locomod robot check lists every problem of a broken robot file, one line each", "[cmd_robot]") {
  test::TempDir dir("cmd-robot-broken");
  const std::string home = locomod_home() + "/robots/";
  std::filesystem::copy_file(home + "morf.urdf", dir.path() + "/morf.urdf");
  std::string text = test::read_text(home + "morf.json");
  text.replace(text.find("\"side\": \"left\""), 14, "\"side\": \"up\"");
  text.replace(text.find("\"base_link\": \"body\","), 20, "\"base_link\": \"body\", \"colour\": 1,");
  const std::string file = dir.path() + "/broken.json";
  std::ofstream(file) << text;
  const std::string log = dir.path() + "/check.log";
  CHECK(test::run_locomod({"robot", "check", file}, log) != 0);
  const std::string out = test::read_text(log);
  CHECK_THAT(out, Catch::Contains("broken.json: field 'colour': unknown key\n") &&
                      Catch::Contains("broken.json: field 'legs[0].side': expected \"left\" or \"right\", got \"up\"\n") &&
                      Catch::Contains("2 problem(s)"));
  CHECK(test::run_locomod({"robot", "check", dir.path() + "/absent.json"}, log) != 0);
  CHECK_THAT(test::read_text(log), Catch::Contains("absent.json"));
}

TEST_CASE("locomod robot check and rollout --robot refuse the same out-of-bounds robot, and a NaN duration", "[cmd_robot]") {
  // A mass of 1e300 was refused by `robot check` (its stand test failed) but ran in `rollout`;
  // a rate of 6e8 Hz was accepted by both; "--seconds nan" ran "nan s in the stance".
  test::TempDir dir("cmd-robot-bounds");
  const std::string home = locomod_home() + "/robots/";
  std::string urdf = test::read_text(home + "morf.urdf");
  urdf.replace(urdf.find("<mass value=\"2.4\"/>"), 19, "<mass value=\"1e300\"/>");
  std::ofstream(dir.path() + "/heavy.urdf") << urdf;
  std::string json = test::read_text(home + "morf.json");
  json.replace(json.find("\"morf.urdf\""), 11, "\"heavy.urdf\"");
  const std::string heavy = dir.path() + "/heavy.json";
  std::ofstream(heavy) << json;
  std::filesystem::copy_file(home + "morf.urdf", dir.path() + "/morf.urdf");
  json = test::read_text(home + "morf.json");
  json.replace(json.find("\"rate_hz\": 240"), 14, "\"rate_hz\": 600000000");
  const std::string fast = dir.path() + "/fast.json";
  std::ofstream(fast) << json;
  const std::string log = dir.path() + "/out.log";
  const std::string base = locomod_home() + "/weights/morf/base.json";
  for (const std::string& file : {heavy, fast}) {
    INFO(file);
    const std::string says = file == heavy ? "heavy.urdf: link 'body' inertial mass" : "field 'physics.rate_hz'";
    CHECK(test::run_locomod({"robot", "check", file}, log) != 0);
    CHECK_THAT(test::read_text(log), Catch::Contains(says));
    CHECK(test::run_locomod({"rollout", "--robot", file, "--scene", "base", "--controller", base, "--seconds", "0.1"}, log) != 0);
    CHECK_THAT(test::read_text(log), Catch::Contains(says));
  }
  CHECK(test::run_locomod({"robot", "check", "morf", "--seconds", "nan"}, log) != 0);
  CHECK_THAT(test::read_text(log), Catch::Contains("'nan' is not a number in [0.1, 60]"));
}
