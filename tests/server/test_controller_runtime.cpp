#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <new>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/home.h"
#include "deploy_test_support.h"
#include "server/deploy/controller_runtime.h"

using namespace locomod;
using namespace locomod::deploy;

namespace {

const PluginRegistry& plugins() {
  static const PluginRegistry p = PluginRegistry::load_default();
  return p;
}

std::string weights(const std::string& name, const std::string& robot = "morf") {
  return locomod_home() + "/weights/" + robot + "/" + name;
}

struct Session {
  test::FakeRobotLink link;
  std::vector<std::string> log;
  ControllerRuntime runtime;
  Session(const std::string& controller, RuntimeOptions o = {}, const std::string& robot = "morf")
      : runtime(sim::robot_model(robot), read_controller_spec(weights(controller, robot)), plugins(), link, o,
                [this](const std::string& line) { log.push_back(line); }) {}
  double period() const { return runtime.period_s(); }
  static const std::vector<double>& stance() { return sim::robot_model("morf").stance.joints; }
  nlohmann::json status() const { return nlohmann::json::parse(runtime.status_json()); }
  nlohmann::json module_status(const std::string& name) const {
    const nlohmann::json st = status();
    for (const auto& m : st["modules"])
      if (m["name"] == name) return m;
    FAIL("no module " << name);
    return {};
  }
  bool logged(const std::string& part) const {
    for (const std::string& l : log)
      if (l.find(part) != std::string::npos) return true;
    return false;
  }
  /// Sensors (and the measured joints, in the stance) every period at k*T, runtime steps at
  /// k*T + phase*T, from step `from` to `to`.
  void walk(int from, int to, double phase = 0.3, bool imu = true, bool range = true) {
    for (int k = from; k < to; ++k) {
      link.now = k * period();
      if (imu) link.imu();
      if (range) link.range();
      link.joints(stance());
      link.now = (k + phase) * period();
      runtime.step(link.now);
    }
  }
};

double distance(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0;
  for (size_t j = 0; j < a.size(); ++j) d = std::max(d, std::abs(a[j] - b[j]));
  return d;
}

}  // namespace

TEST_CASE("the runtime sends nothing until the IMU speaks, then the stance and the targets a simulated rollout "
          "computes, on every robot",
          "[controller_runtime]") {
  for (const std::string robot_name : {"morf", "quad", "hexa"}) {
    INFO(robot_name);
    RuntimeOptions o;
    o.seed = 7;
    o.max_joint_speed = 100;  // no ramp to see: compare the controller's own targets
    o.wait_joint_states = false;  // the limiter starts from the stance: one step there, then the controller
    Session s("base.json", o, robot_name);
    s.runtime.step(0.0);
    CHECK(s.link.sent.empty());
    CHECK(s.runtime.state() == ControllerRuntime::State::Waiting);
    for (int k = 1; k < 40; ++k) {
      s.link.now = k * s.period();
      s.link.imu();
      s.link.range();
      s.runtime.step(s.link.now);
    }
    REQUIRE(s.link.sent.size() == 39);
    CHECK(s.runtime.state() == ControllerRuntime::State::Running);

    // The same controller as `locomod rollout --seed 7` builds it, stepped by hand.
    const sim::RobotModel& robot = sim::robot_model(robot_name);
    AssembledController a =
        make_controller(read_controller_spec(weights("base.json", robot_name)), plugins(), robot.layout);
    std::mt19937_64 rng(7);
    a.controller.reset(300 + std::uniform_int_distribution<int>(1, 300)(rng));
    std::vector<double> q;
    CHECK(s.link.sent[0] == robot.stance.joints);
    for (size_t k = 0; k + 1 < s.link.sent.size(); ++k) {
      SensorFrame f{};
      f.time_s = k * s.period();
      robot.to_sim(a.controller.step(f), q);
      INFO("step " << k);
      REQUIRE(s.link.sent[k + 1] == q);
    }
  }
}

