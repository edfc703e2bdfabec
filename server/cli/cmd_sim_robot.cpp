// `locomod sim-robot`: a scene simulated in real time that speaks a robot's topics, so a whole
// deployment runs with no hardware (docs/deploy.md, "Hardware in the loop").
#include <atomic>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <thread>

#include "core/atomic_file.h"
#include "server/cli/bridges.h"
#include "server/cli/commands.h"
#include "server/cli/option_checks.h"
#include "server/cli/stop_signals.h"
#include "server/deploy/realtime.h"
#include "server/deploy/simulated_robot.h"
#include "sim/robot_model.h"
#include "sim/scene_loader.h"

namespace locomod::cli {
namespace {

struct SimRobotArgs {
  std::string robot = sim::kDefaultRobot;
  std::string scene;
  std::vector<std::string> sets, commands, faults;
  BridgeOptions bridge;
  deploy::SimRobotOptions options;
  bool run_on = false;
  bool realtime = false;
  std::string out;
};

int sim_robot(const SimRobotArgs& a) {
  static StopSignals signals;  // before any thread starts (stop_signals.h)
  const sim::RobotModel& robot = sim::robot_model(a.robot);
  sim::SceneOverrides overrides;
  for (const std::string& s : a.sets) overrides.insert(sim::parse_scene_override(s));
  const sim::Scene scene = sim::load_scene(a.scene, overrides, robot.scene_variables());
  deploy::SimRobotOptions options = a.options;
  options.stop_at_goal = !a.run_on;
  for (const std::string& c : a.commands) options.commands.push_back(deploy::parse_timed_command(c));
  for (const std::string& f : a.faults) options.faults.push_back(deploy::parse_sensor_fault(f));
  BridgeOptions bridge = a.bridge;
  if (bridge.node_name.empty()) bridge.node_name = "locomod_sim_robot";
  if (a.realtime) {
    const std::string why = deploy::go_realtime(deploy::kSimulatorPriority);
    std::fprintf(stderr, "sim-robot: --realtime: %s\n",
                 why.empty() ? ("SCHED_FIFO " + std::to_string(deploy::kSimulatorPriority) + ", memory locked").c_str()
                             : (why + ": running at normal priority").c_str());
  }
  std::unique_ptr<deploy::SimLink> link = open_sim_link(bridge, robot);

  static std::atomic<bool> stop{false};
  std::thread([] {
    signals.wait();
    stop = true;
  }).detach();
  std::fprintf(stderr, "sim-robot: %s in %s (seed %llu) at %gx real time over %s; waiting for joint targets\n",
               robot.config.name.c_str(), scene.name.c_str(), static_cast<unsigned long long>(options.seed),
               options.speed, bridge.kind.c_str());
  deploy::SimulatedRobot session(robot, scene, *link, options,
                                 [](const std::string& line) { std::fprintf(stderr, "sim-robot: %s\n", line.c_str()); });
  const deploy::SimRobotResult r = session.run([] { return !stop.load(); });
  const RolloutMetrics& m = r.metrics;
  std::fprintf(stderr, "sim-robot: %.2f s, %s%s; path %s; %lld targets received, %lld steps without new ones\n",
               m.duration_s, m.reached_goal ? "reached the goal" : "did not reach the goal",
               r.failure.empty() ? "" : (", FAILED: " + r.failure).c_str(), r.path.c_str(),
               static_cast<long long>(r.targets_received), static_cast<long long>(r.steps_without_new_targets));
  const std::string json = deploy::to_json(r, scene, options.seed);
  std::printf("%s\n", json.c_str());
  if (!a.out.empty()) write_file_atomically(a.out, json + "\n");
  return r.steps == 0 && !r.failure.empty() ? 1 : 0;
}

}  // namespace

void register_sim_robot(CLI::App& app) {
  auto a = std::make_shared<SimRobotArgs>();
  CLI::App* cmd = app.add_subcommand(
      "sim-robot", "Simulate a scene in real time as a robot: publish its sensors and /clock, take joint targets, "
                   "steer along the scene's waypoints (hardware in the loop, docs/deploy.md)");
  cmd->add_option("--robot", a->robot, "Robot name (robots/NAME.json) or robot file (default morf)");
  cmd->add_option("--scene", a->scene, "Scene file, or a bare name looked up in environments/")->required();
  cmd->add_option("--set", a->sets, "Override a scene parameter, name=value; repeatable");
  add_bridge_options(cmd, a->bridge, "controller");
  cmd->add_option("--seed", a->options.seed, "Seed of the centre-of-mass noise, as a rollout of this seed (default 0)")
      ->check(seed_value());
  cmd->add_option("--seconds", a->options.seconds, "Simulated seconds at most (default 90)")->check(positive_up_to(3600));
  cmd->add_flag("--run-on", a->run_on, "Do not end at the scene's goal");
  cmd->add_option("--speed", a->options.speed, "Simulated seconds per wall second (default 1: real time)")
      ->check(positive_up_to(100));
  cmd->add_option("--wait", a->options.wait_s, "Wall seconds to wait for the first joint targets (default 30)")
      ->check(positive_up_to(3600));
  cmd->add_option("--at", a->commands,
                  "An operator command to the runtime at a simulated time, SECONDS:COMMAND ('5:disable obstacle'); "
                  "repeatable");
  cmd->add_option("--fault", a->faults,
                  "A sensor fault, KIND@FROM[:TO] in simulated seconds; KIND is silent, imu-silent, range-silent or "
                  "imu-nan; repeatable");
  cmd->add_flag("--stop-runtime", a->options.stop_runtime, "Send the runtime 'stop' at the end");
  cmd->add_flag("--realtime", a->realtime,
                "Simulate at SCHED_FIFO priority (below the runtime's) with locked memory, so that a loaded machine "
                "does not starve the robot's sensors (needs CAP_SYS_NICE)");
  cmd->add_option("--out", a->out, "Also write the result (metrics, path, link counts) as JSON to this file");
  cmd->callback([a] {
    const int code = sim_robot(*a);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace locomod::cli
