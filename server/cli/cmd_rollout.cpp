// `locomod rollout`: one rollout of a controller in a scene, metrics printed or as JSON.
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/plugin_registry.h"
#include "server/cli/commands.h"
#include "server/cli/option_checks.h"
#include "server/execution/rollout_request.h"
#include "sim/recorder.h"

namespace locomod::cli {
namespace {

constexpr double kMaxSeconds = 3600;  // an hour of simulated time: longer is a typo

struct RolloutArgs {
  RolloutRequest request;
  std::vector<std::string> sets, removals;
  std::string record;
  bool json = false;
};

/// "obstacle@4.5" -> remove module obstacle at 4.5 s.
sim::ModuleEvent parse_removal(const std::string& arg) {
  const size_t at = arg.rfind('@');
  if (at == std::string::npos || at == 0)
    throw std::runtime_error("--remove-module '" + arg + "': expected NAME@SECONDS");
  const double t = parse_finite(arg.substr(at + 1), 0.0, kMaxSeconds, "--remove-module '" + arg + "'");
  return {t, sim::ModuleEvent::Action::Remove, arg.substr(0, at)};
}

void print_human(const std::string& scene, const ScoredRollout& r) {
  const RolloutMetrics& m = r.metrics;
  std::printf("scene %s, %.2f s (%d steps)%s\n", scene.c_str(), m.duration_s, m.steps, m.failed ? ", FAILED" : "");
  if (!r.failure.empty()) std::printf("failure: %s\n", r.failure.c_str());
  std::printf("distance %.3f m, lateral %.3f m, heading change %.1f deg, heading error %.1f deg\n", m.distance_m,
              m.lateral_m, m.heading_change_deg, m.heading_error_deg);
  std::printf("height mean %.4f m (std %.4f), final %.4f, gained %.4f\n", m.height_mean_m, m.height_std_m,
              m.height_final_m, m.height_gained_m);
  std::printf("tilt %.2f deg (max %.1f), roll %.2f deg, pitch %.2f deg (abs means); slip %.2f\n",
              m.tilt_abs_mean_deg, m.tilt_max_deg, m.roll_abs_mean_deg, m.pitch_abs_mean_deg, m.slip);
  std::printf("box width max %.3f m, height max %.3f m; obstacle touch %.2f, optic hits %.2f\n", m.width_max_m,
              m.height_max_m, m.obstacle_touch, m.optic_hit_fraction);
  std::printf("final position %.3f %.3f %.3f; reached goal %s; fell %s\n", m.final_position[0], m.final_position[1],
              m.final_position[2], m.reached_goal ? "yes" : "no", m.fell ? "yes" : "no");
}

void run(RolloutArgs a) {
  for (const std::string& s : a.sets) a.request.overrides.insert(sim::parse_scene_override(s));
  for (const std::string& r : a.removals) a.request.removals.push_back(parse_removal(r));
  sim::Recorder recorder;
  const RequestedRollout r = run_rollout_request(a.request, PluginRegistry::load_default(),
                                                 a.record.empty() ? nullptr : &recorder);
  if (!a.record.empty()) {
    std::ofstream out(a.record);
    out << recorder.to_json().dump() << "\n";
    if (!out) throw std::runtime_error(a.record + ": cannot write the recording");
  }
  if (a.json) {
    std::printf("%s\n", r.to_json().dump().c_str());
    return;
  }
  print_human(r.scene, r.result);
  const nlohmann::json rewards = rewards_json(r.result);
  for (const auto& [name, reward] : rewards.items()) {
    std::string terms;
    for (const auto& [term, value] : reward["terms"].items()) terms += (terms.empty() ? "" : ", ") + term + " " + std::to_string(value.get<double>());
    std::printf("reward of %s %.4f (%s)\n", name.c_str(), reward["total"].get<double>(), terms.c_str());
  }
}

}  // namespace

void register_rollout(CLI::App& app) {
  auto args = std::make_shared<RolloutArgs>();
  CLI::App* cmd = app.add_subcommand("rollout", "Run one rollout of a controller in a scene and print its metrics and "
                                                "each behaviour's reward with its terms");
  cmd->add_option("--robot", args->request.robot, "Robot name (robots/NAME.json) or robot file (default morf)");
  cmd->add_option("--scene", args->request.scene, "Scene file, or a bare name looked up in environments/ (\"obstacle\")")
      ->required();
  cmd->add_option("--controller", args->request.controller,
                  "Controller file, or one weight set used as the base (locomod format or an original RL_job_*.json)")
      ->required();
  cmd->add_option("--module", args->request.modules, "Add a module weight set (its behaviour names the plugin); repeatable");
  cmd->add_option("--seconds", args->request.seconds, "Simulated seconds (default 6)")->check(positive_up_to(kMaxSeconds));
  cmd->add_option("--seed", args->request.seed, "Seed of the CPG start phase and the centre-of-mass noise (default 0)")
      ->check(seed_value());
  cmd->add_option("--set", args->sets, "Override a scene parameter, name=value; repeatable");
  cmd->add_option("--record", args->record, "Write every control step (poses, joint targets and positions, module contributions) to this JSON file; `locomod view` replays it");
  cmd->add_option("--remove-module", args->removals,
                  "Remove a module at a time, NAME@SECONDS (a sensor fault); repeatable");
  cmd->add_flag("--stop-at-goal", args->request.stop_at_goal, "End the rollout when the body reaches the scene's goal region");
  cmd->add_flag("--json", args->json, "Print one JSON object with every metric and, under \"rewards\", each behaviour's reward and terms");
  cmd->callback([args] { run(*args); });
}

}  // namespace locomod::cli
