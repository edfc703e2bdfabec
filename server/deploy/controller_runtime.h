// `locomod run`'s core: a learned controller stepped in real time against a robot reached
// through a RobotLink, behind the safety rules (clamps, set-point speed limit, sensor watchdog).
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/plugin_registry.h"
#include "server/deploy/command_intake.h"
#include "server/deploy/control_loop.h"
#include "server/deploy/frame_builder.h"
#include "server/deploy/heading_arbiter.h"
#include "server/deploy/robot_link.h"
#include "server/deploy/runtime_command.h"
#include "server/deploy/runtime_modules.h"
#include "server/deploy/runtime_report.h"
#include "server/deploy/sensor_watchdog.h"
#include "server/deploy/setpoint_limiter.h"
#include "server/deploy/status_reporter.h"
#include "server/deploy/timing_stats.h"
#include "sim/controller_assembly.h"
#include "sim/robot_model.h"

namespace locomod::deploy {

/// How a controller runs on a robot. Zeros pick the robot file's values.
struct RuntimeOptions {
  uint64_t seed = 0;      // the CPG's start phase, drawn as a simulated rollout of this seed draws it
  double seconds = 0;     // run time, s; 0 = until stopped
  /// Silence after which a required sensor holds the stance; 0 = 2 control periods. A module's
  /// sensor read older than this counts as seeing nothing.
  double sensor_timeout_s = 0;
  /// Silence after which a module's own sensor disables it; 0 = 10 control periods.
  double module_sensor_timeout_s = 0;
  double max_joint_speed = 0;   // set-point speed limit, rad/s; 0 = the servo's max_speed_rad_s
  /// Sensors without which the robot holds its stance (a module's own sensors only disable it).
  std::vector<std::string> required_sensors = {"imu"};
  /// Wait for measured joint states and ramp from them to the stance before the first step;
  /// false for a robot without them (the limiter then starts from the stance).
  bool wait_joint_states = true;
  /// Run weight sets learned on another robot (learned_on.h); refused otherwise.
  bool allow_other_robot = false;
};

/// A controller running on one robot. step() is one control period and may be driven by a test's
/// clock; run() drives it at the robot's controller rate. Everything it sends passes the
/// set-point limiter. Before the first step it waits for the sensors, the measured joints and a
/// taker of its targets, then ramps from the measured joints to the neutral stance; while a
/// required sensor is silent or invalid, nobody takes the targets, paused or stopping, it sends
/// the neutral stance and the controller is frozen.
class ControllerRuntime : private SteppedSystem {
 public:
  enum class State { Waiting, Ramping, Running, Holding, Paused, Stopping, Stopped };
  using Log = std::function<void(const std::string&)>;

  /// Throws std::runtime_error naming the file when the controller does not fit the robot, was
  /// learned on another (unless allowed) or a joystick button's command does not parse.
  ControllerRuntime(const sim::RobotModel& robot, ControllerSpec spec, const PluginRegistry& plugins, RobotLink& link,
                    RuntimeOptions options, Log log);

  /// Queues a command from another thread (the terminal); applied at the next step.
  void post(const std::string& command) { intake_.post(command); }
  /// One control period at the link's time now_s: commands, sensors, safety, controller, targets.
  void step(double now_s) override;
  /// Steps at the controller rate on the link's clock until stopped, the run time is over or the
  /// link closes; keep_going is asked every step (Ctrl-C), tick is called about once a second.
  void run(const std::function<bool()>& keep_going, const std::function<void()>& tick);

