#include "sim/scene_loader.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <initializer_list>
#include <regex>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/home.h"
#include "core/json_fields.h"
#include "core/text_number.h"
#include "core/expression.h"

namespace locomod::sim {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

constexpr const char* kFormat = "locomod.scene";
constexpr int kVersion = 1;

bool is_identifier(const std::string& name) {
  static const std::regex pattern("[A-Za-z_][A-Za-z0-9_]*");
  return std::regex_match(name, pattern);
}

std::string indexed(const std::string& field, std::size_t i) {
  return field + "[" + std::to_string(i) + "]";
}

std::string member_field(const std::string& field, const std::string& key) {
  return field.empty() ? key : field + "." + key;
}

// Turns one parsed document into a Scene. Every accessor takes the field's path so that any
// error can say exactly where it is ("bodies[2].size[1]").
class SceneReader {
 public:
  SceneReader(std::string file, const SceneOverrides& overrides, const SceneRobot& robot)
      : file_(std::move(file)), overrides_(overrides), robot_(robot) {}

  Scene read(const json& root) {
    if (!root.is_object()) fail("", "expected a JSON object");
    check_format(root);
    check_keys(root, "", {"format", "version", "name", "description", "parameters", "ground",
                          "bodies", "waypoints", "fallback_waypoints", "start", "goal",
                          "com_noise_std"});
    Scene scene;
    scene.path = file_;
    scene.name = text(root, "name", "");
    if (root.contains("description")) text(root, "description", "");
    read_parameters(root);
    scene.parameters = parameters_;
    variables_ = parameters_;
    variables_.insert(robot_.begin(), robot_.end());
    read_ground(root, scene);
    if (root.contains("bodies")) read_bodies(array(root["bodies"], "bodies"), scene);
    if (root.contains("waypoints"))
      scene.waypoints = waypoints(root["waypoints"], "waypoints");
    if (root.contains("fallback_waypoints")) read_fallbacks(root["fallback_waypoints"], scene);
    if (root.contains("start")) read_start(root["start"], scene);
    if (root.contains("goal")) scene.goal = goal(root["goal"], "goal");
    scene.com_noise_std = number_or(root, "com_noise_std", "", 0.0);
    if (scene.com_noise_std < 0.0) fail("com_noise_std", "must not be negative");
    return scene;
  }

 private:
  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw std::runtime_error(file_ + ": " + (field.empty() ? "" : field + ": ") + what);
  }

  void check_format(const json& root) const {
    if (!root.contains("format") || root["format"] != kFormat)
      fail("format", std::string("expected \"") + kFormat + "\"");
    if (!root.contains("version") || !root["version"].is_number_integer())
      fail("version", "expected an integer");
    if (root["version"].get<int>() != kVersion)
      fail("version", "unsupported " + root["version"].dump() + " (this build reads " +
                          std::to_string(kVersion) + ")");
  }

  void check_keys(const json& object, const std::string& field,
                  std::initializer_list<const char*> allowed) const {
    for (const auto& item : object.items()) {
      bool known = false;
      for (const char* key : allowed) known = known || item.key() == key;
      if (!known) fail(member_field(field, item.key()), "unknown key");
    }
  }

  const json& object(const json& value, const std::string& field) const {
    if (!value.is_object()) fail(field, "expected an object");
    return value;
  }

  const json& array(const json& value, const std::string& field) const {
    if (!value.is_array()) fail(field, "expected an array");
    return value;
  }

  const json& member(const json& parent, const char* key, const std::string& field) const {
    if (!parent.contains(key)) fail(member_field(field, key), "missing");
    return parent[key];
  }

  std::string text(const json& parent, const char* key, const std::string& field) const {
    const json& value = member(parent, key, field);
    if (!value.is_string() || value.get<std::string>().empty())
      fail(member_field(field, key), "expected a non-empty string");
    return value.get<std::string>();
  }

  // A number is a JSON number or a string expression over the scene's parameters.
  double number(const json& value, const std::string& field) const {
    if (value.is_number()) return value.get<double>();
    if (!value.is_string()) fail(field, "expected a number or an expression string");
    try {
      return evaluate_expression(value.get<std::string>(), variables_);
    } catch (const ExpressionError& e) {
      const bool needs_robot = robot_.empty() && value.get<std::string>().find("robot_") != std::string::npos;
      fail(field, std::string(e.what()) + (needs_robot ? " (robot_ quantities exist only where a robot is given)" : ""));
    }
  }

  double number_or(const json& parent, const char* key, const std::string& field,
                   double fallback) const {
    return parent.contains(key) ? number(parent[key], member_field(field, key)) : fallback;
  }

  double positive(const json& parent, const char* key, const std::string& field) const {
    const double value = number(member(parent, key, field), member_field(field, key));
    if (!(value > 0.0)) fail(member_field(field, key), "must be positive");
    return value;
  }