TEST_CASE("sensors that stop put the robot in its neutral stance within 2 control periods, frozen",
          "[controller_runtime]") {
  for (double phase : {0.0, 0.3, 0.6, 0.95}) {
    Session s("primitive.json");
    s.walk(0, 120, phase);
    REQUIRE(s.runtime.state() == ControllerRuntime::State::Running);
    const int64_t steps_before = s.runtime.controller_steps();
    const double first_missing = 120 * s.period();  // the message of step 120 never comes
    const size_t sent_before = s.link.sent.size();
    s.walk(120, 180, phase, /*imu=*/false, /*range=*/false);
    INFO("phase " << phase);
    CHECK(s.runtime.state() == ControllerRuntime::State::Holding);
    CHECK(s.logged("holding the neutral stance: imu on /robot/imu silent"));
    // The first step that holds: the controller stops there.
    const int64_t ran = s.runtime.controller_steps() - steps_before;
    const double held_at = s.link.sent_at[sent_before + size_t(ran)];
    CHECK(held_at - first_missing <= 2 * s.period() + 1e-12);
    // From then on every target moves toward the stance, at most the set-point limit per step.
    const std::vector<double>& stance = sim::robot_model("morf").stance.joints;
    for (size_t i = sent_before + size_t(ran) + 1; i < s.link.sent.size(); ++i) {
      CHECK(distance(s.link.sent[i], stance) <= distance(s.link.sent[i - 1], stance) + 1e-12);
      CHECK(distance(s.link.sent[i], s.link.sent[i - 1]) <= 1.8 * s.period() + 1e-12);
    }
    CHECK(distance(s.link.sent.back(), stance) < 1e-9);  // a second is enough to get there
  }
}

TEST_CASE("NaN in an IMU message holds the stance and says why, and good messages let it walk on",
          "[controller_runtime]") {
  Session s("primitive.json");
  s.walk(0, 60);
  s.link.now = 60 * s.period();
  s.link.imu(0, /*nan=*/true);
  s.link.range();
  s.runtime.step(s.link.now + 0.3 * s.period());
  CHECK(s.runtime.state() == ControllerRuntime::State::Holding);
  CHECK(s.status()["hold_reason"] == "imu on /robot/imu message carries NaN");
  CHECK(s.logged("imu message carries NaN"));
  for (double v : s.link.sent.back()) CHECK(std::isfinite(v));
  s.walk(61, 70);
  CHECK(s.runtime.state() == ControllerRuntime::State::Running);
  CHECK(s.runtime.holds() == 1);
  CHECK(s.logged("the hold is over (imu on /robot/imu message carries NaN): the controller runs on"));
}

TEST_CASE("a module whose sensor falls silent is disabled with a message, and the others walk on",
          "[controller_runtime]") {
  Session s("primitive.json");
  s.walk(0, 60);
  CHECK(s.module_status("obstacle")["enabled"] == true);
  s.walk(60, 66, 0.3, /*imu=*/true, /*range=*/false);
  CHECK(s.module_status("obstacle")["enabled"] == true);  // a few late messages are no fault
  s.walk(66, 72, 0.3, /*imu=*/true, /*range=*/false);     // 10 periods: it is one
  CHECK(s.runtime.state() == ControllerRuntime::State::Running);
  CHECK(s.module_status("obstacle")["enabled"] == false);
  CHECK(s.module_status("obstacle")["off_because"].get<std::string>().find("range on /robot/range silent") != std::string::npos);
  CHECK(s.module_status("posture")["enabled"] == true);
  CHECK(s.module_status("direction")["enabled"] == true);
  CHECK(s.logged("module obstacle disabled: range on /robot/range silent"));
  // It stays off when the sensor is back: a fault wants a person to look.
  s.walk(72, 80);
  CHECK(s.module_status("obstacle")["enabled"] == false);
  s.link.commands = {"enable obstacle"};
  s.walk(80, 81);
  CHECK(s.module_status("obstacle")["enabled"] == true);
}

