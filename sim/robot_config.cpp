#include "sim/robot_config.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <stdexcept>

#include "core/json_fields.h"

namespace locomod::sim {
namespace {

constexpr double kDeg = M_PI / 180.0;

// Bounds no legged robot reaches, checked here so that every command refuses the same files
// before a world is built: a rate of 6e8 Hz or a gain of 1e300 would otherwise run, for hours
// or into NaN.
constexpr double kMaxAngleDeg = 360;
constexpr double kMaxOffsetM = 100;
constexpr double kMaxPhysicsHz = 20000;
constexpr double kMaxControllerHz = 1000;
constexpr double kMaxSubsteps = 100;
// A robot of 16 legs with every option is about 10 kB: anything much larger is not a robot file,
// and is refused before it is parsed.
constexpr size_t kMaxRobotFileBytes = size_t(256) << 10;

std::string g(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", x);
  return text;
}

double within(const JsonFields& f, const std::string& field, double lo, double hi) {
  const double v = f.number(field);
  if (!(v >= lo && v <= hi)) f.fail(field, g(v) + " is outside [" + g(lo) + ", " + g(hi) + "]");
  return v;
}

std::array<double, 2> clamp_range(const JsonFields& f, const std::string& field) {
  const std::vector<double> v = f.numbers(field, 2);
  for (double x : v)
    if (std::abs(x) > kMaxAngleDeg) f.fail(field, g(x) + " deg is beyond +-" + g(kMaxAngleDeg));
  if (v[0] >= v[1]) f.fail(field, "lower bound must be below upper bound");
  return {v[0] * kDeg, v[1] * kDeg};
}

/// A number in (0, max].
double positive(const JsonFields& f, const std::string& field, double max) {
  const double v = f.number(field);
  if (v <= 0) f.fail(field, "must be positive");
  if (v > max) f.fail(field, g(v) + " is above " + g(max));
  return v;
}

std::optional<double> optional_positive(const JsonFields& f, const std::string& field) {
  if (!f.has(field)) return std::nullopt;
  return positive(f, field, kMaxOffsetM);
}

SensorMount mount(const JsonFields& f) {
  SensorMount m;
  m.link = f.string("link");
  const std::vector<double> xyz = f.numbers("xyz", 3);
  for (double x : xyz)
    if (std::abs(x) > kMaxOffsetM) f.fail("xyz", g(x) + " m is beyond +-" + g(kMaxOffsetM));
  m.xyz = {xyz[0], xyz[1], xyz[2]};
  return m;
}

JointConfig joint(const JsonFields& f) {
  f.check_keys({"urdf", "sign", "zero_deg", "clamp_deg"});
  JointConfig j;
  j.urdf = f.string("urdf");
  j.sign = f.number("sign");
  if (j.sign != 1.0 && j.sign != -1.0) f.fail("sign", "must be 1 or -1");
  j.zero = f.has("zero_deg") ? within(f, "zero_deg", -kMaxAngleDeg, kMaxAngleDeg) * kDeg : 0.0;
  j.clamp = clamp_range(f, "clamp_deg");
  return j;
}

LocomodLegPosition position_tag(const JsonFields& f) {
  const std::string p = f.string("position");
  if (p == "front") return LOCOMOD_LEG_FRONT;
  if (p == "middle") return LOCOMOD_LEG_MIDDLE;
  if (p == "hind") return LOCOMOD_LEG_HIND;
  f.fail("position", "expected \"front\", \"middle\" or \"hind\", got \"" + printable(p, 40) + "\"");
}

int side_tag(const JsonFields& f) {
  const std::string s = f.string("side");
  if (s == "left") return 1;
  if (s == "right") return -1;
  f.fail("side", "expected \"left\" or \"right\", got \"" + printable(s, 40) + "\"");
}

// Reads one part of the file; a problem is kept and the next part read, so that one check
// lists every problem of a broken file.
void part(std::vector<std::string>& problems, const std::function<void()>& read) {
  try {
    read();
  } catch (const std::exception& e) {
    problems.push_back(e.what());
  }
}

void read_leg(const JsonFields& f, size_t groups, std::vector<std::string>& problems, LegConfig& l) {
  part(problems, [&] {
    f.check_keys({"name", "side", "position", "joints", "foot"});
    l.name = f.string("name");
  });
  part(problems, [&] { l.side = side_tag(f); });
  part(problems, [&] { l.position = position_tag(f); });
  part(problems, [&] {
    const nlohmann::json& joints = f.at("joints");
    if (!joints.is_array() || joints.size() != groups)
      f.fail("joints", "expected " + std::to_string(groups) + " joints, one per entry of joint_groups, got " +
                           (joints.is_array() ? std::to_string(joints.size()) : std::string(joints.type_name())));
    l.joints.resize(groups);
    for (size_t g = 0; g < groups; ++g) part(problems, [&] { l.joints[g] = joint(f.element("joints", g)); });
  });
  part(problems, [&] {
    const JsonFields foot = f.object("foot");
    foot.check_keys({"link", "collision"});
    l.foot.link = foot.string("link");
    if (foot.has("collision")) l.foot.collision = foot.string("collision");
  });
}

void read_deploy(const JsonFields& f, DeployConfig& d) {
  f.check_keys({"topics", "joystick", "output", "attitude"});
  if (f.has("output")) d.output = f.string("output");
  if (f.has("attitude")) d.attitude = f.string("attitude");
  if (f.has("topics")) {
    const JsonFields topics = f.object("topics");
    for (const auto& [role, name] : f.at("topics").items()) {
      const auto& roles = deploy_topic_roles();
      if (std::find(roles.begin(), roles.end(), role) == roles.end()) {
        std::string known;
        for (const std::string& r : roles) known += (known.empty() ? "" : ", ") + r;
        topics.fail(role, "unknown topic role (known: " + known + ")");
      }
      const std::string topic = topics.string(role);
      const bool legal = !topic.empty() && std::all_of(topic.begin(), topic.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '/' || c == '~';
      });
      if (!legal) topics.fail(role, "a topic name is letters, digits, '_', '/' and '~', got \"" + printable(topic, 40) + "\"");
      d.topics[role] = topic;
    }
  }
  if (f.has("joystick")) {
    const JsonFields joy = f.object("joystick");
    joy.check_keys({"heading_axis", "heading_range_deg", "deadzone", "buttons"});
    JoystickConfig j;
    if (joy.has("heading_axis")) j.heading_axis = joy.integer("heading_axis");
    if (j.heading_axis < 0) joy.fail("heading_axis", "must not be negative");
    if (joy.has("heading_range_deg")) j.heading_range = positive(joy, "heading_range_deg", 180) * kDeg;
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
    d.joystick = j;
  }
}

}  // namespace

