#include "server/deploy/simulated_robot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "core/metrics_json.h"
#include "server/deploy/monotonic_clock.h"
#include "server/deploy/paced_clock.h"
#include "sim/metrics.h"
#include "sim/robot_in_scene.h"
#include "sim/rollout.h"
#include "sim/waypoints.h"

namespace locomod::deploy {
namespace {

// After telling the runtime to stop, how long the robot goes on (simulated s) until it says it stopped.
constexpr double kStopWait_s = 5.0;
// How long (simulated s) the operator tries to set the modules before the robot is put down anyway.
constexpr double kSetModulesFor_s = 5.0;

std::string at(double t) {
  char text[32];
  std::snprintf(text, sizeof text, "at %.2f s: ", t);
  return text;
}

nlohmann::json status_of(SimLink& link, double* received_s = nullptr) {
  const std::optional<std::string> text = link.latest_status(received_s);
  return text ? nlohmann::json::parse(*text, nullptr, false) : nlohmann::json();
}

/// Whether the runtime's status says it still waits or ramps (or no status came yet: the
/// targets' topic may connect first).
bool preparing(const nlohmann::json& status) {
  const std::string state = status.is_object() ? status.value("state", "") : "";
  return state.empty() || state == "waiting" || state == "ramping";
}

}  // namespace

/// One session's moving parts: the robot in its scene, its path, the operator, the faults, the
/// pacing and the newest joint targets.
struct SimulatedRobot::Session {
  Session(const sim::RobotModel& model, const sim::Scene& scene, SimLink& link, const SimRobotOptions& o)
      : robot(model, scene, sim::start_draws(o.seed, scene.com_noise_std).com_offset),  // as run_rollout draws it
        path(scene),
        op(link, o.commands),
        faults(o.faults, robot.control_dt() / o.speed),
        clock(robot.control_dt(), o.speed) {}
  sim::RobotInScene robot;
  sim::WaypointTracker path;
  SimOperator op;
  FaultInjector faults;
  PacedClock clock;
  const sim::SceneWaypoint* target = nullptr;
  sim::Observation obs{};
  std::optional<std::vector<double>> q;
  uint64_t count = 0, last_count = 0;