  State state() const { return state_; }
  /// The controller's modules in order (present or not): the terminal's keys 1-9.
  std::vector<std::string> modules() const { return modules_.names(); }
  double period_s() const { return period_s_; }
  /// State, modules, heading error and timing, one JSON document (sent on the status topic).
  std::string status_json() const;
  /// Blocks until the statuses offered so far have gone to the link (they go from a thread).
  void flush_status() { reporter_.flush(); }
  /// One line for the terminal: time, measured rate, state, misses, active modules, heading error.
  std::string status_line() const;
  /// The end-of-run report: steps, misses, lateness and compute percentiles, holds.
  std::string summary() const;
  /// The same as JSON (status_json() plus timing percentiles and the module and hold events).
  std::string summary_json() const;
  const TimingStats& lateness() const { return timing_.lateness; }
  const TimingStats& compute() const { return timing_.compute; }
  int64_t deadline_misses() const { return timing_.misses; }
  int64_t holds() const { return holds_; }
  /// Control steps the controller ran (not held, not paused).
  int64_t controller_steps() const { return controller_steps_; }

 private:
  bool preparing() const override { return state_ == State::Waiting || state_ == State::Ramping; }
  bool stopped() const override { return state_ == State::Stopped; }
  void request_stop() override { post("stop"); }
  /// One command: a module's goes to the modules, a heading's to the arbiter, the rest to the state.
  void apply(const std::string& text);
  void apply_heading(const RuntimeCommand& c, const std::string& text);
  void apply_state(const RuntimeCommand& c);
  std::optional<std::string> hold_reason(const SensorSnapshot& s, double now_s) const;
  /// Waiting and ramping: the hand-over before the controller's first step.
  void prepare(const SensorSnapshot& s, double now_s, std::optional<std::string> why);
  /// Waiting: true once the sensors, the joints and the modules' sensors are there and the ramp began.
  bool start_ramp(const SensorSnapshot& s, double now_s, std::optional<std::string>& why);
  /// Holding while `why`, running on once it is over.
  void hold_or_run(const SensorSnapshot& s, double now_s, const std::optional<std::string>& why);
  /// One controller step on `s` into q_ (not sent): the module events due, then the network.
  void advance_controller(const SensorSnapshot& s, double now_s);
  void wait_for(const std::string& why);
  void note(const std::string& what) { events_.note(controller_time_s_, what); }
  void send_stance();
  void send(const std::vector<double>& q);
  void publish_status(bool changed);
  /// The status now, into `s`'s storage.
  void fill_status(RuntimeStatus& s) const;

  const sim::RobotModel& robot_;
  RobotLink& link_;
  RuntimeOptions options_;
  double period_s_;
  EventLog events_;  // module changes and holds: logged, and kept for the summary
  AssembledController assembled_;
  RuntimeModules modules_;
  SensorWatchdog watchdog_;         // required sensors, and what a frame may use
  SensorWatchdog module_watchdog_;  // a module's own sensors
  SetpointLimiter limiter_;
  CommandIntake intake_;
  FrameBuilder frames_;
  std::vector<double> stance_;  // URDF convention
  SensorSnapshot snapshot_;
  /// "imu on /robot/imu" by sensor: a sensor and where it comes from.
  std::map<std::string, std::string> labels_;

  State state_ = State::Waiting;
  std::string hold_why_, wait_why_;
  bool first_targets_ = false;  // the ramp goes on from the stance to the controller's first targets (q_)
  double controller_time_s_ = 0;
  double started_s_ = -1;      // link time of the first controller step
  double first_heard_s_ = -1;  // link time the required sensors first spoke
  /// How long the modules' sensors may take to speak after the required ones: then the modules
  /// still without theirs are disabled and the controller starts.
  static constexpr double kStartGrace_s = 2.0;
  double last_now_s_ = 0;
  HeadingArbiter heading_;
  std::vector<double> q_;
  int64_t steps_ = 0, holds_ = 0, controller_steps_ = 0;
  LoopTiming timing_;
  RuntimeStatus status_;
  bool status_due_ = false;
  StatusReporter reporter_;  // last: its thread ends before the rest goes
};

/// "running", "holding", ...
const char* state_name(ControllerRuntime::State s);

}  // namespace locomod::deploy
