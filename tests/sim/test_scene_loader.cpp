#include "sim/scene_loader.h"
#include "sim_test_support.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

namespace fs = std::filesystem;
using locomod::sim::load_scene;
using locomod::sim::parse_scene_override;
using locomod::sim::Scene;
using nlohmann::json;
namespace test = locomod::sim::test;

namespace {

const std::string kEnvironments = std::string(LOCOMOD_DEFAULT_HOME) + "/environments";

fs::path scratch_dir() {
  const fs::path dir = fs::path(LOCOMOD_TEST_BINARY_DIR) / "scene_loader_tests";
  fs::create_directories(dir);
  return dir;
}

std::string write_file(const std::string& name, const std::string& text) {
  const fs::path path = scratch_dir() / name;
  std::ofstream(path) << text;
  return path.string();
}

json minimal_scene() {
  return json::parse(R"({
    "format": "locomod.scene", "version": 1, "name": "t",
    "parameters": {"h": {"default": 0.04, "doc": "height"}},
    "bodies": [{"type": "box", "name": "plate", "size": [1, 1, "h"], "position": [1, 0, "h / 2"]}],
    "goal": {"min": [0, -1, 0], "max": [2, 1, 1]}
  })");
}

// The message of the runtime_error that loading `scene` throws (file name: `name`).
std::string load_error(const std::string& name, const std::string& text,
                       const locomod::sim::SceneOverrides& overrides = {}) {
  const std::string path = write_file(name, text);
  try {
    load_scene(path, overrides, test::morf_vars());
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}

const locomod::sim::SceneBox& box_named(const Scene& scene, const std::string& name) {
  for (const auto& box : scene.boxes)
    if (box.name == name) return box;
  FAIL("no box " << name << " in " << scene.path);
  throw;
}

}  // namespace

TEST_CASE("every scene in environments/ loads with a goal and documented parameters") {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(kEnvironments)) {
    if (entry.path().extension() != ".json") continue;
    INFO(entry.path());
    const Scene scene = load_scene(entry.path().string(), {}, test::morf_vars());
    CHECK(scene.name == entry.path().stem().string());
    CHECK(scene.goal.defined);
    CHECK(scene.path == entry.path().string());
    ++count;
  }
  CHECK(count >= 12);
}

TEST_CASE("each behaviour's scene declares the parameter names the issue asks for") {
  const std::map<std::string, std::vector<std::string>> wanted{
      {"obstacle", {"plate_height"}},        {"posture", {"plate_height"}},
      {"direction", {"target_angle_deg"}},   {"high", {"bar_height"}},
      {"low", {"bar_clearance"}},            {"narrow", {"gap_width"}},
      {"pipe", {"pipe_diameter", "friction"}},
      {"wall", {"wall_spacing", "gap_length", "friction"}}};
  for (const auto& [name, params] : wanted) {
    const Scene scene = load_scene(name, {}, test::morf_vars());
    for (const auto& param : params) {
      INFO(name << ": " << param);
      CHECK(scene.parameters.count(param) == 1);
    }
  }
}

TEST_CASE("scenes measure from the robot they are loaded for") {
  json scene = minimal_scene();
  scene["bodies"] = {{{"type", "box"}, {"name", "plate"}, {"size", {0.1, 0.1, "robot_leg_length / 4"}},
                      {"position", {"robot_head_x + 0.3", 0, 0}}}};
  const std::string path = write_file("robot_vars.json", scene.dump());
  const locomod::sim::SceneRobot big = {{"robot_head_x", 0.4}, {"robot_leg_length", 0.8}};
  const Scene s = load_scene(path, {}, big);
  CHECK(s.boxes[0].position[0] == Approx(0.7));
  CHECK(s.boxes[0].size[2] == Approx(0.2));
  try {
    load_scene(path);
    FAIL("a robot quantity without a robot");
  } catch (const std::runtime_error& e) {
    CHECK_THAT(e.what(), Catch::Contains("robot_") && Catch::Contains("only where a robot is given"));
  }
  json reserved = minimal_scene();
  reserved["parameters"] = {{"robot_height", {{"default", 1}}}};
  CHECK_THAT(load_error("reserved.json", reserved.dump()), Catch::Contains("parameters.robot_height"));
}