TEST_CASE("the controller starts once every module's sensor spoke, or 2 s after the IMU without it",
          "[controller_runtime]") {
  Session late("primitive.json");
  late.walk(0, 30, 0.3, /*imu=*/true, /*range=*/false);
  CHECK(late.runtime.state() == ControllerRuntime::State::Waiting);
  late.walk(30, 31);  // the range topic connected half a second after the IMU's
  CHECK(late.runtime.state() == ControllerRuntime::State::Ramping);  // to the controller's first targets
  late.walk(31, 60);
  CHECK(late.runtime.state() == ControllerRuntime::State::Running);
  CHECK(late.module_status("obstacle")["enabled"] == true);

  Session never("primitive.json");
  never.walk(0, 119, 0.3, /*imu=*/true, /*range=*/false);
  CHECK(never.runtime.state() == ControllerRuntime::State::Waiting);
  never.walk(119, 160, 0.3, /*imu=*/true, /*range=*/false);
  CHECK(never.runtime.state() == ControllerRuntime::State::Running);
  CHECK(never.module_status("obstacle")["enabled"] == false);
  CHECK(never.logged("module obstacle disabled: range on /robot/range never heard from"));
}

TEST_CASE("online commands switch, remove and re-add modules, steer, pause and stop", "[controller_runtime]") {
  Session s("primitive.json");
  s.walk(0, 30);
  s.link.commands = {"disable posture", "remove obstacle", "heading 90", "no such command", "enable nothing"};
  s.walk(30, 31);
  CHECK(s.module_status("posture")["enabled"] == false);
  CHECK(s.module_status("obstacle")["present"] == false);
  CHECK(s.status()["heading_error_deg"].get<double>() == Approx(-90));
  CHECK(s.logged("unknown command 'no such command'"));
  CHECK(s.logged("no module 'nothing'"));
  s.runtime.post("add obstacle");
  s.runtime.post("toggle posture");
  s.runtime.post("heading off");
  s.walk(31, 32);
  CHECK(s.module_status("obstacle")["present"] == true);
  CHECK(s.module_status("posture")["enabled"] == true);
  CHECK(s.status()["heading_error_deg"].is_null());

  s.runtime.post("pause");
  const int64_t ran = s.runtime.controller_steps();
  s.walk(32, 40);
  CHECK(s.runtime.state() == ControllerRuntime::State::Paused);
  CHECK(s.runtime.controller_steps() == ran);
  s.runtime.post("resume");
  s.walk(40, 41);
  CHECK(s.runtime.state() == ControllerRuntime::State::Running);
  CHECK(s.runtime.controller_steps() == ran + 1);

  s.runtime.post("stop");
  s.walk(41, 200);
  CHECK(s.runtime.state() == ControllerRuntime::State::Stopped);
  CHECK(distance(s.link.sent.back(), sim::robot_model("morf").stance.joints) < 1e-9);
}

TEST_CASE("the joystick steers the heading and its buttons toggle modules once per press", "[controller_runtime]") {
  Session s("primitive.json");
  s.walk(0, 40);  // the hand-over: to the stance, then to the first targets
  auto joy = [&](float axis, int button0) {
    s.link.snapshot.joy.value.axes = {axis};
    s.link.snapshot.joy.value.buttons = {button0};
    s.link.snapshot.joy.received_s = s.link.now;
    ++s.link.snapshot.joy.count;
  };
  joy(0.5f, 1);  // default mapping: axis 0 steers, button 0 toggles the first module (obstacle)
  s.walk(40, 41);
  CHECK(s.status()["heading_error_deg"].get<double>() == Approx(-45));  // the target 45 deg to the left
  CHECK(s.module_status("obstacle")["enabled"] == false);
  joy(0.5f, 1);  // still held: no second toggle
  s.walk(41, 42);
  CHECK(s.module_status("obstacle")["enabled"] == false);
  joy(0.0f, 0);
  s.walk(42, 43);
  joy(0.0f, 1);
  s.walk(43, 44);
  CHECK(s.module_status("obstacle")["enabled"] == true);
  CHECK(s.status()["heading_error_deg"].is_null());  // centred: no target
}

