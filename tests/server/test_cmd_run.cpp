#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "evaluation_test_support.h"
#include "process_support.h"
#include "ros_test_support.h"

using namespace locomod;

namespace {

std::string source_file(const std::string& path) { return std::string(LOCOMOD_TEST_SOURCE_DIR) + "/" + path; }

nlohmann::json json_file(const std::string& path) { return nlohmann::json::parse(test::read_text(path)); }

// One hardware-in-the-loop session over a private master: sim-robot in `scene` for `seconds`,
// `locomod run CONTROLLER` against it (weights/morf/primitive.json); both must end by themselves.
struct HilSession {
  nlohmann::json sim, run;
  std::string log;
  HilSession(const test::TempDir& dir, const std::string& scene, double seconds, std::vector<std::string> sim_args,
             std::vector<std::string> run_args = {},
             const std::string& controller = source_file("weights/morf/primitive.json")) {
    test::RosMaster master(dir.path() + "/master.log");
    log = dir.path() + "/hil.log";
    // --realtime for the simulator too: a robot's sensors are not late because a build runs beside it.
    std::vector<std::string> s = {"sim-robot", "--scene", scene, "--seed", "101", "--seconds", std::to_string(seconds),
                                  "--run-on", "--stop-runtime", "--realtime", "--ros-master", master.uri(), "--out",
                                  dir.path() + "/sim.json"};
    s.insert(s.end(), sim_args.begin(), sim_args.end());
    test::Child sim_robot(s, log);
    // --realtime as on a robot: the suite runs beside this session (where SCHED_FIFO is refused,
    // the run says so and goes on).
    std::vector<std::string> r = {"run", controller, "--seed", "101", "--ros-master",
                                  master.uri(), "--quiet", "--no-keys", "--realtime", "--summary",
                                  dir.path() + "/run.json"};
    r.insert(r.end(), run_args.begin(), run_args.end());
    const int run_exit = test::run_locomod(r, log, std::chrono::milliseconds(int(seconds * 1000) + 30000));
    INFO(test::read_text(log));
    REQUIRE(run_exit == 0);
    REQUIRE(sim_robot.wait_exit(std::chrono::milliseconds(10000)) == 0);
    sim = json_file(dir.path() + "/sim.json");
    run = json_file(dir.path() + "/run.json");
  }
};

bool has_event(const nlohmann::json& run, const std::string& part) {
  for (const auto& e : run["events"])
    if (e.get<std::string>().find(part) != std::string::npos) return true;
  return false;
}

/// Whether `part` appears in the file `log` within `seconds`.
bool logged_within(const std::string& log, const std::string& part, int seconds) {
  return test::eventually([&] { return test::read_text(log).find(part) != std::string::npos; },
                          std::chrono::seconds(seconds));
}

#define SKIP_WITHOUT_ROS()                                                                                         \
  if (!test::have_ros()) {                                                                                         \
    WARN("skipped: this build has no ROS bridge or rosmaster is not on PATH (scripts/install-deps.sh installs ROS)"); \
    return;                                                                                                        \
  }

}  // namespace

TEST_CASE("locomod run names the bridges there are", "[cmd_run]") {
  test::TempDir dir("cmd-run-bridge");
  const std::string log = dir.path() + "/run.log";
  CHECK(test::run_locomod({"run", source_file("weights/morf/primitive.json"), "--bridge", "serial"}, log) != 0);
  CHECK_THAT(test::read_text(log), Catch::Contains("--bridge 'serial': the bridges are: ros"));
}

TEST_CASE("hardware in the loop on sim time: MORF walks the primitive course through ROS as in-process, 3 times "
          "faster than real time, and takes the fallback path when the obstacle module is disabled online",
          "[cmd_run]") {
  if (!test::have_ros()) {
    WARN("skipped: this build has no ROS bridge or rosmaster is not on PATH (scripts/install-deps.sh installs ROS)");
    return;
  }
  test::TempDir dir("cmd-run-hil");
  HilSession hil(dir, "primitive_course", 6, {"--at", "4:disable obstacle", "--speed", "3"}, {"--use-sim-time"});
  const nlohmann::json& sim = hil.sim;
  CHECK(sim["failure"] == "");
  CHECK(sim["steps"] == 360);
  // Nearly every control step brought new targets (two processes, two clocks; the suite's other
  // tests load both cores meanwhile, and a runtime woken late skips the steps it slept through).
  CHECK(sim["targets_received"].get<int>() >= 0.9 * 360);
  CHECK(sim["path"] == "fallback for obstacle");
  CHECK(hil.run["state"] == "stopped");
  CHECK(hil.run["holds"] == 0);
  CHECK(has_event(hil.run, "module obstacle disabled"));

  // The same 6 s in-process: it walked on as far, give or take (not bit for bit: messages take
  // their time, and the course's uneven ground makes small differences grow).
  const std::string log = dir.path() + "/rollout.log";
  REQUIRE(test::run_locomod({"rollout", "--scene", "primitive_course", "--controller",
                             source_file("weights/morf/primitive.json"), "--seed", "101", "--seconds", "6",
                             "--remove-module", "obstacle@4", "--json"},
                            log) == 0);
  const std::string text = test::read_text(log);
  const nlohmann::json inproc = nlohmann::json::parse(text.substr(text.rfind("\n{") + 1));
  CHECK(sim["distance_m"].get<double>() >= 0.5 * inproc["distance_m"].get<double>());
  CHECK(sim["fell"] == false);
}