  template <std::size_t N>
  std::array<double, N> numbers(const json& value, const std::string& field) const {
    if (!value.is_array() || value.size() != N)
      fail(field, "expected " + std::to_string(N) + " numbers");
    std::array<double, N> out{};
    for (std::size_t i = 0; i < N; ++i) out[i] = number(value[i], indexed(field, i));
    return out;
  }

  bool flag(const json& parent, const char* key, const std::string& field, bool fallback) const {
    if (!parent.contains(key)) return fallback;
    if (!parent[key].is_boolean()) fail(member_field(field, key), "expected true or false");
    return parent[key].get<bool>();
  }

  double friction(const json& parent, const std::string& field) const {
    const double value = number_or(parent, "friction", field, 1.0);
    if (value < 0.0) fail(member_field(field, "friction"), "must not be negative");
    return value;
  }

  std::vector<std::string> names(const json& parent, const char* key,
                                 const std::string& field) const {
    std::vector<std::string> out;
    if (!parent.contains(key)) return out;
    const std::string list_field = member_field(field, key);
    const json& list = array(parent[key], list_field);
    for (std::size_t i = 0; i < list.size(); ++i) {
      if (!list[i].is_string() || !is_identifier(list[i].get<std::string>()))
        fail(indexed(list_field, i), "expected a module name");
      out.push_back(list[i].get<std::string>());
    }
    return out;
  }

  void read_parameters(const json& root) {
    if (root.contains("parameters")) {
      const json& params = object(root["parameters"], "parameters");
      for (const auto& item : params.items()) {
        const std::string field = "parameters." + item.key();
        if (!is_identifier(item.key()) || item.key() == "pi" || item.key().rfind("robot_", 0) == 0)
          fail(field, "parameter names are identifiers other than pi, not starting with robot_");
        const json& spec = object(item.value(), field);
        check_keys(spec, field, {"default", "doc"});
        const json& value = member(spec, "default", field);
        if (!value.is_number()) fail(field + ".default", "expected a number");
        if (spec.contains("doc") && !spec["doc"].is_string())
          fail(field + ".doc", "expected a string");
        parameters_[item.key()] = value.get<double>();
      }
    }
    for (const auto& [name, value] : overrides_) {
      if (!parameters_.count(name)) fail("--set " + name, "unknown parameter" + known_list());
      if (!std::isfinite(value)) fail("--set " + name, "not a finite number");
      parameters_[name] = value;
    }
  }

  std::string known_list() const {
    if (parameters_.empty()) return " (this scene has none)";
    std::string list;
    for (const auto& item : parameters_) list += (list.empty() ? "" : ", ") + item.first;
    return " (known: " + list + ")";
  }

  void read_ground(const json& root, Scene& scene) const {
    if (!root.contains("ground")) return;
    const json& ground = root["ground"];
    if (ground.is_null()) {
      scene.ground = false;
      return;
    }
    object(ground, "ground");
    check_keys(ground, "ground", {"friction"});
    scene.ground_friction = friction(ground, "ground");
  }