TEST_CASE("a bare scene name loads from LOCOMOD_HOME/environments") {
  // The same file, however it is reached: run from the source tree, the folder the test is run
  // in may be where it is found first.
  CHECK(fs::equivalent(load_scene("obstacle", {}, test::morf_vars()).path, kEnvironments + "/obstacle.json"));
  CHECK(fs::equivalent(load_scene("obstacle.json", {}, test::morf_vars()).path, kEnvironments + "/obstacle.json"));

  const fs::path home = scratch_dir() / "home";
  fs::create_directories(home / "environments");
  std::ofstream(home / "environments" / "mine.json") << minimal_scene().dump();
  setenv("LOCOMOD_HOME", home.c_str(), 1);
  const Scene scene = load_scene("mine", {}, test::morf_vars());
  unsetenv("LOCOMOD_HOME");
  CHECK(scene.path == (home / "environments" / "mine.json").string());
  CHECK(scene.boxes.size() == 1);
}

TEST_CASE("the training scenes have the paper's geometry") {
  const Scene obstacle = load_scene("obstacle", {}, test::morf_vars());
  const auto& plate = box_named(obstacle, "plate");
  CHECK(plate.size[2] == Approx(0.04));
  CHECK(plate.position[0] - plate.size[0] / 2 == Approx(0.51));  // 0.3 m ahead of the head
  CHECK(plate.position[0] + plate.size[0] / 2 > 2.0);            // still on it after 14 s

  const Scene posture = load_scene("posture", {}, test::morf_vars());
  const auto& tilt = box_named(posture, "tilt_plate");
  CHECK(tilt.position[1] + tilt.size[1] / 2 == Approx(-0.15));
  CHECK(tilt.position[1] - tilt.size[1] / 2 == Approx(-0.6));
  CHECK(tilt.position[0] - tilt.size[0] / 2 < -0.3);  // already under the hind legs
  CHECK_FALSE(tilt.obstacle);

  const Scene direction = load_scene("direction", {}, test::morf_vars());
  REQUIRE(direction.waypoints.size() == 1);
  const auto& target = direction.waypoints[0];
  CHECK(target.position[0] == Approx(1.8 * std::cos(M_PI / 4)));
  CHECK(target.position[1] == Approx(-1.8 * std::sin(M_PI / 4)));  // 45 deg to the right
  CHECK(target.spawn_time_s == Approx(2.0));

  const Scene narrow = load_scene("narrow", {}, test::morf_vars());
  const auto& left = box_named(narrow, "left_block");
  const auto& right = box_named(narrow, "right_block");
  // 0.38 m: narrower than the learned base's stance (0.48 m) can pass, wider than the module's.
  CHECK((left.position[1] - left.size[1] / 2) - (right.position[1] + right.size[1] / 2) ==
        Approx(0.38));

  const Scene pipe = load_scene("pipe", {}, test::morf_vars());
  REQUIRE(pipe.cylinders.size() == 1);
  CHECK(pipe.cylinders[0].radius == Approx(0.35));
  CHECK(pipe.start_position[2] == Approx(0.8));  // 0.1 m above the pipe top

  const Scene wall = load_scene("wall", {}, test::morf_vars());
  CHECK_FALSE(wall.ground);
  const auto& lwall = box_named(wall, "left_wall");
  const auto& rwall = box_named(wall, "right_wall");
  CHECK((lwall.position[1] - lwall.size[1] / 2) - (rwall.position[1] + rwall.size[1] / 2) ==
        Approx(0.41));
  const auto& before = box_named(wall, "ground_before");
  const auto& after = box_named(wall, "ground_after");
  CHECK((after.position[0] - after.size[0] / 2) - (before.position[0] + before.size[0] / 2) ==
        Approx(1.2));
}

TEST_CASE("the courses have waypoints, a fallback path and module switches") {
  const Scene primitive = load_scene("primitive_course", {}, test::morf_vars());
  REQUIRE(primitive.fallback_waypoints.count("obstacle") == 1);
  const auto in_goal = [&](const std::array<double, 2>& p) {
    return p[0] >= primitive.goal.min[0] && p[0] <= primitive.goal.max[0] &&
           p[1] >= primitive.goal.min[1] && p[1] <= primitive.goal.max[1];
  };
  CHECK(in_goal(primitive.waypoints.back().position));
  CHECK(in_goal(primitive.fallback_waypoints.at("obstacle").back().position));

  const Scene advanced = load_scene("advanced_course", {}, test::morf_vars());
  std::set<std::string> activated, deactivated;
  for (const auto& waypoint : advanced.waypoints) {
    // A switch must not be missed by a robot that passes beside it (see docs/scenes.md).
    CHECK(waypoint.gate == (!waypoint.activate.empty() || !waypoint.deactivate.empty()));
    activated.insert(waypoint.activate.begin(), waypoint.activate.end());
    deactivated.insert(waypoint.deactivate.begin(), waypoint.deactivate.end());
  }
  // pipe_balance, the primitive module learned on the pipe, switches with the pipe module.
  const std::set<std::string> switched{"high", "low", "narrow", "pipe", "pipe_balance", "wall"};
  CHECK(activated == switched);
  CHECK(deactivated == switched);
}