TEST_CASE("the run loop keeps the controller's period on the link's clock and counts misses", "[controller_runtime]") {
  RuntimeOptions o;
  o.seconds = 2;
  Session s("base.json", o);
  s.link.imu();
  s.link.joints(Session::stance());
  int calls = 0;
  s.runtime.run(
      [&] {
        s.link.imu();  // a sensor message before every step
        return ++calls < 100000;
      },
      [] {});
  CHECK(s.runtime.state() == ControllerRuntime::State::Stopped);
  CHECK(s.runtime.controller_steps() == Approx(2 / s.period()).margin(1));
  CHECK(s.runtime.deadline_misses() == 0);  // the fake clock jumps to each deadline: never late
  CHECK(s.runtime.lateness().max() == 0);
  const nlohmann::json summary = nlohmann::json::parse(s.runtime.summary_json());
  CHECK(summary["state"] == "stopped");
  CHECK(summary["lateness"]["p99_ms"] == 0);
  CHECK_THAT(s.runtime.status_line(), Catch::Contains("Hz | stopped  | misses 0 | modules -"));
  CHECK_THAT(s.runtime.summary(), Catch::Contains("0 deadline misses, 0 holds"));
}

TEST_CASE("the hand-over: the runtime waits for the measured joints naming their topic, ramps from them to the "
          "stance at the speed limit, then starts the controller",
          "[controller_runtime]") {
  Session s("primitive.json");
  const std::vector<double>& stance = Session::stance();
  s.link.imu();
  s.link.range();
  s.runtime.step(0);
  CHECK(s.link.sent.empty());
  CHECK(s.runtime.state() == ControllerRuntime::State::Waiting);
  CHECK(s.status()["waiting_for"] == "joint_states on /robot/joint_states never heard from");
  CHECK(s.logged("waiting: joint_states on /robot/joint_states never heard from"));
  // Hanging with straight legs (all zeros, clamped): a second's ramp to the stance.
  std::vector<double> hanging(stance.size(), 0.0);
  int k = 1;
  for (; k < 200 && s.runtime.state() != ControllerRuntime::State::Running; ++k) {
    s.link.now = k * s.period();
    s.link.imu();
    s.link.range();
    s.link.joints(hanging);
    s.runtime.step(s.link.now);
  }
  REQUIRE(s.runtime.state() == ControllerRuntime::State::Running);
  // One controller step made the first targets, the ramp's end (the robot starts in them, as in a rollout).
  CHECK(s.runtime.controller_steps() == 1);
  REQUIRE(s.link.sent.size() >= 10);
  const double step = 1.8 * s.period();
  CHECK(distance(s.link.sent[0], hanging) <= step + 1e-12);  // from the measured joints, not a jump
  for (size_t i = 1; i < s.link.sent.size(); ++i) CHECK(distance(s.link.sent[i], s.link.sent[i - 1]) <= step + 1e-12);
  CHECK(std::find(s.link.sent.begin(), s.link.sent.end(), stance) != s.link.sent.end());
  CHECK(s.link.sent.back() != stance);
  CHECK(s.logged("ramping from the measured joints to the neutral stance at 1.8 rad/s"));
  CHECK(s.logged("in the neutral stance: ramping to the controller's first targets"));
  CHECK(s.logged("in the controller's first targets, sensors live: the controller starts"));
  s.walk(k, k + 5);
  CHECK(s.runtime.controller_steps() == 6);
}

