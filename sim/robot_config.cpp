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
  for (LocomodLegPosition q : {LOCOMOD_LEG_FRONT, LOCOMOD_LEG_MIDDLE, LOCOMOD_LEG_HIND})
    if (p == position_name(q)) return q;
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

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) out += (out.empty() ? "" : "\n") + l;
  return out;
}
}  // namespace

RobotFileError::RobotFileError(std::vector<std::string> problems)
    : std::runtime_error(joined(problems)), problems_(std::move(problems)) {}

namespace {

/// Name, description, URDF, base link, joint groups and stance.
void read_identity(const JsonFields& f, const std::string& path, std::vector<std::string>& problems, RobotConfig& c) {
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
}

/// The gait's name into `c`, its phases into `phases` (kept even when one is out of range, so
/// that the legs' count is checked too).
void read_gait(const JsonFields& gait, RobotConfig& c, std::vector<double>& phases) {
  gait.check_keys({"name", "phases"});
  c.gait = gait.string("name");
  phases = gait.numbers("phases");
  for (size_t i = 0; i < phases.size(); ++i)
    if (!(phases[i] >= 0 && phases[i] < 1)) gait.fail("phases[" + std::to_string(i) + "]", "must be in [0, 1)");
}

void read_legs(const JsonFields& f, const std::vector<double>& phases, std::vector<std::string>& problems,
               RobotConfig& c) {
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
}

DeclaredSizes declared_sizes(const JsonFields& sizes) {
  sizes.check_keys({"walk_height_m", "width_m", "height_m", "head_x_m"});
  DeclaredSizes d;
  d.walk_height = optional_positive(sizes, "walk_height_m");
  d.width = optional_positive(sizes, "width_m");
  d.height = optional_positive(sizes, "height_m");
  if (sizes.has("head_x_m")) d.head_x = within(sizes, "head_x_m", -kMaxOffsetM, kMaxOffsetM);
  return d;
}

ServoConfig servo_config(const JsonFields& servo) {
  servo.check_keys(
      {"max_torque_nm", "max_speed_rad_s", "kp_nm_per_rad", "kd_nm_s_per_rad", "armature_kg_m2", "velocity_filter_s"});
  ServoConfig s;
  s.max_torque = positive(servo, "max_torque_nm", 1e4);
  s.max_speed = positive(servo, "max_speed_rad_s", 1e3);
  s.kp = positive(servo, "kp_nm_per_rad", 1e6);
  s.kd = positive(servo, "kd_nm_s_per_rad", 1e5);
  s.armature = within(servo, "armature_kg_m2", 0, 1e3);
  if (servo.has("velocity_filter_s")) s.velocity_filter = within(servo, "velocity_filter_s", 0, 1);
  return s;
}

void read_sensors(const JsonFields& sensors, RobotConfig& c) {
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
}

PhysicsConfig physics_config(const JsonFields& physics) {
  physics.check_keys({"rate_hz", "controller_rate_hz", "solver_iterations", "friction", "link_damping", "erp2",
                      "linear_slop", "least_squares_residual"});
  PhysicsConfig p;
  p.rate_hz = positive(physics, "rate_hz", kMaxPhysicsHz);
  p.controller_rate_hz = positive(physics, "controller_rate_hz", kMaxControllerHz);
  const double substeps = p.rate_hz / p.controller_rate_hz;
  if (std::abs(substeps - std::round(substeps)) > 1e-9 || substeps < 0.5)
    physics.fail("rate_hz", "must be a whole multiple of controller_rate_hz");
  if (substeps > kMaxSubsteps) physics.fail("rate_hz", "more than " + g(kMaxSubsteps) + " physics steps per controller step");
  p.solver_iterations = physics.integer("solver_iterations");
  if (p.solver_iterations < 1 || p.solver_iterations > 1000) physics.fail("solver_iterations", "must be in [1, 1000]");
  p.friction = positive(physics, "friction", 100);
  p.link_damping = within(physics, "link_damping", 0, 10);
  p.erp2 = positive(physics, "erp2", 1);
  p.linear_slop = positive(physics, "linear_slop", 1);
  p.least_squares_residual = positive(physics, "least_squares_residual", 1);
  return p;
}

}  // namespace

const char* position_name(int position) {
  static const char* const kNames[] = {"front", "middle", "hind"};
  return position >= LOCOMOD_LEG_FRONT && position <= LOCOMOD_LEG_HIND ? kNames[position] : "unknown";
}

RobotConfig read_robot_config(const std::string& path) {
  const nlohmann::json j = read_json_file(path, {kMaxRobotFileBytes, 16});
  const JsonFields f(j, path);
  f.check_format("locomod.robot", 2);
  RobotConfig c;
  c.path = path;
  std::vector<std::string> problems;
  read_identity(f, path, problems, c);
  std::vector<double> phases;
  part(problems, [&] { read_gait(f.object("gait"), c, phases); });
  part(problems, [&] { read_legs(f, phases, problems, c); });
  part(problems, [&] {
    if (f.has("sizes")) c.sizes = declared_sizes(f.object("sizes"));
  });
  part(problems, [&] { c.servo = servo_config(f.object("servo")); });
  part(problems, [&] { read_sensors(f.object("sensors"), c); });
  part(problems, [&] { c.physics = physics_config(f.object("physics")); });
  part(problems, [&] {
    if (!f.has("deploy")) return;
    f.object("deploy");  // an object; its fields are the deploy room's (server/deploy/deploy_config.h)
    c.deploy = f.at("deploy");
  });
  if (!problems.empty()) throw RobotFileError(problems);
  return c;
}

}  // namespace locomod::sim