TEST_CASE("hardware in the loop: when the sensor topics stop, the runtime holds the stance within 2 control "
          "periods",
          "[cmd_run]") {
  if (!test::have_ros()) {
    WARN("skipped: this build has no ROS bridge or rosmaster is not on PATH (scripts/install-deps.sh installs ROS)");
    return;
  }
  test::TempDir dir("cmd-run-silent");
  HilSession hil(dir, "base", 3, {"--fault", "silent@2"});
  INFO(hil.sim.dump());
  REQUIRE(hil.sim["hold_after_fault_s"].is_number());
  // Seen from the robot: from the first message that did not come to the arrival of the first
  // status that says "holding": at most 2 periods of 1/60 s, and the status message's way.
  CHECK(hil.sim["hold_after_fault_s"].get<double>() <= 2.0 / 60 + 0.005);
  CHECK(hil.run["holds"] == 1);
  CHECK(has_event(hil.run, "holding the neutral stance: imu on /camera/odom/sample silent"));
  CHECK(hil.run["state"] == "stopped");
}

TEST_CASE("hardware in the loop: NaN in the IMU's messages holds the stance, is reported, and the walk goes on",
          "[cmd_run]") {
  if (!test::have_ros()) {
    WARN("skipped: this build has no ROS bridge or rosmaster is not on PATH (scripts/install-deps.sh installs ROS)");
    return;
  }
  test::TempDir dir("cmd-run-nan");
  HilSession hil(dir, "base", 3.5, {"--fault", "imu-nan@2:2.3"});
  CHECK(hil.sim["failure"] == "");
  CHECK(hil.run["holds"] == 1);
  CHECK(has_event(hil.run, "holding the neutral stance: imu on /camera/odom/sample message carries NaN"));
  CHECK(has_event(hil.run, "the hold is over (imu on /camera/odom/sample message carries NaN): the controller runs on"));
  CHECK(hil.run["state"] == "stopped");
}

TEST_CASE("hardware in the loop: the runtime ramps from the hanging robot's measured joints to the stance before "
          "the controller's first step",
          "[cmd_run]") {
  SKIP_WITHOUT_ROS();
  test::TempDir dir("cmd-run-ramp");
  HilSession hil(dir, "base", 2, {});
  CHECK(hil.sim["failure"] == "");
  CHECK(hil.sim["fell"] == false);
  CHECK(has_event(hil.run, "ramping from the measured joints to the neutral stance at 1.8 rad/s"));
  CHECK(has_event(hil.run, "in the controller's first targets, sensors live: the controller starts"));
  // The hanging robot's joints are straight (0): the stance is most of a second away at 1.8 rad/s,
  // and none of it is controller time.
  CHECK(hil.run["steps"].get<int>() - hil.run["controller_steps"].get<int>() >= 20);
  CHECK(hil.run["state"] == "stopped");
}

TEST_CASE("locomod run refuses a controller learned on another robot before it connects, and runs it with "
          "--allow-other-robot",
          "[cmd_run]") {
  test::TempDir dir("cmd-run-foreign");
  const std::string log = dir.path() + "/run.log";
  const std::string quad = source_file("weights/quad/base.json");
  CHECK(test::run_locomod({"run", quad, "--robot", "morf", "--ros-master", "http://127.0.0.1:1", "--no-keys"}, log) != 0);
  CHECK_THAT(test::read_text(log), Catch::Contains("refusing to run on robot 'morf' weight sets learned on another "
                                                   "robot: " + quad + " (base, learned on 'quad')"));
  CHECK_THAT(test::read_text(log), !Catch::Contains("no ROS master"));  // refused before connecting
  SKIP_WITHOUT_ROS();
  HilSession hil(dir, "base", 2, {}, {"--allow-other-robot"}, quad);
  CHECK(hil.run["state"] == "stopped");
  CHECK(hil.run["controller_steps"].get<int>() >= 100);
  CHECK(hil.sim["targets_received"].get<int>() >= 100);
}