  void read_bodies(const json& bodies, Scene& scene) const {
    std::map<std::string, std::size_t> seen;
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      const std::string field = indexed("bodies", i);
      const json& body = object(bodies[i], field);
      const std::string type = text(body, "type", field);
      const std::string name = text(body, "name", field);
      if (!seen.emplace(name, i).second)
        fail(field + ".name", "duplicate '" + name + "' (also bodies[" +
                                  std::to_string(seen[name]) + "])");
      if (type == "box") {
        check_keys(body, field, {"type", "name", "size", "position", "rpy", "friction", "obstacle"});
        SceneBox box;
        box.name = name;
        box.size = numbers<3>(member(body, "size", field), field + ".size");
        for (std::size_t k = 0; k < 3; ++k)
          if (!(box.size[k] > 0.0)) fail(indexed(field + ".size", k), "must be positive");
        place(body, field, box.position, box.rpy);
        box.friction = friction(body, field);
        box.obstacle = flag(body, "obstacle", field, true);
        scene.boxes.push_back(box);
      } else if (type == "cylinder") {
        check_keys(body, field,
                   {"type", "name", "radius", "length", "position", "rpy", "friction", "obstacle"});
        SceneCylinder cylinder;
        cylinder.name = name;
        cylinder.radius = positive(body, "radius", field);
        cylinder.length = positive(body, "length", field);
        place(body, field, cylinder.position, cylinder.rpy);
        cylinder.friction = friction(body, field);
        cylinder.obstacle = flag(body, "obstacle", field, true);
        scene.cylinders.push_back(cylinder);
      } else {
        fail(field + ".type", "unknown body type '" + type + "' (expected box or cylinder)");
      }
    }
  }

  void place(const json& body, const std::string& field, Vec3& position, Vec3& rpy) const {
    position = numbers<3>(member(body, "position", field), field + ".position");
    if (body.contains("rpy")) rpy = numbers<3>(body["rpy"], field + ".rpy");
  }

  std::vector<SceneWaypoint> waypoints(const json& list, const std::string& field) const {
    std::vector<SceneWaypoint> out;
    array(list, field);
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string item_field = indexed(field, i);
      const json& item = object(list[i], item_field);
      check_keys(item, item_field,
                 {"position", "spawn_time_s", "reach_radius_m", "gate", "lookahead_m", "activate",
                  "deactivate"});
      SceneWaypoint waypoint;
      waypoint.position = numbers<2>(member(item, "position", item_field), item_field + ".position");
      waypoint.spawn_time_s = number_or(item, "spawn_time_s", item_field, 0.0);
      if (waypoint.spawn_time_s < 0.0)
        fail(item_field + ".spawn_time_s", "must not be negative");
      waypoint.reach_radius_m = item.contains("reach_radius_m")
                                    ? positive(item, "reach_radius_m", item_field)
                                    : waypoint.reach_radius_m;
      waypoint.gate = flag(item, "gate", item_field, false);
      waypoint.lookahead_m =
          item.contains("lookahead_m") ? positive(item, "lookahead_m", item_field) : 0.0;
      waypoint.activate = names(item, "activate", item_field);
      waypoint.deactivate = names(item, "deactivate", item_field);
      out.push_back(waypoint);
    }
    return out;
  }

  void read_fallbacks(const json& fallbacks, Scene& scene) const {
    object(fallbacks, "fallback_waypoints");
    for (const auto& item : fallbacks.items()) {
      const std::string field = "fallback_waypoints." + item.key();
      if (!is_identifier(item.key())) fail(field, "expected a module name as key");
      scene.fallback_waypoints[item.key()] = waypoints(item.value(), field);
    }
  }

  void read_start(const json& start, Scene& scene) const {
    object(start, "start");
    check_keys(start, "start", {"position", "yaw_deg"});
    if (start.contains("position"))
      scene.start_position = numbers<3>(start["position"], "start.position");
    scene.start_yaw = number_or(start, "yaw_deg", "start", 0.0) * M_PI / 180.0;
  }

  SceneGoal goal(const json& value, const std::string& field) const {
    object(value, field);
    check_keys(value, field, {"min", "max"});
    SceneGoal out;
    out.defined = true;
    out.min = numbers<3>(member(value, "min", field), field + ".min");
    out.max = numbers<3>(member(value, "max", field), field + ".max");
    for (std::size_t k = 0; k < 3; ++k)
      if (!(out.max[k] > out.min[k]))
        fail(indexed(field + ".max", k), "must exceed " + indexed(field + ".min", k));
    return out;
  }

  std::string file_;
  const SceneOverrides& overrides_;
  const SceneRobot& robot_;
  std::map<std::string, double> parameters_;
  std::map<std::string, double> variables_;  // parameters_ and robot_, what expressions see
};

// The file's document over the scene it extends (a file named relative to it): each of its
// top-level keys replaces the base's. `chain` holds the files that extend this one.
json scene_document(const std::string& file, std::vector<std::string>& chain) {
  json doc = read_json_file(file);
  if (!doc.is_object() || !doc.contains("extends")) return doc;
  if (!doc["extends"].is_string()) throw std::runtime_error(file + ": extends: expected a scene file name");
  const std::string base = (fs::path(file).parent_path() / doc["extends"].get<std::string>()).lexically_normal().string();
  chain.push_back(fs::path(file).lexically_normal().string());
  if (std::find(chain.begin(), chain.end(), base) != chain.end())
    throw std::runtime_error(file + ": extends: " + base + " leads back to this scene");
  json merged;
  try {
    merged = scene_document(base, chain);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(file + ": extends: " + e.what());
  }
  if (!merged.is_object()) throw std::runtime_error(file + ": extends: " + base + ": expected a JSON object");
  for (const auto& [key, value] : doc.items())
    if (key != "extends") merged[key] = value;
  return merged;
}

}  // namespace

Scene load_scene(const std::string& name_or_path, const SceneOverrides& overrides, const SceneRobot& robot) {
  const std::string file = resolve_data_file(name_or_path, "environments");
  std::vector<std::string> chain;
  return SceneReader(file, overrides, robot).read(scene_document(file, chain));
}

std::pair<std::string, double> parse_scene_override(const std::string& assignment) {
  const std::size_t eq = assignment.find('=');
  const std::string name = assignment.substr(0, eq);
  if (eq == std::string::npos || !is_identifier(name))
    throw std::runtime_error("--set " + assignment + ": expected name=value");
  const std::string text = assignment.substr(eq + 1);
  const std::optional<double> value = text_number(text);
  if (!value) throw std::runtime_error("--set " + assignment + ": value is not a number");
  return {name, *value};
}

}  // namespace locomod::sim