TEST_CASE("overrides (--set) change the geometry") {
  const Scene obstacle = load_scene("obstacle", {{"plate_height", 0.07}}, test::morf_vars());
  CHECK(box_named(obstacle, "plate").size[2] == Approx(0.07));
  CHECK(box_named(obstacle, "plate").position[2] == Approx(0.035));
  CHECK(obstacle.parameters.at("plate_height") == 0.07);

  const Scene direction = load_scene("direction", {{"target_angle_deg", -90}}, test::morf_vars());
  CHECK(direction.waypoints[0].position[0] == Approx(0.0).margin(1e-12));
  CHECK(direction.waypoints[0].position[1] == Approx(1.8));  // -90 = to the left (+y)

  const Scene pipe = load_scene("pipe", {{"pipe_diameter", 0.6}, {"friction", 0.05}}, test::morf_vars());
  CHECK(pipe.cylinders[0].radius == Approx(0.3));
  CHECK(pipe.cylinders[0].friction == Approx(0.05));

  const Scene narrow = load_scene("narrow", {{"gap_width", 0.5}}, test::morf_vars());
  CHECK(box_named(narrow, "left_block").position[1] - 0.5 == Approx(0.25));
}

TEST_CASE("defaults of omitted fields") {
  const Scene scene = load_scene(write_file("defaults.json", minimal_scene().dump()), {}, test::morf_vars());
  CHECK(scene.ground);
  CHECK(scene.ground_friction == 1.0);
  CHECK(scene.boxes[0].friction == 1.0);
  CHECK(scene.boxes[0].obstacle);
  CHECK(scene.boxes[0].rpy == locomod::sim::Vec3{0, 0, 0});
  CHECK(scene.start_position == locomod::sim::Vec3{0, 0, 0});
  CHECK(scene.start_yaw == 0.0);
  CHECK(scene.com_noise_std == 0.0);
}

TEST_CASE("bad scene files fail naming the file and the field") {
  const auto broken = [](const std::function<void(json&)>& edit) {
    json scene = minimal_scene();
    edit(scene);
    return scene.dump();
  };
  const std::string dir = scratch_dir().string() + "/";

  CHECK_THAT(load_error("badjson.json", "{\"format\": "),
             Catch::StartsWith(dir + "badjson.json: not valid JSON"));
  CHECK_THAT(load_error("type.json", broken([](json& s) { s["bodies"][0]["type"] = "sphere"; })),
             Catch::Contains(dir + "type.json: bodies[0].type: unknown body type 'sphere'"));
  CHECK_THAT(load_error("size.json", broken([](json& s) { s["bodies"][0]["size"] = {1, 1}; })),
             Catch::Contains(dir + "size.json: bodies[0].size: expected 3 numbers"));
  CHECK_THAT(load_error("num.json", broken([](json& s) { s["bodies"][0]["size"][1] = true; })),
             Catch::Contains(dir + "num.json: bodies[0].size[1]: expected a number"));
  CHECK_THAT(load_error("expr.json", broken([](json& s) { s["bodies"][0]["size"][0] = "1 +"; })),
             Catch::Contains(dir + "expr.json: bodies[0].size[0]: bad expression '1 +'"));
  CHECK_THAT(load_error("param.json",
                        broken([](json& s) { s["bodies"][0]["position"][2] = "hh / 2"; })),
             Catch::Contains(dir + "param.json: bodies[0].position[2]: bad expression 'hh / 2': "
                                   "unknown name 'hh'"));
  CHECK_THAT(load_error("override.json", minimal_scene().dump(), {{"height", 1.0}}),
             Catch::Contains(dir + "override.json: --set height: unknown parameter (known: h)"));
  CHECK_THAT(load_error("key.json", broken([](json& s) { s["grund"] = {{"friction", 1}}; })),
             Catch::Contains(dir + "key.json: grund: unknown key"));
  CHECK_THAT(load_error("bodykey.json", broken([](json& s) { s["bodies"][0]["mass"] = 1; })),
             Catch::Contains(dir + "bodykey.json: bodies[0].mass: unknown key"));
  CHECK_THAT(load_error("version.json", broken([](json& s) { s["version"] = 2; })),
             Catch::Contains(dir + "version.json: version: unsupported 2"));
  CHECK_THAT(load_error("format.json", broken([](json& s) { s["format"] = "scene"; })),
             Catch::Contains(dir + "format.json: format: expected \"locomod.scene\""));
  CHECK_THAT(load_error("negative.json", broken([](json& s) { s["bodies"][0]["size"][2] = "-h"; })),
             Catch::Contains(dir + "negative.json: bodies[0].size[2]: must be positive"));
  CHECK_THAT(load_error("missing.json", broken([](json& s) { s["bodies"][0].erase("position"); })),
             Catch::Contains(dir + "missing.json: bodies[0].position: missing"));
  CHECK_THAT(load_error("goal.json", broken([](json& s) { s["goal"]["max"][2] = -1; })),
             Catch::Contains(dir + "goal.json: goal.max[2]: must exceed goal.min[2]"));
  CHECK_THAT(load_error("dup.json", broken([](json& s) { s["bodies"][1] = s["bodies"][0]; })),
             Catch::Contains(dir + "dup.json: bodies[1].name: duplicate 'plate'"));
  CHECK_THAT(load_error("wp.json", broken([](json& s) {
               s["waypoints"] = json::parse(R"([{"position": [1, 2], "activate": [3]}])");
             })),
             Catch::Contains(dir + "wp.json: waypoints[0].activate[0]: expected a module name"));
  CHECK_THAT(load_error("gate.json", broken([](json& s) {
               s["waypoints"] = json::parse(R"([{"position": [1, 2], "gate": 1}])");
             })),
             Catch::Contains(dir + "gate.json: waypoints[0].gate: expected true or false"));
  CHECK_THAT(load_error("look.json", broken([](json& s) {
               s["waypoints"] = json::parse(R"([{"position": [1, 2], "lookahead_m": -0.5}])");
             })),
             Catch::Contains(dir + "look.json: waypoints[0].lookahead_m: must be positive"));
  CHECK_THAT(load_error("pdef.json", broken([](json& s) { s["parameters"]["h"]["default"] = "1"; })),
             Catch::Contains(dir + "pdef.json: parameters.h.default: expected a number"));
  CHECK_THAT(load_error("root.json", "[1, 2]"),
             Catch::Contains(dir + "root.json: expected a JSON object"));

  try {
    load_scene(dir + "does_not_exist.json", {}, test::morf_vars());
    FAIL("no error for a missing file");
  } catch (const std::runtime_error& e) {
    CHECK_THAT(e.what(), Catch::StartsWith(dir + "does_not_exist.json: cannot open"));
  }
}

