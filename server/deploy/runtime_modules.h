// The controller's modules as `locomod run` switches them: by operator commands, by the
// controller file's activation schedule, and off when their own sensors fall silent.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/controller.h"
#include "server/deploy/runtime_command.h"
#include "server/deploy/sensor_watchdog.h"
#include "server/deploy/snapshot_sensors.h"
#include "server/deploy/status_reporter.h"
#include "sim/controller_assembly.h"

namespace locomod::deploy {

/// Each module's state (present, enabled, activation, why it is off) kept in step with the
/// Controller it switches; every change is told to `note`.
class RuntimeModules {
 public:
  using Note = std::function<void(const std::string&)>;
  /// The modules of `spec` (their weights kept to add them back) in the controller's order.
  RuntimeModules(const ControllerSpec& spec, const PluginRegistry& plugins, const AssembledController& assembled, Note note);

  /// A module command (enable, disable, toggle, remove, add, activate, deactivate). Throws
  /// std::invalid_argument for an unknown module or one that is not in the state it needs.
  void apply(const RuntimeCommand& c, Controller& controller);
  /// The activation events of the controller file due by controller time `t_s`.
  void run_schedule(double t_s, Controller& controller);
  /// Whether every module on has heard from each of its sensors at least once.
  bool sensors_heard(const SensorSnapshot& s) const;
  /// Disables each module on whose own sensor `w` finds not fresh; labels[sensor] names it.
  void disable_without_sensors(const SensorWatchdog& w, const std::map<std::string, std::string>& labels,
                               const SensorSnapshot& s, double now_s, Controller& controller);

  std::vector<std::string> names() const;
  /// The status of each module, into `out`'s storage.
  void fill(std::vector<ModuleStatus>& out) const;

 private:
  struct Module {
    std::string name;
    const Behaviour* behaviour = nullptr;
    std::vector<double> params;
    WeightSet weights;
    bool present = true;
    bool enabled = true;
    double activation = 1.0;
    std::string off_because;  // why it is disabled or removed: "command", "range silent ..."
  };
  Module& module(const std::string& name);

  std::vector<Module> modules_;
  std::vector<sim::ModuleEvent> schedule_;  // the controller file's activation intervals, by time
  size_t next_event_ = 0;
  Note note_;
};

}  // namespace locomod::deploy
