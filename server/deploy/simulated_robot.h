// `locomod sim-robot`: a scene simulated in real time (or faster) that behaves as a robot does
// to whoever controls it over a SimLink: it publishes sensors and the clock, takes joint
// targets, and an operator steers it along the scene's waypoints. Hardware-in-the-loop with
// no hardware.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/types.h"
#include "server/deploy/sensor_faults.h"
#include "server/deploy/sim_link.h"
#include "server/deploy/sim_operator.h"
#include "sim/robot_model.h"
#include "sim/scene.h"
#include "sim/sensors.h"

namespace locomod::deploy {

struct SimRobotOptions {
  uint64_t seed = 0;           // the centre-of-mass noise, drawn as a rollout of this seed draws it
  double seconds = 90;         // simulated
  bool stop_at_goal = true;
  double speed = 1;            // simulated seconds per wall second
  double hold_s = 1.0;         // the body hangs still this long after placing, as in a rollout
  double settle_s = 1.3;
  double wait_s = 30;          // for the first joint targets, wall seconds
  bool stop_runtime = false;   // send "stop" to the runtime at the end
  std::vector<TimedCommand> commands;
  std::vector<SensorFault> faults;
};

/// What a session measured: the rollout's metrics (judged as `locomod eval` judges them), which
/// path the operator took, and how the link behaved.
struct SimRobotResult {
  RolloutMetrics metrics{};
  std::string failure;      // physics, or "no joint targets within ..."
  std::string path = "main";  // or "fallback for <module>"
  int64_t steps = 0;
  int64_t targets_received = 0;
  int64_t steps_without_new_targets = 0;
  /// From the first fault's start (when the first message it silences was due, one period after
  /// the last one actually sent; or when the first NaN went out) to the arrival of the runtime's
  /// first status saying "holding", simulated s (so it includes that message's way); -1 = never.
  double hold_after_fault_s = -1;
  std::vector<std::string> events;
};

/// One session of a robot in a scene: the simulation, stepped in paced time, composed with an
/// operator (sim_operator.h) and sensor faults (sensor_faults.h).
class SimulatedRobot {
 public:
  using Log = std::function<void(const std::string&)>;
  SimulatedRobot(const sim::RobotModel& robot, const sim::Scene& scene, SimLink& link, SimRobotOptions options, Log log);
  /// Waits for the first targets, places the robot with them, then steps it in paced time until
  /// the goal, the time limit, a physics failure, the link closing or keep_going() turning false.
  SimRobotResult run(const std::function<bool()>& keep_going);

 private:
  struct Session;
  RobotReadings readings(const Session& s, const sim::Observation& o, double t) const;
  /// Hanging above the start, publishing the hanging pose, until the runtime's targets come and
  /// its controller started (or the wait ends); empty when no usable targets came.
  std::string wait_for_targets(Session& s, const std::function<bool()>& keep_going) const;
  /// Steps the placed robot until the goal, the time limit, a failure or the link closing.
  void walk(Session& s, SimRobotResult& result, const std::function<bool()>& keep_going) const;
  /// Reads the runtime's status at step time `t`: the operator's switches, fallbacks, the hold.
  void watch_status(Session& s, SimRobotResult& result, double t) const;
  /// Tells the runtime to stop and lives on until it says it stopped (at most a few seconds).
  void stop_runtime(Session& s, int step) const;

  const sim::RobotModel& robot_;
  const sim::Scene& scene_;
  SimLink& link_;
  SimRobotOptions options_;
  Log log_;
};

/// The result as JSON (metrics by their names, as `locomod rollout --json` prints them).
std::string to_json(const SimRobotResult& r, const sim::Scene& scene, uint64_t seed);

}  // namespace locomod::deploy