TEST_CASE("hardware in the loop: with nobody on the targets topic the runtime waits and says which topic",
          "[cmd_run]") {
  SKIP_WITHOUT_ROS();
  test::TempDir dir("cmd-run-nobody");
  test::RosMaster master(dir.path() + "/master.log");
  const std::string log = dir.path() + "/hil.log";
  test::Child sim_robot({"sim-robot", "--scene", "base", "--seconds", "2", "--wait", "60", "--ros-master", master.uri()},
                        log);
  test::Child run({"run", source_file("weights/morf/primitive.json"), "--ros-master", master.uri(), "--no-keys",
                   "--topic", "joint_targets=/nobody/targets", "--summary", dir.path() + "/run.json"},
                  log);
  INFO(test::read_text(log));
  CHECK(logged_within(log, "waiting: no subscriber on /nobody/targets", 30));
  CHECK(run.stop(SIGINT) == 0);
  const nlohmann::json summary = json_file(dir.path() + "/run.json");
  CHECK(summary["controller_steps"] == 0);
  CHECK(summary["state"] == "stopped");
}

TEST_CASE("hardware in the loop: an operator's heading overrides sim-robot's heading topic until 'heading follow'",
          "[cmd_run]") {
  SKIP_WITHOUT_ROS();
  test::TempDir dir("cmd-run-heading");
  HilSession hil(dir, "base", 3, {"--at", "1:turn 90", "--at", "2:heading follow"});
  INFO(hil.run.dump());
  CHECK(has_event(hil.run, "heading: the operator's"));
  CHECK(has_event(hil.run, "heading: the topic's (heading follow)"));
  CHECK(hil.run["heading_source"] == "topic");
  // The status sim-robot saw while the operator's held: logged by the runtime's status line.
  CHECK(hil.sim["failure"] == "");
}

TEST_CASE("hardware in the loop: a restarted rosmaster is noticed and the topics registered again, so a node "
          "started afterwards reaches the runtime",
          "[cmd_run]") {
  SKIP_WITHOUT_ROS();
  test::TempDir dir("cmd-run-master");
  test::RosMaster master(dir.path() + "/master.log");
  const std::string log = dir.path() + "/hil.log";
  // Stopped by the test once the command arrived: a master restart and a rostopic start-up take
  // however long a loaded machine makes them, so no simulated time is long enough for sure.
  test::Child sim_robot({"sim-robot", "--scene", "base", "--seconds", "600", "--run-on", "--stop-runtime",
                         "--ros-master", master.uri()},
                        log);
  test::Child run({"run", source_file("weights/morf/primitive.json"), "--ros-master", master.uri(), "--no-keys",
                   "--quiet", "--summary", dir.path() + "/run.json"},
                  log);
  INFO(test::read_text(log));
  REQUIRE(logged_within(log, "the controller starts", 30));
  master.restart();
  REQUIRE(logged_within(log, "was restarted: this node's topics are registered again", 10));
  // A command node started after the restart (as a joystick node would be) finds the runtime.
  setenv("ROS_MASTER_URI", master.uri().c_str(), 1);
  test::Child pub("rostopic", {"pub", "-1", "/locomod/command", "std_msgs/String", "data: 'disable obstacle'"},
                  dir.path() + "/pub.log");
  CHECK(logged_within(log, "module obstacle disabled", 60));
  CHECK(sim_robot.stop(SIGINT) == 0);
  CHECK(run.wait_exit(std::chrono::milliseconds(10000)) == 0);
  const nlohmann::json summary = json_file(dir.path() + "/run.json");
  CHECK(summary["state"] == "stopped");
}

TEST_CASE("hardware in the loop: sim-robot takes each kind of targets, and the attitude from an IMU as from "
          "odometry",
          "[cmd_run]") {
  SKIP_WITHOUT_ROS();
  // robots/morf.json sends float64_array targets and reads the T265's odometry; the others by flag.
  for (const std::vector<std::string> kinds :
       {std::vector<std::string>{"--output", "joint_state", "--attitude", "imu"}, {"--output", "trajectory"}, {}}) {
    test::TempDir dir("cmd-run-output");
    HilSession hil(dir, "base", 2, kinds, kinds);
    INFO(hil.sim.dump());
    CHECK(hil.sim["failure"] == "");
    CHECK(hil.sim["fell"] == false);
    // Taken, not timed: on a loaded machine a late sensor message may make the runtime hold the
    // stance for a while (the watchdog's job), so half of the 2 s of targets is the bar.
    CHECK(hil.sim["targets_received"].get<int>() >= 60);
    CHECK(hil.run["state"] == "stopped");
  }
}
