#include "server/deploy/simulated_robot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "core/metrics_json.h"
#include "server/deploy/monotonic_clock.h"
#include "server/deploy/text_number.h"
#include "sim/metrics.h"
#include "sim/robot_in_scene.h"
#include "sim/waypoints.h"

namespace locomod::deploy {
namespace {

// After telling the runtime to stop, how long the robot goes on (simulated s) until it says it stopped.
constexpr double kStopWait_s = 5.0;
// How long the operator waits for a switch to show in the runtime's status before saying it again.
constexpr double kRepeatAfter_s = 0.25;
// How long (simulated s) the operator tries to set the modules before the robot is put down anyway.
constexpr double kSetModulesFor_s = 5.0;

double seconds_of(const std::string& text, const std::string& what) {
  const std::optional<double> v = text_number(text);
  if (!v || *v < 0) throw std::invalid_argument(what + ": '" + text + "' is not a time in seconds");
  return *v;
}

std::string at(double t) {
  char text[32];
  std::snprintf(text, sizeof text, "at %.2f s: ", t);
  return text;
}

bool faulty(const std::vector<SensorFault>& faults, SensorFault::Kind kind, double t) {
  for (const SensorFault& f : faults)
    if (t >= f.from_s && t < f.to_s && (f.kind == kind || (f.kind == SensorFault::Kind::Silent && kind != SensorFault::Kind::ImuNan)))
      return true;
  return false;
}

}  // namespace

SensorFault parse_sensor_fault(const std::string& text) {
  const size_t sep = text.find('@');
  if (sep == std::string::npos)
    throw std::invalid_argument("fault '" + text + "': expected KIND@FROM[:TO], e.g. silent@3 or imu-nan@3:3.5");
  const std::string kind = text.substr(0, sep), when = text.substr(sep + 1);
  SensorFault f;
  if (kind == "silent") f.kind = SensorFault::Kind::Silent;
  else if (kind == "imu-silent") f.kind = SensorFault::Kind::ImuSilent;
  else if (kind == "range-silent") f.kind = SensorFault::Kind::RangeSilent;
  else if (kind == "imu-nan") f.kind = SensorFault::Kind::ImuNan;
  else throw std::invalid_argument("fault '" + text + "': kind is silent, imu-silent, range-silent or imu-nan");
  const size_t colon = when.find(':');
  f.from_s = seconds_of(when.substr(0, colon), "fault '" + text + "'");
  if (colon != std::string::npos) f.to_s = seconds_of(when.substr(colon + 1), "fault '" + text + "'");
  if (!(f.to_s > f.from_s)) throw std::invalid_argument("fault '" + text + "': it must end after it starts");
  return f;
}

TimedCommand parse_timed_command(const std::string& text) {
  const size_t colon = text.find(':');
  if (colon == std::string::npos || colon + 1 >= text.size())
    throw std::invalid_argument("command '" + text + "': expected SECONDS:COMMAND, e.g. '5:disable obstacle'");
  return {seconds_of(text.substr(0, colon), "command '" + text + "'"), text.substr(colon + 1)};
}

SimulatedRobot::SimulatedRobot(const sim::RobotModel& robot, const sim::Scene& scene, SimLink& link,
                               SimRobotOptions options, Log log)
    : robot_(robot), scene_(scene), link_(link), options_(std::move(options)), log_(std::move(log)) {
  if (!(options_.speed > 0)) throw std::invalid_argument("sim-robot: the speed must be positive");
}

SimRobotResult SimulatedRobot::run(const std::function<bool()>& keep_going) {
  SimRobotResult result;
  // The same draws as run_rollout's for this seed: the CPG phase (the runtime's), then the noise.
  std::mt19937_64 rng(options_.seed);
  std::uniform_int_distribution<int>(1, 300)(rng);
  Eigen::Vector3d com_offset = Eigen::Vector3d::Zero();
  if (scene_.com_noise_std > 0) {
    std::normal_distribution<double> noise(0.0, scene_.com_noise_std);
    for (int i = 0; i < 3; ++i) com_offset[i] = noise(rng);
  }
  sim::RobotInScene robot(robot_, scene_, com_offset);
  sim::WaypointTracker path(scene_);
  // The operator: switches the modules the waypoints name by command, as a rollout's path does.
  // What the path wants of each module it switches; the operator says it again while the
  // runtime's status disagrees (a command sent before the runtime subscribed is lost).
  std::map<std::string, double> wanted, said_at;
  auto say = [&](const std::string& module, double activation, double t) {
    link_.send_command((activation > 0.5 ? "activate " : "deactivate ") + module);
    said_at[module] = t;
  };
  double now_t = 0;
  const sim::ModuleSwitch operate = [&](const std::string& module, double activation) {
    wanted[module] = activation;
    say(module, activation, now_t);
  };
  // Whether the runtime's status shows the path's switches (modules it lacks do not count);
  // says again what it does not show, once per kRepeatAfter_s of time t.
  auto reconciled = [&](const nlohmann::json& status, double t) {
    if (wanted.empty()) return true;  // the path switches nothing: nothing to set
    bool agree = true;
    if (!status.is_object() || !status.contains("modules") || !status["modules"].is_array()) return false;
    for (const nlohmann::json& m : status["modules"]) {
      const auto w = wanted.find(m.value("name", ""));
      if (w == wanted.end() || std::abs(m.value("activation", w->second) - w->second) <= 1e-9) continue;
      agree = false;
      if (t - said_at[w->first] >= kRepeatAfter_s) say(w->first, w->second, t);
    }
    return agree;
  };
  auto status_now = [&](double* received_s = nullptr) {
    const std::optional<std::string> text = link_.latest_status(received_s);
    return text ? nlohmann::json::parse(*text, nullptr, false) : nlohmann::json();
  };
  path.prime(operate);
  const double dt = robot.control_dt();

  auto readings = [&](const sim::Observation& o, const sim::SceneWaypoint* target, double t) {
    RobotReadings r;
    r.time_s = t;
    r.orientation = Eigen::Quaterniond(robot.world().link_pose(robot_.imu_link).rotation());
    r.range_m = o.frame.optic_hit ? o.frame.optic_distance : std::numeric_limits<double>::infinity();
    r.joints.resize(robot_.joint_count());
    for (int j = 0; j < robot_.joint_count(); ++j) r.joints[j] = robot.world().joint_position(j);
    if (target) r.heading = sim::heading_to(*target, o.frame.position[0], o.frame.position[1]);
    return r;
  };
  auto publish = [&](RobotReadings r, double t) {
    using K = SensorFault::Kind;
    if (faulty(options_.faults, K::ImuNan, t)) r.orientation.coeffs().setConstant(std::numeric_limits<double>::quiet_NaN());
    r.publish_imu = !faulty(options_.faults, K::ImuSilent, t);
    r.publish_range = !faulty(options_.faults, K::RangeSilent, t);
    r.publish_joints = !faulty(options_.faults, K::Silent, t);
    link_.publish(r);
  };

  // Hanging above the start until the controller speaks; its first targets place the robot.
  const Eigen::Vector3d hanging = robot.hang();
  const sim::SceneWaypoint* target = path.update(0.0, hanging.x(), hanging.y(), operate);
  const sim::Observation hanging_obs = robot.read_hanging(target);
  const double wait_until = monotonic_now_s() + options_.wait_s;
  uint64_t count = 0;
  std::optional<std::vector<double>> q = link_.latest_targets(&count);
  // The hanging robot's measured joints: the hanging pose, then the targets it got (servos in
  // the air reach them), so that the runtime's ramp from measured joints runs in every session.
  RobotReadings hanging_readings = readings(hanging_obs, target, 0.0);
  // The operator also sets the modules as the path starts them before the robot is put down (a
  // moment with every advanced module on wedges MORF at the advanced course's narrow entry).
  const double waited_from = monotonic_now_s();
  auto waited = [&] { return (monotonic_now_s() - waited_from) * options_.speed; };
  // The robot is put down when the runtime's status says the controller started: not while it
  // waits or ramps, nor before a status came (the targets' topic may connect first); at the end of
  // the wait with whatever targets came.
  auto preparing = [](const nlohmann::json& status) {
    const std::string state = status.is_object() ? status.value("state", "") : "";
    return state.empty() || state == "waiting" || state == "ramping";
  };
  while (link_.ok() && keep_going() && monotonic_now_s() < wait_until) {
    const nlohmann::json status = status_now();
    const bool set = reconciled(status, waited()) || waited() > kSetModulesFor_s;
    if (q && set && !preparing(status)) break;
    if (q && q->size() == hanging_readings.joints.size()) hanging_readings.joints = *q;
    link_.publish(hanging_readings);
    monotonic_sleep_until(monotonic_now_s() + dt / options_.speed);
    q = link_.latest_targets(&count);
  }
  for (auto& [module, t] : said_at) t = 0;
  if (!q) {
    result.failure = "no joint targets within " + std::to_string(options_.wait_s) + " s: is `locomod run` connected?";
    return result;
  }
  if (q->size() != size_t(robot_.joint_count())) {
    result.failure = "joint targets for " + std::to_string(q->size()) + " joints, the robot has " +
                     std::to_string(robot_.joint_count());
    return result;
  }
  robot.place(*q);
  sim::Observation obs = robot.read(0.0, target);
  sim::MetricsAccumulator metrics(obs, robot.ground_z(), options_.settle_s, scene_.goal);
  std::set<std::string> out;  // modules the runtime reports off, whose fallback path was taken
  size_t next_command = 0;
  std::vector<TimedCommand> commands = options_.commands;
  std::stable_sort(commands.begin(), commands.end(),
                   [](const TimedCommand& a, const TimedCommand& b) { return a.time_s < b.time_s; });
  double first_fault = 1e300;
  for (const SensorFault& f : options_.faults) first_fault = std::min(first_fault, f.from_s);
  double fault_wall = -1, last_publish_wall = -1;  // CLOCK_MONOTONIC
  uint64_t last_count = count;
  result.targets_received = 1;

  const int steps = static_cast<int>(std::lround(options_.seconds / dt));
  const double wall0 = monotonic_now_s();
  int step = 0;
  for (; step < steps && link_.ok() && keep_going(); ++step) {
    const double t = step * dt;
    now_t = t;
    if (step > 0) {
      target = path.update(t, obs.frame.position[0], obs.frame.position[1], operate);
      obs = robot.read(t, target);
    }
    while (next_command < commands.size() && commands[next_command].time_s <= t + 1e-9) {
      log_(at(t) + "operator: " + commands[next_command].command);
      result.events.push_back(at(t) + "sent '" + commands[next_command].command + "'");
      link_.send_command(commands[next_command++].command);
    }
    const bool fault_now = t >= first_fault - 1e-9;
    if (fault_now && fault_wall < 0) {
      // The fault starts when the first message it silences was due (one period after the last
      // one sent, however late that went out), or when the first NaN one goes out.
      const bool silencing = std::any_of(options_.faults.begin(), options_.faults.end(), [&](const SensorFault& f) {
        return f.from_s <= t + 1e-9 && f.kind != SensorFault::Kind::ImuNan;
      });
      fault_wall = silencing && last_publish_wall > 0 ? last_publish_wall + dt / options_.speed : monotonic_now_s();
    }
    publish(readings(obs, target, t), t);
    if (!fault_now) last_publish_wall = monotonic_now_s();
    metrics.add(obs);
    if (options_.stop_at_goal && metrics.reached_goal()) break;

    double status_received = 0;
    const nlohmann::json s = status_now(&status_received);
    reconciled(s, t);
    if (s.is_object() && s.contains("modules") && s["modules"].is_array()) {
      for (const nlohmann::json& m : s["modules"]) {
        const std::string name = m.value("name", "");
        if (m.value("present", true) && m.value("enabled", true)) continue;
        if (!out.insert(name).second) continue;
        if (path.on_module_removed(name)) {
          result.path = "fallback for " + name;
          log_(at(t) + "module " + name + " is out: the operator takes the scene's fallback path");
          result.events.push_back(at(t) + "fallback path for " + name);
        }
      }
    }
    if (result.hold_after_fault_s < 0 && fault_wall > 0 && s.is_object() && s.value("state", "") == "holding") {
      // When the status came, not when this step looks (once a period), in simulated time.
      result.hold_after_fault_s = (status_received - fault_wall) * options_.speed;
      result.events.push_back(at(t) + "the runtime holds the stance");
    }
    std::optional<std::vector<double>> latest = link_.latest_targets(&count);
    if (count != last_count) {
      result.targets_received += int64_t(count - last_count);
      last_count = count;
    } else {
      ++result.steps_without_new_targets;
    }
    if (latest && latest->size() == q->size()) q = latest;
    result.failure = robot.advance(t, *q, options_.hold_s);
    if (!result.failure.empty()) break;
    monotonic_sleep_until(wall0 + (step + 1) * dt / options_.speed);
  }
  const double end_t = (step + (result.failure.empty() ? 0 : 1)) * dt;
  const sim::Observation end = step < steps ? obs : robot.read(end_t, target);
  result.metrics = metrics.finish(end, step);
  result.metrics.duration_s = end_t;
  result.metrics.failed = result.failure.empty() ? 0 : 1;
  result.steps = step;
  if (options_.stop_runtime) {
    // The runtime ramps into its stance before it ends, on this clock when it follows /clock:
    // the robot lives on until it says so (at most kStopWait_s simulated).
    link_.send_command("stop");
    const double wall_now = monotonic_now_s();
    for (int tail = 0; tail < int(kStopWait_s / dt) && link_.ok(); ++tail) {
      const double t = (step + 1 + tail) * dt;
      const nlohmann::json s = status_now();
      if (s.is_object() && s.value("state", "") == "stopped") break;
      obs = robot.read(t, target);
      publish(readings(obs, target, t), t);
      if (std::optional<std::vector<double>> latest = link_.latest_targets(&count); latest && latest->size() == q->size())
        q = latest;
      if (!robot.advance(t, *q, options_.hold_s).empty()) break;
      monotonic_sleep_until(wall_now + (tail + 1) * dt / options_.speed);
    }
  }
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