TEST_CASE("a scene that extends another replaces its top-level keys") {
  write_file("base_scene.json", minimal_scene().dump());
  const Scene derived = load_scene(write_file("derived_scene.json", R"({
    "extends": "base_scene.json", "name": "derived",
    "waypoints": [{"position": [1, "h"], "deactivate": ["direction"]}]})"), {{"h", 0.5}});
  CHECK(derived.name == "derived");
  CHECK(box_named(derived, "plate").size[2] == Approx(0.5));  // the base's bodies and parameters
  REQUIRE(derived.waypoints.size() == 1);
  CHECK(derived.waypoints[0].position[1] == Approx(0.5));
  CHECK(derived.waypoints[0].deactivate == std::vector<std::string>{"direction"});
  CHECK(derived.path == (scratch_dir() / "derived_scene.json").string());

  const std::string dir = scratch_dir().string() + "/";
  write_file("loop_b.json", R"({"extends": "loop_a.json"})");
  CHECK_THAT(load_error("loop_a.json", R"({"extends": "loop_b.json"})"),
             Catch::StartsWith(dir + "loop_a.json: extends: ") &&
                 Catch::Contains(dir + "loop_b.json: extends: " + dir + "loop_a.json leads back to this scene"));
  CHECK_THAT(load_error("orphan.json", R"({"extends": "missing_base.json"})"),
             Catch::StartsWith(dir + "orphan.json: extends: ") && Catch::Contains("missing_base.json"));
  CHECK_THAT(load_error("extends_number.json", R"({"extends": 3})"),
             Catch::Contains(dir + "extends_number.json: extends: expected a scene file name"));
  CHECK_THAT(load_error("derived_bad.json", R"({"extends": "base_scene.json", "grund": 1})"),
             Catch::Contains(dir + "derived_bad.json: grund: unknown key"));
}

TEST_CASE("override arguments parse as name=number") {
  CHECK(parse_scene_override("plate_height=0.07") == std::make_pair(std::string("plate_height"), 0.07));
  CHECK(parse_scene_override("target_angle_deg=-90") ==
        std::make_pair(std::string("target_angle_deg"), -90.0));
  for (const char* bad : {"plate_height", "=1", "plate_height=", "plate_height=abc",
                          "plate_height=1x", "9x=1", "a=nan"}) {
    INFO(bad);
    CHECK_THROWS_WITH(parse_scene_override(bad), Catch::StartsWith(std::string("--set ") + bad));
  }
}
