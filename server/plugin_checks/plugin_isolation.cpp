#include "server/plugin_checks/plugin_isolation.h"

#include "server/plugin_checks/child_probe.h"
#include "sim/robot_model.h"
#include "sim/scene_loader.h"

namespace locomod {

PluginChecks isolated_plugin_checks() {
  PluginChecks checks;
  checks.run_probe = [](const std::string& library, const PluginChecks::Probe& probe) {
    return run_probe_in_child(library, probe);
  };
  checks.scene_problem = [](const std::string& path) {
    try {
      // Scenes may place things relative to the robot (robot_head_x): the default robot's
      // sizes, as a job without "robot" trains on.
      sim::load_scene(path, {}, sim::robot_model(sim::kDefaultRobot).scene_variables());
      return std::string();
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
  };
  return checks;
}

}  // namespace locomod