TEST_CASE("with nobody taking the targets the runtime waits, and holds mid-run, naming the topic",
          "[controller_runtime]") {
  Session s("primitive.json");
  s.link.taken = false;
  s.walk(0, 30);
  CHECK(s.runtime.state() == ControllerRuntime::State::Waiting);
  CHECK(s.link.sent.empty());
  CHECK(s.logged("waiting: no subscriber on /robot/joint_targets"));
  CHECK_THAT(s.runtime.status_line(), Catch::Contains("waiting  | misses 0"));
  s.link.taken = true;
  s.walk(30, 60);
  CHECK(s.runtime.state() == ControllerRuntime::State::Running);
  const int64_t ran = s.runtime.controller_steps();
  s.link.taken = false;
  s.walk(60, 70);
  CHECK(s.runtime.state() == ControllerRuntime::State::Holding);
  CHECK(s.status()["hold_reason"] == "no subscriber on /robot/joint_targets");
  CHECK(s.runtime.controller_steps() == ran);
  s.link.taken = true;
  s.walk(70, 71);
  CHECK(s.runtime.state() == ControllerRuntime::State::Running);
}

TEST_CASE("the heading rule: the topic is followed until an operator speaks, then the operator's heading "
          "holds until 'heading follow'",
          "[controller_runtime]") {
  Session s("primitive.json");
  s.walk(0, 40);  // the hand-over: to the stance, then to the first targets
  auto topic = [&](double deg) {
    s.link.snapshot.heading.value = deg * M_PI / 180;
    s.link.snapshot.heading.received_s = s.link.now;
    ++s.link.snapshot.heading.count;
  };
  topic(30);
  s.walk(40, 41);
  CHECK(s.status()["heading_error_deg"].get<double>() == Approx(-30));
  CHECK(s.status()["heading_source"] == "topic");
  s.runtime.post("turn 90");
  s.walk(41, 42);
  topic(30);  // the topic goes on at its rate: not followed now
  s.walk(42, 50);
  CHECK(s.status()["heading_error_deg"].get<double>() == Approx(-90));
  CHECK(s.status()["heading_source"] == "operator");
  s.runtime.post("heading off");
  topic(30);
  s.walk(50, 51);
  CHECK(s.status()["heading_error_deg"].is_null());  // off means off, whatever the topic says
  s.runtime.post("heading follow");
  s.walk(51, 52);
  CHECK(s.status()["heading_error_deg"].get<double>() == Approx(-30));
  CHECK(s.status()["heading_source"] == "topic");
}

TEST_CASE("a controller learned on another robot is refused unless allowed", "[controller_runtime]") {
  test::FakeRobotLink link;
  const ControllerSpec quad = read_controller_spec(weights("base.json", "quad"));
  auto make = [&](bool allow) {
    RuntimeOptions o;
    o.allow_other_robot = allow;
    ControllerRuntime r(sim::robot_model("morf"), quad, plugins(), link, o, [](const std::string&) {});
  };
  CHECK_THROWS_WITH(make(false), Catch::Contains("learned on 'quad'") && Catch::Contains("--allow-other-robot"));
  CHECK_NOTHROW(make(true));
}

namespace {
// Allocations made by this thread: the global operator new replaced for the test binary, counted
// per thread so that the status reporter's own thread (which may allocate) does not count.
thread_local long this_thread_allocations = 0;
}  // namespace

void* operator new(std::size_t n) {
  ++this_thread_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

TEST_CASE("a control step allocates nothing once running: sensors, controller, limiter, targets and the status "
          "offered to its thread",
          "[controller_runtime]") {
  Session s("primitive.json");
  s.link.record = false;
  s.walk(0, 120);  // warm: the storage the steps reuse has grown to its size
  REQUIRE(s.runtime.state() == ControllerRuntime::State::Running);
  const long before = this_thread_allocations;
  s.walk(120, 360);  // 4 s at 60 Hz, 40 statuses offered
  const long per_240_steps = this_thread_allocations - before;
  CHECK(per_240_steps == 0);
  // The counter counts: a vector's storage is one allocation.
  const long counted = this_thread_allocations;
  std::vector<double> probe(100);
  CHECK(this_thread_allocations == counted + 1);
  CHECK(s.runtime.controller_steps() >= 239);
}
