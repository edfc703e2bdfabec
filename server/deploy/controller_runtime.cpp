#include "server/deploy/controller_runtime.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <thread>

#include <nlohmann/json.hpp>

#include "server/deploy/learned_on.h"
#include "sim/rollout.h"

namespace locomod::deploy {
namespace {

constexpr double kRad = 180.0 / M_PI;

JoystickMap joystick_for(const sim::RobotModel& robot, const ControllerSpec& spec, const PluginRegistry& plugins) {
  std::vector<std::string> names;
  for (const ControllerModuleSpec& m : spec.modules) names.push_back(plugins.find(m.name)->name);
  try {
    const DeployConfig deploy = read_deploy_config(robot.config);
    return JoystickMap(deploy.joystick ? *deploy.joystick : JoystickMap::default_config(names));
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(robot.config.path + ": deploy.joystick: " + e.what());
  }
}

}  // namespace

const char* state_name(ControllerRuntime::State s) {
  switch (s) {
    case ControllerRuntime::State::Waiting: return "waiting";
    case ControllerRuntime::State::Ramping: return "ramping";
    case ControllerRuntime::State::Running: return "running";
    case ControllerRuntime::State::Holding: return "holding";
    case ControllerRuntime::State::Paused: return "paused";
    case ControllerRuntime::State::Stopping: return "stopping";
    case ControllerRuntime::State::Stopped: return "stopped";
  }
  return "?";
}

ControllerRuntime::ControllerRuntime(const sim::RobotModel& robot, ControllerSpec spec, const PluginRegistry& plugins,
                                     RobotLink& link, RuntimeOptions options, Log log)
    : robot_(robot),
      link_(link),
      options_(std::move(options)),
      period_s_(1.0 / robot.config.physics.controller_rate_hz),
      events_(std::move(log)),
      assembled_(make_controller(spec, plugins, robot.layout)),
      modules_(spec, plugins, assembled_, [this](const std::string& what) { note(what); }),
      watchdog_(options_.sensor_timeout_s > 0 ? options_.sensor_timeout_s : 2 * period_s_),
      module_watchdog_(options_.module_sensor_timeout_s > 0 ? options_.module_sensor_timeout_s : 10 * period_s_),
      limiter_(robot.joint_clamp,
               (options_.max_joint_speed > 0 ? options_.max_joint_speed : robot.config.servo.max_speed) * period_s_),
      intake_(joystick_for(robot, spec, plugins)),
      frames_(robot),
      stance_(robot.stance.joints),
      reporter_([&link](const std::string& json) { link.send_status(json); }) {
  require_learned_on(spec, robot.config.name, options_.allow_other_robot);
  for (const char* role : {"imu", "range", "joint_states"}) labels_[role] = std::string(role) + " on " + link_.topic(role);
  for (const std::string& s : options_.required_sensors) {
    const auto& known = behaviour_sensors();
    if (std::find(known.begin(), known.end(), s) == known.end())
      throw std::runtime_error("required sensor '" + s + "': expected \"imu\" or \"range\"");
  }
  // The CPG's start phase as a simulated rollout of this seed draws it.
  assembled_.controller.reset(sim::start_draws(options_.seed, 0).warmup_steps);
}

void ControllerRuntime::apply(const std::string& text) {
  const RuntimeCommand c = parse_runtime_command(text);
  using K = RuntimeCommand::Kind;
  switch (c.kind) {
    case K::Heading:
    case K::Turn:
    case K::HeadingOff:
    case K::HeadingFollow: return apply_heading(c, text);
    case K::Pause:
    case K::Resume:
    case K::TogglePause:
    case K::Stop: return apply_state(c);
    default: return modules_.apply(c, assembled_.controller);
  }
}

void ControllerRuntime::apply_heading(const RuntimeCommand& c, const std::string& text) {
  using K = RuntimeCommand::Kind;
  if (c.kind == K::Heading) heading_.heading(c.value);
  if (c.kind == K::Turn) heading_.turn(c.value, frames_.last_yaw());
  if (c.kind == K::HeadingOff) heading_.off();
  if (c.kind == K::HeadingFollow) heading_.follow();
  note(std::string("heading: the ") + source_name(heading_.source()) + "'s (" + text + ")");
}

void ControllerRuntime::apply_state(const RuntimeCommand& c) {
  using K = RuntimeCommand::Kind;
  const bool ending = state_ == State::Stopping || state_ == State::Stopped;
  if (c.kind == K::TogglePause) return apply(state_ == State::Paused ? "resume" : "pause");
  if (c.kind == K::Pause && !ending) {
    state_ = State::Paused;
    note("paused: the neutral stance");
  } else if (c.kind == K::Resume && state_ == State::Paused) {
    state_ = started_s_ < 0 ? (limiter_.started() ? State::Ramping : State::Waiting) : State::Running;
    note("resumed");
  } else if (c.kind == K::Stop && !ending) {
    state_ = State::Stopping;
    note("stopping: the neutral stance, then the end");
  }
}

std::optional<std::string> ControllerRuntime::hold_reason(const SensorSnapshot& s, double now_s) const {
  for (const std::string& sensor : options_.required_sensors) {
    const SensorVerdict v = judge_sensor(watchdog_, sensor, labels_.at(sensor), s, now_s);
    if (!v.fresh()) return v.reason;
  }
  // Targets sent to nobody would walk nothing while the status said "running".
  if (!link_.targets_taken()) return "no subscriber on " + link_.topic("joint_targets");
  return std::nullopt;
}

void ControllerRuntime::wait_for(const std::string& why) {
  if (why != wait_why_) events_.say(std::string(state_name(state_)) + ": " + why);
  wait_why_ = why;
}

bool ControllerRuntime::start_ramp(const SensorSnapshot& s, double now_s, std::optional<std::string>& why) {
  if (!why && options_.wait_joint_states && s.joints.count == 0) why = labels_.at("joint_states") + " never heard from";
  if (!why) {
    // Each topic connects on its own: the modules' sensors get a moment to speak too.
    if (first_heard_s_ < 0) first_heard_s_ = now_s;
    if (!modules_.sensors_heard(s) && now_s - first_heard_s_ < kStartGrace_s) why = "the modules' sensors";
  }
  if (why) return false;
  limiter_.start(options_.wait_joint_states ? s.joints.value : stance_);
  state_ = State::Ramping;
  char text[96];
  std::snprintf(text, sizeof text, "at %.1f rad/s", limiter_.max_step() / period_s_);
  note(std::string(options_.wait_joint_states ? "ramping from the measured joints to the neutral stance "
                                              : "starting from the neutral stance (no joint states) ") +
       text);
  return true;
}

void ControllerRuntime::prepare(const SensorSnapshot& s, double now_s, std::optional<std::string> why) {
  if (state_ == State::Waiting && !start_ramp(s, now_s, why)) return wait_for(*why);
  if (why) first_targets_ = false;  // a hold goes to the stance; the first targets are computed anew
  send(first_targets_ ? q_ : stance_);  // the ramp goes on whatever waits
  if (why) return wait_for(*why);
  wait_why_.clear();  // nothing waits now: the status shows the ramp, not an old reason
  if (!first_targets_) {
    if (!limiter_.reached(stance_)) return;
    // The controller's first targets are far from the stance (a CPG starts mid-swing): a robot put
    // down in the stance and only then driven to them lands on legs out of step (MORF flips over).
    // As a rollout places the robot in them, the ramp goes on to them before the controller runs.
    advance_controller(s, now_s);
    first_targets_ = true;
    note("in the neutral stance: ramping to the controller's first targets");
    return;
  }
  if (!limiter_.reached(q_)) return;
  state_ = State::Running;
  started_s_ = now_s;
  note("in the controller's first targets, sensors live: the controller starts");
}

void ControllerRuntime::advance_controller(const SensorSnapshot& s, double now_s) {
  modules_.disable_without_sensors(module_watchdog_, labels_, s, now_s, assembled_.controller);
  modules_.run_schedule(controller_time_s_, assembled_.controller);
  const bool range_fresh = judge_sensor(watchdog_, "range", labels_.at("range"), s, last_now_s_).fresh();
  const JointTargets& targets = assembled_.controller.step(frames_.frame(s, controller_time_s_, heading_, range_fresh));
  robot_.to_sim(targets, q_);
  controller_time_s_ += period_s_;
  ++controller_steps_;
}

void ControllerRuntime::send(const std::vector<double>& q) { link_.send_targets(limiter_.limit(q)); }

void ControllerRuntime::send_stance() {
  if (limiter_.started()) send(stance_);  // never sent anything: the robot stays as it is
}

void ControllerRuntime::step(double now_s) {
  last_now_s_ = now_s;
  ++steps_;
  if (state_ == State::Stopped) return;
  const State before = state_;
  link_.read_sensors(snapshot_);
  const SensorSnapshot& s = snapshot_;
  const std::vector<std::string>& commands = intake_.gather(link_, s, heading_);
  const bool changed = !commands.empty();
  for (const std::string& c : commands) {
    try {
      apply(c);
    } catch (const std::invalid_argument& e) {
      events_.say("command '" + c + "': " + e.what());
    }
  }
  if (state_ == State::Stopping || state_ == State::Paused) {
    send_stance();
    if (state_ == State::Stopping && (!limiter_.started() || limiter_.reached(stance_))) state_ = State::Stopped;
  } else if (const std::optional<std::string> why = hold_reason(s, now_s); preparing()) {
    prepare(s, now_s, why);
  } else {
    hold_or_run(s, now_s, why);
  }
  publish_status(changed || state_ != before);
}

void ControllerRuntime::hold_or_run(const SensorSnapshot& s, double now_s, const std::optional<std::string>& why) {
  if (why) {
    if (state_ != State::Holding) {
      ++holds_;
      note("holding the neutral stance: " + *why);
      state_ = State::Holding;
    }
    hold_why_ = *why;
    return send_stance();
  }
  if (state_ == State::Holding) note("the hold is over (" + hold_why_ + "): the controller runs on");
  state_ = State::Running;
  hold_why_.clear();
  advance_controller(s, now_s);
  send(q_);
  if (options_.seconds > 0 && now_s - started_s_ >= options_.seconds - 1e-9) apply("stop");
}

void ControllerRuntime::publish_status(bool changed) {
  if (changed || steps_ % 6 == 0) status_due_ = true;
  if (!status_due_) return;
  fill_status(status_);
  if (reporter_.offer(status_)) status_due_ = false;
}

void ControllerRuntime::fill_status(RuntimeStatus& s) const {
  s.state = state_name(state_);
  s.time_s = controller_time_s_;
  s.steps = steps_;
  s.deadline_misses = timing_.misses;
  s.holds = holds_;
  if (state_ == State::Holding) s.hold_reason = hold_why_;
  else s.hold_reason.clear();
  if (preparing()) s.waiting_for = wait_why_;
  else s.waiting_for.clear();
  s.heading_error_deg.reset();
  if (frames_.heading_error()) s.heading_error_deg = *frames_.heading_error() * kRad;
  s.heading_source = source_name(heading_.source());
  modules_.fill(s.modules);
}

void ControllerRuntime::run(const std::function<bool()>& keep_going, const std::function<void()>& tick) {
  ControlLoop loop(link_, period_s_, timing_);
  if (!loop.run(*this, keep_going, tick)) {
    char at[32];
    std::snprintf(at, sizeof at, "at %.2f s", controller_time_s_);
    events_.say(std::string(at) + ": the link closed or its clock stopped: the runtime ends");
  }
  // The last status (stopped) goes for sure: a simulator waits for it.
  fill_status(status_);
  while (!reporter_.offer(status_)) std::this_thread::yield();
  reporter_.flush();
}

std::string ControllerRuntime::status_json() const {
  RuntimeStatus st;
  fill_status(st);
  return deploy::status_json(st);
}

std::string ControllerRuntime::status_line() const {
  RuntimeStatus st;
  fill_status(st);
  return deploy::status_line(st, timing_.rate_hz);
}

std::string ControllerRuntime::summary() const {
  RuntimeStatus st;
  fill_status(st);
  return run_summary(st, timing_, 1.0 / period_s_, events_.events());
}

std::string ControllerRuntime::summary_json() const {
  RuntimeStatus st;
  fill_status(st);
  return run_summary_json(st, timing_, 1.0 / period_s_, controller_steps_, events_.events());
}

}  // namespace locomod::deploy
