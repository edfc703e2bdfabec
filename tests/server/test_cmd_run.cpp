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
// `locomod run weights/morf/primitive.json` against it; both must end by themselves.
struct HilSession {
  nlohmann::json sim, run;
  std::string log;
  HilSession(const test::TempDir& dir, const std::string& scene, double seconds, std::vector<std::string> sim_args,
             std::vector<std::string> run_args = {}) {
    test::RosMaster master(dir.path() + "/master.log");
    log = dir.path() + "/hil.log";
    std::vector<std::string> s = {"sim-robot", "--scene", scene, "--seed", "101", "--seconds", std::to_string(seconds),
                                  "--run-on", "--stop-runtime", "--ros-master", master.uri(), "--out",
                                  dir.path() + "/sim.json"};
    s.insert(s.end(), sim_args.begin(), sim_args.end());
    test::Child sim_robot(s, log);
    // --realtime as on a robot: the suite runs beside this session (where SCHED_FIFO is refused,
    // the run says so and goes on).
    std::vector<std::string> r = {"run", source_file("weights/morf/primitive.json"), "--seed", "101", "--ros-master",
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
  CHECK(has_event(hil.run, "holding the neutral stance: imu silent"));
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
  CHECK(has_event(hil.run, "holding the neutral stance: imu message carries NaN"));
  CHECK_THAT(test::read_text(hil.log), Catch::Contains("sensors back: the controller runs on"));
  CHECK(hil.run["state"] == "stopped");
}
