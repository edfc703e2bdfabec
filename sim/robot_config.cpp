#include "sim/robot_config.h"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "core/json_fields.h"

namespace locomod::sim {
namespace {

constexpr double kDeg = M_PI / 180.0;

std::array<double, 2> clamp_range(const JsonFields& f, const std::string& field) {
  const std::vector<double> v = f.numbers(field, 2);
  if (v[0] >= v[1]) f.fail(field, "lower bound must be below upper bound");
  return {v[0] * kDeg, v[1] * kDeg};
}

double positive(const JsonFields& f, const std::string& field) {
  const double v = f.number(field);
  if (v <= 0) f.fail(field, "must be positive");
  return v;
}

SensorMount mount(const JsonFields& f) {
  SensorMount m;
  m.link = f.string("link");
  const std::vector<double> xyz = f.numbers("xyz", 3);
  m.xyz = {xyz[0], xyz[1], xyz[2]};
  return m;
}

LegConfig leg(const JsonFields& f, const std::array<double, 2>& cf, const std::array<double, 2>& ft) {
  LegConfig l;
  l.name = f.string("name");
  const nlohmann::json& joints = f.at("joints");
  if (!joints.is_array() || joints.size() != kJointGroups) f.fail("joints", "expected 3 joint names");
  for (int g = 0; g < kJointGroups; ++g) {
    if (!joints[g].is_string()) f.fail("joints[" + std::to_string(g) + "]", "expected a string");
    l.joints[g] = joints[g].get<std::string>();
  }
  const std::vector<double> signs = f.numbers("signs", kJointGroups);
  for (int g = 0; g < kJointGroups; ++g) {
    if (signs[g] != 1.0 && signs[g] != -1.0) f.fail("signs[" + std::to_string(g) + "]", "must be 1 or -1");
    l.signs[g] = signs[g];
  }
  l.clamps = {clamp_range(f, "bc_clamp_deg"), cf, ft};
  l.foot_link = f.string("foot_link");
  return l;
}

}  // namespace

RobotConfig read_robot_config(const std::string& path) {
  const nlohmann::json j = read_json_file(path);
  const JsonFields f(j, path);
  f.check_format("locomod.robot", 1);
  RobotConfig c;
  c.path = path;
  c.name = f.string("name");
  c.urdf = (std::filesystem::path(path).parent_path() / f.string("urdf")).string();
  c.base_link = f.string("base_link");
  const auto cf = clamp_range(f, "cf_clamp_deg");
  const auto ft = clamp_range(f, "ft_clamp_deg");
  const nlohmann::json& legs = f.at("legs");
  if (!legs.is_array() || legs.size() != kLegs) f.fail("legs", "expected 6 legs");
  for (int i = 0; i < kLegs; ++i) c.legs[i] = leg(JsonFields(legs[i], path, "legs[" + std::to_string(i) + "]"), cf, ft);
  c.foot_collision = f.string("foot_collision");

  const JsonFields servo = f.object("servo");
  c.servo.max_torque = positive(servo, "max_torque_nm");
  c.servo.max_speed = positive(servo, "max_speed_rad_s");
  c.servo.kp = positive(servo, "kp_nm_per_rad");
  c.servo.kd = positive(servo, "kd_nm_s_per_rad");
  c.servo.armature = servo.number("armature_kg_m2");
  if (c.servo.armature < 0) servo.fail("armature_kg_m2", "must not be negative");

  const JsonFields sensors = f.object("sensors");
  c.imu = mount(sensors.object("imu"));
  const JsonFields optic = sensors.object("optic");
  c.optic.mount = mount(optic);
  c.optic.forward_of_down = optic.number("forward_of_down_deg") * kDeg;
  c.optic.cutoff = positive(optic, "cutoff_m");

  const JsonFields physics = f.object("physics");
  c.physics.rate_hz = positive(physics, "rate_hz");
  c.physics.controller_rate_hz = positive(physics, "controller_rate_hz");
  const double substeps = c.physics.rate_hz / c.physics.controller_rate_hz;
  if (std::abs(substeps - std::round(substeps)) > 1e-9)
    physics.fail("rate_hz", "must be a whole multiple of controller_rate_hz");
  c.physics.solver_iterations = physics.integer("solver_iterations");
  if (c.physics.solver_iterations < 1) physics.fail("solver_iterations", "must be at least 1");
  c.physics.friction = positive(physics, "friction");
  c.physics.link_damping = physics.number("link_damping");
  c.physics.erp2 = positive(physics, "erp2");
  c.physics.linear_slop = positive(physics, "linear_slop");
  c.physics.least_squares_residual = positive(physics, "least_squares_residual");
  return c;
}

}  // namespace locomod::sim