  /// The newest targets when they fit `q`'s size.
  void take_targets(SimLink& link) {
    if (std::optional<std::vector<double>> latest = link.latest_targets(&count); latest && latest->size() == q->size())
      q = std::move(latest);
  }
};

SimulatedRobot::SimulatedRobot(const sim::RobotModel& robot, const sim::Scene& scene, SimLink& link,
                               SimRobotOptions options, Log log)
    : robot_(robot), scene_(scene), link_(link), options_(std::move(options)), log_(std::move(log)) {
  if (!(options_.speed > 0)) throw std::invalid_argument("sim-robot: the speed must be positive");
}

RobotReadings SimulatedRobot::readings(const Session& s, const sim::Observation& o, double t) const {
  RobotReadings r;
  r.time_s = t;
  r.orientation = Eigen::Quaterniond(s.robot.world().link_pose(robot_.imu_link).rotation());
  r.range_m = o.frame.optic_hit ? o.frame.optic_distance : std::numeric_limits<double>::infinity();
  r.joints.resize(robot_.joint_count());
  for (int j = 0; j < robot_.joint_count(); ++j) r.joints[j] = s.robot.world().joint_position(j);
  if (s.target) r.heading = sim::heading_to(*s.target, o.frame.position[0], o.frame.position[1]);
  return r;
}

std::string SimulatedRobot::wait_for_targets(Session& s, const std::function<bool()>& keep_going) const {
  const Eigen::Vector3d hanging = s.robot.hang();
  s.target = s.path.update(0.0, hanging.x(), hanging.y(), s.op.switcher());
  // The hanging robot's measured joints: the hanging pose, then the targets it got (servos in
  // the air reach them), so that the runtime's ramp from measured joints runs in every session.
  RobotReadings hanging_readings = readings(s, s.robot.read_hanging(s.target), 0.0);
  const double wait_until = monotonic_now_s() + options_.wait_s;
  s.q = link_.latest_targets(&s.count);
  // The operator also sets the modules as the path starts them before the robot is put down (a
  // moment with every advanced module on wedges MORF at the advanced course's narrow entry). The
  // robot is put down when the runtime's status says the controller started; at the end of the
  // wait with whatever targets came.
  s.clock.start();
  while (link_.ok() && keep_going() && monotonic_now_s() < wait_until) {
    const nlohmann::json status = status_of(link_);
    const double waited = s.clock.simulated_since_start();
    const bool set = s.op.reconciled(status, waited) || waited > kSetModulesFor_s;
    if (s.q && set && !preparing(status)) break;
    if (s.q && s.q->size() == hanging_readings.joints.size()) hanging_readings.joints = *s.q;
    link_.publish(hanging_readings);
    s.clock.sleep_one_period();
    s.q = link_.latest_targets(&s.count);
  }
  s.op.restart_repeats();
  if (!s.q) return "no joint targets within " + std::to_string(options_.wait_s) + " s: is `locomod run` connected?";
  if (s.q->size() != size_t(robot_.joint_count()))
    return "joint targets for " + std::to_string(s.q->size()) + " joints, the robot has " +
           std::to_string(robot_.joint_count());
  return "";
}

void SimulatedRobot::watch_status(Session& s, SimRobotResult& result, double t) const {
  double received = 0;
  const nlohmann::json status = status_of(link_, &received);
  s.op.reconciled(status, t);
  for (const std::string& name : s.op.take_fallbacks(status, s.path)) {
    result.path = "fallback for " + name;
    log_(at(t) + "module " + name + " is out: the operator takes the scene's fallback path");
    result.events.push_back(at(t) + "fallback path for " + name);
  }
  const double fault_wall = s.faults.fault_wall_s();
  if (result.hold_after_fault_s < 0 && fault_wall > 0 && status.is_object() && status.value("state", "") == "holding") {
    // When the status came, not when this step looks (once a period), in simulated time.
    result.hold_after_fault_s = (received - fault_wall) * options_.speed;
    result.events.push_back(at(t) + "the runtime holds the stance");
  }
}

void SimulatedRobot::walk(Session& s, SimRobotResult& result, const std::function<bool()>& keep_going) const {
  s.robot.place(*s.q);
  s.obs = s.robot.read(0.0, s.target);
  sim::MetricsAccumulator metrics(s.obs, s.robot.ground_z(), options_.settle_s, scene_.goal);
  s.last_count = s.count;
  result.targets_received = 1;
  const double dt = s.robot.control_dt();
  const int steps = static_cast<int>(std::lround(options_.seconds / dt));
  s.clock.start();
  int step = 0;
  for (; step < steps && link_.ok() && keep_going(); ++step) {
    const double t = step * dt;
    s.op.at(t);
    if (step > 0) {
      s.target = s.path.update(t, s.obs.frame.position[0], s.obs.frame.position[1], s.op.switcher());
      s.obs = s.robot.read(t, s.target);
    }
    s.op.send_due(t, result.events, log_);
    s.faults.publish_timed(link_, readings(s, s.obs, t), t);
    metrics.add(s.obs);
    if (options_.stop_at_goal && metrics.reached_goal()) break;
    watch_status(s, result, t);
    s.take_targets(link_);
    if (s.count != s.last_count) result.targets_received += int64_t(s.count - s.last_count);
    else ++result.steps_without_new_targets;
    s.last_count = s.count;
    result.failure = s.robot.advance(t, *s.q, options_.hold_s);
    if (!result.failure.empty()) break;
    s.clock.sleep_until_step(step + 1);
  }
  const double end_t = (step + (result.failure.empty() ? 0 : 1)) * dt;
  const sim::Observation end = step < steps ? s.obs : s.robot.read(end_t, s.target);
  result.metrics = metrics.finish(end, step);
  result.metrics.duration_s = end_t;
  result.metrics.failed = result.failure.empty() ? 0 : 1;
  result.steps = step;
}

void SimulatedRobot::stop_runtime(Session& s, int step) const {
  // The runtime ramps into its stance before it ends, on this clock when it follows /clock:
  // the robot lives on until it says so (at most kStopWait_s simulated).
  link_.send_command("stop");
  const double dt = s.robot.control_dt();
  s.clock.start();
  for (int tail = 0; tail < int(kStopWait_s / dt) && link_.ok(); ++tail) {
    const double t = (step + 1 + tail) * dt;
    const nlohmann::json status = status_of(link_);
    if (status.is_object() && status.value("state", "") == "stopped") break;
    s.obs = s.robot.read(t, s.target);
    s.faults.publish(link_, readings(s, s.obs, t), t);
    s.take_targets(link_);
    if (!s.robot.advance(t, *s.q, options_.hold_s).empty()) break;
    s.clock.sleep_until_step(tail + 1);
  }
}

SimRobotResult SimulatedRobot::run(const std::function<bool()>& keep_going) {
  SimRobotResult result;
  Session s(robot_, scene_, link_, options_);
  s.path.prime(s.op.switcher());
  result.failure = wait_for_targets(s, keep_going);
  if (!result.failure.empty()) return result;
  walk(s, result, keep_going);
  if (options_.stop_runtime) stop_runtime(s, result.steps);
  return result;
}

std::string to_json(const SimRobotResult& r, const sim::Scene& scene, uint64_t seed) {
  nlohmann::json j = locomod::to_json(r.metrics);
  j["scene"] = scene.name;
  j["seed"] = seed;
  j["failure"] = r.failure;
  j["path"] = r.path;
  j["steps"] = r.steps;
  j["targets_received"] = r.targets_received;
  j["steps_without_new_targets"] = r.steps_without_new_targets;
  j["hold_after_fault_s"] = r.hold_after_fault_s < 0 ? nlohmann::json(nullptr) : nlohmann::json(r.hold_after_fault_s);
  j["events"] = r.events;
  return j.dump();
}

}  // namespace locomod::deploy