const std::vector<std::string>& deploy_topic_roles() {
  static const std::vector<std::string> roles = {"imu",    "odometry", "range",         "joy",         "heading",
                                                 "command", "status",  "joint_targets", "joint_states"};
  return roles;
}

namespace {
std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) out += (out.empty() ? "" : "\n") + l;
  return out;
}
}  // namespace

RobotFileError::RobotFileError(std::vector<std::string> problems)
    : std::runtime_error(joined(problems)), problems_(std::move(problems)) {}

RobotConfig read_robot_config(const std::string& path) {
  const nlohmann::json j = read_json_file(path, {kMaxRobotFileBytes, 16});
  const JsonFields f(j, path);
  f.check_format("locomod.robot", 2);
  RobotConfig c;
  c.path = path;
  std::vector<std::string> problems;
  part(problems, [&] {
    f.check_keys({"format", "version", "name", "description", "urdf", "base_link", "joint_groups", "gait", "stance_weights",
                  "legs", "sizes", "servo", "sensors", "physics", "deploy"});
  });
  part(problems, [&] { c.name = f.string("name"); });
  part(problems, [&] { c.description = f.has("description") ? f.string("description") : ""; });
  part(problems, [&] { c.urdf = (std::filesystem::path(path).parent_path() / f.string("urdf")).string(); });
  part(problems, [&] { c.base_link = f.string("base_link"); });
  part(problems, [&] {
    c.joint_groups = f.strings("joint_groups");
    if (c.joint_groups.size() > 8) f.fail("joint_groups", std::to_string(c.joint_groups.size()) + " groups: at most 8");
  });
  part(problems, [&] {
    c.stance = f.numbers("stance_weights", c.joint_groups.size());
    // A weight stands a joint at about 6.24 times it (rad): beyond 1 the joint turns past a circle.
    for (double w : c.stance)
      if (std::abs(w) > 1) f.fail("stance_weights", g(w) + " is beyond +-1 (a joint at 6.24 rad)");
  });
  std::vector<double> phases;
  part(problems, [&] {
    const JsonFields gait = f.object("gait");
    gait.check_keys({"name", "phases"});
    c.gait = gait.string("name");
    phases = gait.numbers("phases");
    for (size_t i = 0; i < phases.size(); ++i)
      if (!(phases[i] >= 0 && phases[i] < 1)) gait.fail("phases[" + std::to_string(i) + "]", "must be in [0, 1)");
  });
  part(problems, [&] {
    const nlohmann::json& legs = f.at("legs");
    if (!legs.is_array() || legs.empty() || legs.size() > LOCOMOD_MAX_LEGS)
      f.fail("legs", "expected an array of 1 to " + std::to_string(LOCOMOD_MAX_LEGS) + " legs");
    c.legs.resize(legs.size());
    for (size_t i = 0; i < legs.size(); ++i) {
      part(problems, [&] { read_leg(f.element("legs", i), c.joint_groups.size(), problems, c.legs[i]); });
    }
    if (!phases.empty() && phases.size() != legs.size())
      f.fail("gait.phases", std::to_string(phases.size()) + " phases for " + std::to_string(legs.size()) +
                                " legs: give one phase per leg");
    for (size_t i = 0; i < c.legs.size() && i < phases.size(); ++i) c.legs[i].phase = phases[i];
  });
  part(problems, [&] {
    if (!f.has("sizes")) return;
    const JsonFields sizes = f.object("sizes");
    sizes.check_keys({"walk_height_m", "width_m", "height_m", "head_x_m"});
    c.sizes.walk_height = optional_positive(sizes, "walk_height_m");
    c.sizes.width = optional_positive(sizes, "width_m");
    c.sizes.height = optional_positive(sizes, "height_m");
    if (sizes.has("head_x_m")) c.sizes.head_x = within(sizes, "head_x_m", -kMaxOffsetM, kMaxOffsetM);
  });
  part(problems, [&] {
    const JsonFields servo = f.object("servo");
    servo.check_keys({"max_torque_nm", "max_speed_rad_s", "kp_nm_per_rad", "kd_nm_s_per_rad", "armature_kg_m2"});
    c.servo.max_torque = positive(servo, "max_torque_nm", 1e4);
    c.servo.max_speed = positive(servo, "max_speed_rad_s", 1e3);
    c.servo.kp = positive(servo, "kp_nm_per_rad", 1e6);
    c.servo.kd = positive(servo, "kd_nm_s_per_rad", 1e5);
    c.servo.armature = within(servo, "armature_kg_m2", 0, 1e3);
  });
  part(problems, [&] {
    const JsonFields sensors = f.object("sensors");
    sensors.check_keys({"imu", "optic"});
    const JsonFields imu = sensors.object("imu");
    imu.check_keys({"link", "xyz"});
    c.imu = mount(imu);
    const JsonFields optic = sensors.object("optic");
    optic.check_keys({"link", "xyz", "forward_of_down_deg", "cutoff_m"});
    c.optic.mount = mount(optic);
    c.optic.forward_of_down = optic.number("forward_of_down_deg") * kDeg;
    if (!(std::abs(c.optic.forward_of_down) < M_PI / 2))
      optic.fail("forward_of_down_deg", "must be within (-90, 90): the ray must point down");
    c.optic.cutoff = optional_positive(optic, "cutoff_m");
  });
  part(problems, [&] {
    const JsonFields physics = f.object("physics");
    physics.check_keys({"rate_hz", "controller_rate_hz", "solver_iterations", "friction", "link_damping", "erp2",
                        "linear_slop", "least_squares_residual"});
    c.physics.rate_hz = positive(physics, "rate_hz", kMaxPhysicsHz);
    c.physics.controller_rate_hz = positive(physics, "controller_rate_hz", kMaxControllerHz);
    const double substeps = c.physics.rate_hz / c.physics.controller_rate_hz;
    if (std::abs(substeps - std::round(substeps)) > 1e-9 || substeps < 0.5)
      physics.fail("rate_hz", "must be a whole multiple of controller_rate_hz");
    if (substeps > kMaxSubsteps)
      physics.fail("rate_hz", "more than " + g(kMaxSubsteps) + " physics steps per controller step");
    c.physics.solver_iterations = physics.integer("solver_iterations");
    if (c.physics.solver_iterations < 1 || c.physics.solver_iterations > 1000)
      physics.fail("solver_iterations", "must be in [1, 1000]");
    c.physics.friction = positive(physics, "friction", 100);
    c.physics.link_damping = within(physics, "link_damping", 0, 10);
    c.physics.erp2 = positive(physics, "erp2", 1);
    c.physics.linear_slop = positive(physics, "linear_slop", 1);
    c.physics.least_squares_residual = positive(physics, "least_squares_residual", 1);
  });
  part(problems, [&] {
    if (f.has("deploy")) read_deploy(f.object("deploy"), c.deploy);
  });
  if (!problems.empty()) throw RobotFileError(problems);
  return c;
}

}  // namespace locomod::sim
