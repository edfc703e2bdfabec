#include "server/deploy/controller_runtime.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <thread>

#include <nlohmann/json.hpp>

#include "server/deploy/learned_on.h"
#include "server/deploy/monotonic_clock.h"
#include "server/deploy/runtime_command.h"

namespace locomod::deploy {
namespace {

constexpr double kRad = 180.0 / M_PI;

bool usable(const ImuMessage& m) {
  return m.orientation.coeffs().allFinite() && m.orientation.norm() > 0.5;
}

/// How many messages of a sensor ("imu" or "range", behaviour_sensors()) have arrived.
uint64_t heard(const std::string& sensor, const SensorSnapshot& s) {
  return sensor == "imu" ? s.imu.count : s.range.count;
}

/// One sensor of the snapshot judged by `w`: fresh, silent, or carrying NaN; `label` names it.
SensorVerdict judge(const SensorWatchdog& w, const std::string& sensor, const std::string& label,
                    const SensorSnapshot& s, double now_s) {
  if (sensor == "imu") return w.judge(label, s.imu.count, s.imu.received_s, usable(s.imu.value), now_s);
  return w.judge(label, s.range.count, s.range.received_s, !std::isnan(s.range.value), now_s);
}

/// The wall clock now, local time to the millisecond: a hold's or a pause's duration is read
/// between two events (controller time stands still meanwhile).
std::string wall_text() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t t = std::chrono::system_clock::to_time_t(now);
  const long ms = long(std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000);
  std::tm local{};
  localtime_r(&t, &local);
  char text[48];
  std::snprintf(text, sizeof text, "%04d-%02d-%02d %02d:%02d:%02d.%03ld", local.tm_year + 1900, local.tm_mon + 1,
                local.tm_mday, local.tm_hour, local.tm_min, local.tm_sec, ms);
  return text;
}

std::string seconds_text(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f s", s);
  return text;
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
      log_(std::move(log)),
      period_s_(1.0 / robot.config.physics.controller_rate_hz),
      assembled_(make_controller(spec, plugins, robot.layout)),
      schedule_(assembled_.events),
      watchdog_(options_.sensor_timeout_s > 0 ? options_.sensor_timeout_s : 2 * period_s_),
      module_watchdog_(options_.module_sensor_timeout_s > 0 ? options_.module_sensor_timeout_s : 10 * period_s_),
      limiter_(robot.joint_clamp,
               (options_.max_joint_speed > 0 ? options_.max_joint_speed : robot.config.servo.max_speed) * period_s_),
      joystick_([&] {
        std::vector<std::string> names;
        for (const ControllerModuleSpec& m : spec.modules) names.push_back(plugins.find(m.name)->name);
        try {
          return JoystickMap(robot.config.deploy.joystick ? *robot.config.deploy.joystick
                                                          : JoystickMap::default_config(names));
        } catch (const std::invalid_argument& e) {
          throw std::runtime_error(robot.config.path + ": deploy.joystick: " + e.what());
        }
      }()),
      stance_(robot.stance.joints),
      reporter_([&link](const std::string& json) { link.send_status(json); }) {
  require_learned_on(spec, robot.config.name, options_.allow_other_robot);
  for (const char* role : {"imu", "range", "joint_states"}) labels_[role] = std::string(role) + " on " + link_.topic(role);
  for (const std::string& s : options_.required_sensors) {
    const auto& known = behaviour_sensors();
    if (std::find(known.begin(), known.end(), s) == known.end())
      throw std::runtime_error("required sensor '" + s + "': expected \"imu\" or \"range\"");
  }
  for (ControllerModuleSpec& m : spec.modules) {
    Module mod;
    mod.behaviour = plugins.find(m.name);
    mod.name = mod.behaviour->name;
    for (const ScoredBehaviour& b : assembled_.behaviours)
      if (b.name == mod.name) mod.params = b.params;
    mod.weights = std::move(m.weights);
    modules_.push_back(std::move(mod));
  }
  std::stable_sort(schedule_.begin(), schedule_.end(),
                   [](const sim::ModuleEvent& a, const sim::ModuleEvent& b) { return a.time_s < b.time_s; });
  std::mt19937_64 rng(options_.seed);
  assembled_.controller.reset(300 + std::uniform_int_distribution<int>(1, 300)(rng));
}

void ControllerRuntime::post(const std::string& command) {
  std::lock_guard<std::mutex> lock(posted_mutex_);
  posted_.push_back(command);
}

ControllerRuntime::Module& ControllerRuntime::module(const std::string& name) {
  for (Module& m : modules_)
    if (m.name == name) return m;
  throw std::invalid_argument("no module '" + name + "' (modules: " + module_names() + ")");
}

std::vector<std::string> ControllerRuntime::modules() const {
  std::vector<std::string> names;
  for (const Module& m : modules_) names.push_back(m.name);
  return names;
}

std::string ControllerRuntime::module_names() const {
  std::string names;
  for (const Module& m : modules_) names += (names.empty() ? "" : ", ") + m.name;
  return names.empty() ? "none" : names;
}

void ControllerRuntime::apply(const std::string& text) {
  const RuntimeCommand c = parse_runtime_command(text);
  Controller& controller = assembled_.controller;
  using K = RuntimeCommand::Kind;
  switch (c.kind) {
    case K::Enable:
    case K::Disable:
    case K::Toggle: {
      Module& m = module(c.module);
      if (!m.present) throw std::invalid_argument("module '" + m.name + "' is removed: 'add " + m.name + "' puts it back");
      const bool on = c.kind == K::Toggle ? !m.enabled : c.kind == K::Enable;
      controller.set_enabled(m.name, on);
      m.enabled = on;
      m.off_because = on ? "" : "command";
      note("module " + m.name + (on ? " enabled" : " disabled"));
      break;
    }
    case K::Remove: {
      Module& m = module(c.module);
      if (!m.present) throw std::invalid_argument("module '" + m.name + "' is already removed");
      controller.remove_module(m.name);
      m.present = false;
      m.off_because = "removed";
      note("module " + m.name + " removed");
      break;
    }
    case K::Add: {
      Module& m = module(c.module);
      if (m.present) throw std::invalid_argument("module '" + m.name + "' is already in");
      controller.add_module(m.name, m.behaviour, m.weights, m.params);
      controller.set_activation(m.name, m.activation);
      m.present = m.enabled = true;
      m.off_because.clear();
      note("module " + m.name + " added back");
      break;
    }
    case K::Activate:
    case K::Deactivate: {
      Module& m = module(c.module);
      m.activation = c.kind == K::Activate ? c.value : 0.0;
      if (m.present) controller.set_activation(m.name, m.activation);
      note("module " + m.name + " activation " + std::to_string(m.activation));
      break;
    }
    case K::Heading:
    case K::Turn:
    case K::HeadingOff:
    case K::HeadingFollow:
      if (c.kind == K::Heading) heading_.heading(c.value);
      if (c.kind == K::Turn) heading_.turn(c.value, last_yaw_);
      if (c.kind == K::HeadingOff) heading_.off();
      if (c.kind == K::HeadingFollow) heading_.follow();
      note(std::string("heading: the ") + source_name(heading_.source()) + "'s (" + text + ")");
      break;
    case K::Pause:
      if (state_ != State::Stopping && state_ != State::Stopped) {
        state_ = State::Paused;
        note("paused: the neutral stance");
      }
      break;
    case K::Resume:
      if (state_ == State::Paused) {
        state_ = started_s_ < 0 ? (limiter_.started() ? State::Ramping : State::Waiting) : State::Running;
        note("resumed");
      }
      break;
    case K::TogglePause: apply(state_ == State::Paused ? "resume" : "pause"); break;
    case K::Stop:
      if (state_ != State::Stopped && state_ != State::Stopping) {
        state_ = State::Stopping;
        stop_started_s_ = last_now_s_;
        note("stopping: the neutral stance, then the end");
      }
      break;
  }
}

void ControllerRuntime::note(const std::string& what) {
  const std::string line = "at " + seconds_text(controller_time_s_) + " (" + wall_text() + "): " + what;
  events_log_.push_back(line);
  log_(line);
}

const std::string& ControllerRuntime::label(const std::string& sensor) const { return labels_.at(sensor); }

std::optional<std::string> ControllerRuntime::hold_reason(const SensorSnapshot& s, double now_s) const {
  for (const std::string& sensor : options_.required_sensors) {
    const SensorVerdict v = judge(watchdog_, sensor, label(sensor), s, now_s);
    if (!v.fresh()) return v.reason;
  }
  // Targets sent to nobody would walk nothing while the status said "running".
  if (!link_.targets_taken()) return "no subscriber on " + link_.topic("joint_targets");
  return std::nullopt;
}

void ControllerRuntime::wait_for(const std::string& why) {
  if (why != wait_why_) log_(std::string(state_name(state_)) + ": " + why);
  wait_why_ = why;
}

void ControllerRuntime::prepare(const SensorSnapshot& s, double now_s, std::optional<std::string> why) {
  if (state_ == State::Waiting) {
    if (!why && options_.wait_joint_states && s.joints.count == 0) why = label("joint_states") + " never heard from";
    if (!why) {
      // Each topic connects on its own: the modules' sensors get a moment to speak too.
      if (first_heard_s_ < 0) first_heard_s_ = now_s;
      if (!module_sensors_heard(s) && now_s - first_heard_s_ < kStartGrace_s) why = "the modules' sensors";
    }
    if (why) return wait_for(*why);
    limiter_.start(options_.wait_joint_states ? s.joints.value : stance_);
    state_ = State::Ramping;
    char text[96];
    std::snprintf(text, sizeof text, "at %.1f rad/s", limiter_.max_step() / period_s_);
    note(std::string(options_.wait_joint_states ? "ramping from the measured joints to the neutral stance "
                                                : "starting from the neutral stance (no joint states) ") +
         text);
  }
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
  disable_modules_without_sensors(s, now_s);
  while (next_event_ < schedule_.size() && schedule_[next_event_].time_s <= controller_time_s_ + 1e-9) {
    const sim::ModuleEvent& e = schedule_[next_event_++];
    Module& m = module(e.module);
    m.activation = e.action == sim::ModuleEvent::Action::Activate ? 1.0 : 0.0;
    if (m.present) assembled_.controller.set_activation(m.name, m.activation);
  }
  const JointTargets& targets = assembled_.controller.step(frame_from(s));
  robot_.to_sim(targets, q_);
  controller_time_s_ += period_s_;
  ++controller_steps_;
}

bool ControllerRuntime::module_sensors_heard(const SensorSnapshot& s) const {
  for (const Module& m : modules_)
    if (m.present && m.enabled && m.behaviour)
      for (const std::string& sensor : m.behaviour->sensors)
        if (heard(sensor, s) == 0) return false;
  return true;
}

void ControllerRuntime::disable_modules_without_sensors(const SensorSnapshot& s, double now_s) {
  for (Module& m : modules_) {
    if (!m.present || !m.enabled || !m.behaviour) continue;
    for (const std::string& sensor : m.behaviour->sensors) {
      const SensorVerdict v = judge(module_watchdog_, sensor, label(sensor), s, now_s);
      if (v.fresh()) continue;
      assembled_.controller.set_enabled(m.name, false);
      m.enabled = false;
      m.off_because = v.reason;
      note("module " + m.name + " disabled: " + v.reason + " ('enable " + m.name + "' when it is back)");
      break;
    }
  }
}

SensorFrame ControllerRuntime::frame_from(const SensorSnapshot& s) {
  SensorFrame f{};
  f.time_s = controller_time_s_;
  f.leg_count = static_cast<uint32_t>(robot_.leg_count());
  const Attitude a = attitude_of(s.imu.value.orientation.normalized().toRotationMatrix());
  f.roll = a.roll;
  f.pitch = a.pitch;
  f.yaw = unwrap_(a.yaw);
  last_yaw_ = a.yaw;
  const std::optional<double> target = heading_.target(a.yaw);
  heading_error_.reset();
  if (target) {
    f.has_target = 1;
    f.heading_error = *(heading_error_ = heading_error(a.yaw, *target));
  }
  const double cutoff = robot_.optic_cutoff;
  const bool range_fresh = judge(watchdog_, "range", label("range"), s, last_now_s_).fresh();
  f.optic_hit = range_fresh && std::isfinite(s.range.value) && s.range.value < cutoff ? 1 : 0;
  f.optic_distance = f.optic_hit ? s.range.value : cutoff;
  return f;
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
  std::vector<std::string>& commands = commands_;
  commands.clear();
  // The terminal's commands; when its thread holds them just now, they wait for the next step.
  if (std::unique_lock<std::mutex> lock(posted_mutex_, std::try_to_lock); lock.owns_lock()) commands.swap(posted_);
  for (std::string& c : link_.take_commands()) commands.push_back(std::move(c));
  link_.read_sensors(snapshot_);
  const SensorSnapshot& s = snapshot_;
  if (s.joy.count != joy_count_) {
    joy_count_ = s.joy.count;
    for (const std::string& c : joystick_.pressed(s.joy.value)) commands.push_back(c);
    heading_.joystick(joystick_.steering(s.joy.value));
  }
  if (s.heading.count != heading_count_) {
    heading_count_ = s.heading.count;
    heading_.topic(std::isfinite(s.heading.value) ? std::optional<double>(s.heading.value) : std::nullopt);
  }
  bool changed = !commands.empty();
  for (const std::string& c : commands) {
    try {
      apply(c);
    } catch (const std::invalid_argument& e) {
      log_("command '" + c + "': " + e.what());
    }
  }

  if (state_ == State::Stopping || state_ == State::Paused) {
    send_stance();
    if (state_ == State::Stopping && (!limiter_.started() || limiter_.reached(stance_))) state_ = State::Stopped;
    publish_status(changed || state_ != before);
    return;
  }
  const std::optional<std::string> why = hold_reason(s, now_s);
  if (state_ == State::Waiting || state_ == State::Ramping) {
    prepare(s, now_s, why);
    publish_status(changed || state_ != before);
    return;
  }
  if (why) {
    if (state_ != State::Holding) {
      ++holds_;
      note("holding the neutral stance: " + *why);
      state_ = State::Holding;
    }
    hold_why_ = *why;
    send_stance();
    publish_status(changed || state_ != before);
    return;
  }
  if (state_ == State::Holding) note("the hold is over (" + hold_why_ + "): the controller runs on");
  state_ = State::Running;
  hold_why_.clear();
  advance_controller(s, now_s);
  send(q_);
  if (options_.seconds > 0 && now_s - started_s_ >= options_.seconds - 1e-9) apply("stop");
  publish_status(changed || state_ != before);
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
  s.deadline_misses = misses_;
  s.holds = holds_;
  if (state_ == State::Holding) s.hold_reason = hold_why_;
  else s.hold_reason.clear();
  if (state_ == State::Waiting || state_ == State::Ramping) s.waiting_for = wait_why_;
  else s.waiting_for.clear();
  s.heading_error_deg.reset();
  if (heading_error_) s.heading_error_deg = *heading_error_ * kRad;
  s.heading_source = source_name(heading_.source());
  s.modules.resize(modules_.size());
  for (size_t i = 0; i < modules_.size(); ++i) {
    const Module& m = modules_[i];
    ModuleStatus& out = s.modules[i];
    out.name = m.name;
    out.present = m.present;
    out.enabled = m.enabled;
    out.activation = m.activation;
    out.off_because = m.off_because;
  }
}

void ControllerRuntime::run(const std::function<bool()>& keep_going, const std::function<void()>& tick) {
  double last_tick = monotonic_now_s();
  int64_t steps_at_tick = steps_;
  auto maybe_tick = [&] {
    const double now = monotonic_now_s();
    if (now < last_tick + 1.0) return;
    rate_hz_ = double(steps_ - steps_at_tick) / (now - last_tick);
    last_tick = now;
    steps_at_tick = steps_;
    tick();
  };
  bool stop_posted = false;
  auto check_stop = [&] {
    if (!stop_posted && !keep_going()) {
      post("stop");
      stop_posted = true;
    }
  };
  // The hand-over polls on the wall clock: a simulator's clock may wait for the controller's start.
  auto preparing = [&] { return state_ == State::Waiting || state_ == State::Ramping; };
  while (preparing() && link_.ok()) {
    check_stop();
    step(link_.now_s());
    if (preparing()) monotonic_sleep_until(monotonic_now_s() + period_s_);
    maybe_tick();
  }
  double next = link_.now_s() + period_s_;
  while (state_ != State::Stopped && link_.ok()) {
    check_stop();
    if (!link_.sleep_until(next)) {
      log_("at " + seconds_text(controller_time_s_) + ": the link closed or its clock stopped: the runtime ends");
      break;
    }
    const double woke = link_.now_s();
    const double began = monotonic_now_s();
    step(woke);
    const double spent = monotonic_now_s() - began;
    lateness_.add(woke - next);
    compute_.add(spent);
    if (woke - next + spent > period_s_) ++misses_;
    next += period_s_;
    // Far behind (a stall): the periods slept through are misses, not steps to race through.
    const double behind = std::floor((link_.now_s() - next) / period_s_);
    if (behind >= 1) {
      misses_ += static_cast<int64_t>(behind);
      next += behind * period_s_;
    }
    maybe_tick();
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
  std::string on, off;
  for (const Module& m : modules_) {
    std::string& list = m.present && m.enabled ? on : off;
    list += (list.empty() ? "" : " ") + m.name;
  }
  char text[256];
  std::snprintf(text, sizeof text, "t %7.1f s | %5.1f Hz | %-8s | misses %lld | modules %s%s%s | heading error %s",
                controller_time_s_, rate_hz_, state_name(state_), static_cast<long long>(misses_),
                on.empty() ? "-" : on.c_str(),
                off.empty() ? "" : " (off: ", off.empty() ? "" : (off + ")").c_str(),
                heading_error_ ? (std::to_string(std::lround(*heading_error_ * kRad)) + " deg").c_str() : "-");
  std::string line = text;
  if (state_ == State::Holding) line += " | " + hold_why_;
  if (!wait_why_.empty() && (state_ == State::Waiting || state_ == State::Ramping)) line += " | " + wait_why_;
  return line;
}

std::string ControllerRuntime::summary_json() const {
  auto percentiles = [](const TimingStats& t) {
    return nlohmann::json{{"p50_ms", t.percentile(50) * 1e3}, {"p99_ms", t.percentile(99) * 1e3}, {"max_ms", t.max() * 1e3}};
  };
  nlohmann::json j = nlohmann::json::parse(status_json());
  j["rate_hz"] = 1.0 / period_s_;
  j["controller_steps"] = controller_steps_;
  j["timed_steps"] = lateness_.count();
  j["lateness"] = percentiles(lateness_);
  j["compute"] = percentiles(compute_);
  j["events"] = events_log_;
  return j.dump(2);
}

std::string ControllerRuntime::summary() const {
  char text[512];
  std::snprintf(text, sizeof text,
                "ran %.2f s of controller time in %lld steps at %.1f Hz: %lld deadline misses, %lld holds\n"
                "wake-up lateness  p50 %.3f ms  p99 %.3f ms  max %.3f ms\n"
                "compute per step  p50 %.3f ms  p99 %.3f ms  max %.3f ms\n",
                controller_time_s_, static_cast<long long>(steps_), 1.0 / period_s_, static_cast<long long>(misses_),
                static_cast<long long>(holds_), lateness_.percentile(50) * 1e3, lateness_.percentile(99) * 1e3,
                lateness_.max() * 1e3, compute_.percentile(50) * 1e3, compute_.percentile(99) * 1e3,
                compute_.max() * 1e3);
  std::string out = text;
  for (const std::string& e : events_log_) out += "  " + e + "\n";
  return out;
}

}  // namespace locomod::deploy
