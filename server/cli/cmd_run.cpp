// `locomod run`: a learned controller on a robot in real time, through a bridge (docs/deploy.md).
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <thread>

#include "core/atomic_file.h"
#include "core/plugin_registry.h"
#include "server/cli/bridges.h"
#include "server/cli/commands.h"
#include "server/cli/option_checks.h"
#include "server/cli/stop_signals.h"
#include "server/cli/terminal_commands.h"
#include "server/deploy/controller_runtime.h"
#include "server/deploy/learned_on.h"
#include "server/deploy/realtime.h"
#include "server/deploy/runtime_command.h"
#include "sim/robot_model.h"

namespace locomod::cli {
namespace {

struct RunArgs {
  std::string controller;
  std::vector<std::string> modules;
  std::string robot = sim::kDefaultRobot;
  BridgeOptions bridge;
  deploy::RuntimeOptions runtime;
  std::string summary;
  bool quiet = false;
  bool keys = true;
  bool realtime = false;
};

int run(const RunArgs& a) {
  static StopSignals signals;  // before any thread starts (stop_signals.h)
  const sim::RobotModel& robot = sim::robot_model(a.robot);
  const PluginRegistry plugins = PluginRegistry::load_default();
  const ControllerSpec spec = read_controller_spec(a.controller, a.modules);
  // Before connecting: a controller of another robot is refused before anything moves.
  deploy::require_learned_on(spec, robot.config.name, a.runtime.allow_other_robot);
  warn_other_robot(spec, robot.config.name);
  BridgeOptions bridge = a.bridge;
  if (bridge.node_name.empty()) bridge.node_name = "locomod_run";
  // Before the bridge starts its threads: they deliver the sensors and the clock, and inherit the
  // bridge's priority; the loop goes above them once they run (deploy/realtime.h).
  if (a.realtime) {
    const std::string why = deploy::go_realtime(deploy::kBridgePriority);
    std::fprintf(stderr, "run: --realtime: %s\n",
                 why.empty() ? "SCHED_FIFO, memory locked" : (why + ": running at normal priority").c_str());
  }
  std::unique_ptr<deploy::RobotLink> link = open_robot_link(bridge, robot);

  const bool tty = isatty(STDERR_FILENO) != 0;
  bool mid_line = false;
  auto log = [&](const std::string& line) {
    std::fprintf(stderr, "%s%s\n", mid_line ? "\n" : "", line.c_str());
    mid_line = false;
  };
  deploy::ControllerRuntime runtime(robot, spec, plugins, *link, a.runtime, log);
  static std::atomic<bool> stop{false};
  std::thread([] {
    signals.wait();
    stop = true;
  }).detach();

  std::fprintf(stderr, "run: %s on %s at %.0f Hz over %s%s; waiting for its sensors\n", a.controller.c_str(),
               robot.config.name.c_str(), 1.0 / runtime.period_s(), bridge.kind.c_str(),
               bridge.use_sim_time ? " (following /clock)" : "");
  std::unique_ptr<TerminalCommands> console;
  if (a.keys) {
    console = std::make_unique<TerminalCommands>(runtime.modules(), [&](const std::string& c) { runtime.post(c); });
    std::fprintf(stderr, "%s\n", console->help().c_str());
  }
  if (a.realtime) {
    const std::string why = deploy::raise_this_thread(deploy::kLoopPriority);
    if (why.empty())
      std::fprintf(stderr, "run: --realtime: the loop at SCHED_FIFO %d, the bridge's threads at %d\n",
                   deploy::kLoopPriority, deploy::kBridgePriority);
  }
  runtime.run([] { return !stop.load(); },
              [&] {
                if (a.quiet) return;
                std::fprintf(stderr, tty ? "\r%s\033[K" : "%s\n", runtime.status_line().c_str());
                mid_line = tty;
              });
  console.reset();
  if (mid_line) std::fputc('\n', stderr);
  std::printf("%s", runtime.summary().c_str());
  if (!a.summary.empty()) write_file_atomically(a.summary, runtime.summary_json() + "\n");
  return 0;
}

}  // namespace

void register_run(CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand(
      "run", "Run a learned controller on a robot in real time through a bridge, with online commands and the "
             "safety rules (docs/deploy.md)");
  cmd->footer(std::string("Commands (keys on a terminal, lines from a pipe, the bridge's command topic):\n") +
              deploy::runtime_command_help());
  cmd->add_option("controller", a->controller,
                  "Controller file, or one weight set used as the base (e.g. weights/morf/primitive.json)")
      ->required();
  cmd->add_option("--module", a->modules, "Add a module weight set (its behaviour names the plugin); repeatable");
  cmd->add_option("--robot", a->robot, "Robot name (robots/NAME.json) or robot file (default morf)");
  add_bridge_options(cmd, a->bridge, "robot");
  cmd->add_flag("--use-sim-time", a->bridge.use_sim_time,
                "Follow the simulator's /clock instead of the monotonic clock (also when /use_sim_time is true)");
  cmd->add_option("--seed", a->runtime.seed, "Seed of the CPG start phase, as a rollout of this seed (default 0)")
      ->check(seed_value());
  cmd->add_option("--seconds", a->runtime.seconds, "Stop after this long (default: until stopped)")
      ->check(finite_in(0, 1e7));
  cmd->add_option("--sensor-timeout", a->runtime.sensor_timeout_s,
                  "Silence after which a required sensor holds the stance, s (default 2 control periods)")
      ->check(positive_up_to(60));
  cmd->add_option("--module-sensor-timeout", a->runtime.module_sensor_timeout_s,
                  "Silence after which a module's own sensor disables it, s (default 10 control periods)")
      ->check(positive_up_to(60));
  cmd->add_option("--max-joint-speed", a->runtime.max_joint_speed,
                  "Set-point speed limit, rad/s (default the robot file's servo max_speed_rad_s)")
      ->check(positive_up_to(100));
  cmd->add_option("--require", a->runtime.required_sensors,
                  "Sensors without which the robot holds its neutral stance: imu, range (default imu)");
  cmd->add_flag("--allow-other-robot", a->runtime.allow_other_robot,
                "Run weight sets learned on another robot (refused otherwise: its joints mean something else here)");
  cmd->add_flag("!--no-joint-states", a->runtime.wait_joint_states,
                "The robot publishes no joint states: start from the neutral stance instead of ramping from the "
                "measured joints (stand it in its stance first)");
  cmd->add_option("--summary", a->summary, "Also write the end-of-run summary as JSON to this file");
  cmd->add_flag("--quiet", a->quiet, "No status line every second");
  cmd->add_flag("!--no-keys", a->keys, "Do not read commands from the terminal");
  cmd->add_flag("--realtime", a->realtime, "Run the loop at SCHED_FIFO priority with locked memory (needs CAP_SYS_NICE)");
  cmd->callback([a] {
    const int code = run(*a);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace locomod::cli
