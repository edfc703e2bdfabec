#include "server/deploy/deploy_config.h"

#include <algorithm>
#include <cctype>

#include "core/json_fields.h"

namespace locomod::deploy {
namespace {

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : ", ") + w;
  return out;
}

void read_topics(const JsonFields& f, DeployConfig& d) {
  const JsonFields topics = f.object("topics");
  const std::vector<std::string>& roles = deploy_topic_roles();
  for (const auto& [role, name] : f.at("topics").items()) {
    if (std::find(roles.begin(), roles.end(), role) == roles.end())
      topics.fail(role, "unknown topic role (known: " + joined(roles) + ")");
    const std::string topic = topics.string(role);
    const bool legal = !topic.empty() && std::all_of(topic.begin(), topic.end(), [](char c) {
      return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '/' || c == '~';
    });
    if (!legal) topics.fail(role, "a topic name is letters, digits, '_', '/' and '~', got \"" + printable(topic, 40) + "\"");
    d.topics[role] = topic;
  }
}

JoystickConfig read_joystick(const JsonFields& joy) {
  joy.check_keys({"heading_axis", "heading_range_deg", "deadzone", "buttons"});
  JoystickConfig j;
  if (joy.has("heading_axis")) j.heading_axis = joy.integer("heading_axis");
  if (j.heading_axis < 0) joy.fail("heading_axis", "must not be negative");
  if (joy.has("heading_range_deg")) {
    const double deg = joy.number("heading_range_deg");
    if (!(deg > 0 && deg <= 180)) joy.fail("heading_range_deg", "must be in (0, 180]");
    j.heading_range = deg * M_PI / 180;
  }
  if (joy.has("deadzone")) j.deadzone = joy.number("deadzone");
  if (!(j.deadzone >= 0 && j.deadzone < 1)) joy.fail("deadzone", "must be in [0, 1)");
  if (joy.has("buttons")) {
    const nlohmann::json& buttons = joy.at("buttons");
    if (!buttons.is_array()) joy.fail("buttons", "expected an array of commands, one per button (\"\" for none)");
    for (size_t i = 0; i < buttons.size(); ++i) {
      if (!buttons[i].is_string()) joy.fail("buttons[" + std::to_string(i) + "]", "expected a command string");
      j.buttons.push_back(buttons[i].get<std::string>());
    }
  }
  return j;
}

}  // namespace

const std::vector<std::string>& deploy_topic_roles() {
  static const std::vector<std::string> roles = {"imu",    "odometry", "range",         "joy",         "heading",
                                                 "command", "status",  "joint_targets", "joint_states"};
  return roles;
}

DeployConfig read_deploy_config(const sim::RobotConfig& robot) {
  DeployConfig d;
  d.path = robot.path;
  if (robot.deploy.is_null()) return d;
  const JsonFields f(robot.deploy, robot.path, "deploy");
  f.check_keys({"topics", "joystick", "output", "attitude"});
  if (f.has("output")) d.output = f.string("output");
  if (f.has("attitude")) d.attitude = f.string("attitude");
  if (f.has("topics")) read_topics(f, d);
  if (f.has("joystick")) d.joystick = read_joystick(f.object("joystick"));
  return d;
}

}  // namespace locomod::deploy
