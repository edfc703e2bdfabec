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

TEST_CASE("locomod robot check stops on a mapping error, lists warnings, and --strict fails on them", "[cmd_robot]") {
  test::TempDir dir("cmd-robot-mapping");
  const std::string home = locomod_home() + "/robots/";
  std::filesystem::copy_file(home + "morf.urdf", dir.path() + "/morf.urdf");
  const auto edited = [&](const std::string& name, const std::string& from, const std::string& to) {
    std::string text = test::read_text(home + "morf.json");
    text.replace(text.find(from), from.size(), to);
    std::ofstream(dir.path() + "/" + name) << text;
    return dir.path() + "/" + name;
  };
  const std::string log = dir.path() + "/check.log";
  // A foot on another leg: an error, and no stand test.
  CHECK(test::run_locomod({"robot", "check", edited("foot.json", "\"tibia0\"", "\"tibia3\"")}, log) != 0);
  CHECK_THAT(test::read_text(log), Catch::Contains("foot.json: field 'legs[0].foot.link': link 'tibia3' is not at the end") &&
                                       Catch::Contains("1 mapping error(s)") && !Catch::Contains("stand test"));
  // A stance beyond the clamps: a warning; the robot stands, so only --strict fails.
  const std::string clamped = edited("clamped.json", "[0, 0.35, -0.04]", "[0, 0.45, -0.04]");
  CHECK(test::run_locomod({"robot", "check", clamped}, log) == 0);
  CHECK_THAT(test::read_text(log), Catch::Contains("warning: ") && Catch::Contains("field 'stance_weights[1]'") &&
                                       Catch::Contains("it stands"));
  CHECK(test::run_locomod({"robot", "check", clamped, "--strict"}, log) != 0);
  // Six joints stand clamped, and so the body hangs too low: seven warnings.
  CHECK_THAT(test::read_text(log), Catch::Contains("too low to step") && Catch::Contains("7 warning(s), listed above (--strict)"));
  CHECK(test::run_locomod({"robot", "check", "morf", "--strict"}, log) == 0);
  // A key without its unit, and a missing clamp, name the field.
  CHECK(test::run_locomod({"robot", "check", edited("zero.json", "{\"urdf\": \"CF0\", \"sign\": 1,",
                                                    "{\"urdf\": \"CF0\", \"sign\": 1, \"zero\": 0,")},
                          log) != 0);
  CHECK_THAT(test::read_text(log), Catch::Contains("field 'legs[0].joints[1].zero': unknown key (did you mean 'zero_deg'?)"));
  CHECK(test::run_locomod({"robot", "check", edited("noclamp.json", "{\"urdf\": \"BC0\", \"sign\": 1, \"clamp_deg\": [-110, 22]}",
                                                    "{\"urdf\": \"BC0\", \"sign\": 1}")},
                          log) != 0);
  CHECK_THAT(test::read_text(log), Catch::Contains("field 'legs[0].joints[0].clamp_deg': missing"));
}

TEST_CASE("locomod robot check --picture draws the stance with every leg labelled", "[cmd_robot]") {
  test::TempDir dir("cmd-robot-picture");
  const std::string svg = dir.path() + "/quad.svg", log = dir.path() + "/check.log";
  REQUIRE(test::run_locomod({"robot", "check", "quad", "--picture", svg}, log) == 0);
  const std::string picture = test::read_text(svg);
  CHECK_THAT(picture, Catch::StartsWith("<svg ") && Catch::EndsWith("</svg>\n") && Catch::Contains("from above") &&
                          Catch::Contains("from the side") && Catch::Contains("IMU") && Catch::Contains("optic"));
  for (const std::string label : {"0 front_left (left front, phase 0)", "1 front_right (right front, phase 0.5)",
                                  "2 hind_left (left hind, phase 0.5)", "3 hind_right (right hind, phase 0)"})
    CHECK_THAT(picture, Catch::Contains(label));
}

TEST_CASE("locomod robot init drafts a robot file, says why, and refuses to overwrite one", "[cmd_robot]") {
  test::TempDir dir("cmd-robot-init");
  const std::string home = locomod_home() + "/robots/";
  std::filesystem::copy_file(home + "quad.urdf", dir.path() + "/quad.urdf");
  const std::string log = dir.path() + "/init.log", file = dir.path() + "/quad.json";
  REQUIRE(test::run_locomod({"robot", "init", dir.path() + "/quad.urdf"}, log) == 0);
  const std::string out = test::read_text(log);
  CHECK_THAT(out, Catch::Contains("wrote " + file) && Catch::Contains("4 legs of 3 revolute joints") &&
                      Catch::Contains("gait trot") && Catch::Contains("confirm on the real robot:") &&
                      Catch::Contains("clamp_deg: the real servos' limits") && Catch::Contains("check: 0 warning(s)"));
  CHECK(test::run_locomod({"robot", "check", file, "--strict"}, log) == 0);
  CHECK(test::run_locomod({"robot", "init", dir.path() + "/quad.urdf"}, log) != 0);
  CHECK_THAT(test::read_text(log), Catch::Contains("quad.json: exists; give --force"));
}
