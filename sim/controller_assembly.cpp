#include "sim/controller_assembly.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "core/controller_file.h"
#include "core/json_fields.h"
#include "core/plugin_params.h"
#include "core/weight_set_io.h"

namespace locomod {

namespace {

bool is_controller_file(const std::string& path) {
  const nlohmann::json j = read_json_file(path);
  return j.is_object() && j.contains("format") && j["format"] == "locomod.controller";
}

void add(ControllerSpec& spec, ControllerModuleSpec m) {
  if (spec.has_module(m.name))
    throw std::runtime_error(m.path + ": module '" + m.name + "' is already part of the controller " + spec.path);
  spec.modules.push_back(std::move(m));
}

}  // namespace

bool ControllerSpec::has_module(const std::string& name) const {
  return std::any_of(modules.begin(), modules.end(), [&](const ControllerModuleSpec& m) { return m.name == name; });
}

void ControllerSpec::remove_module(const std::string& name) {
  const auto it =
      std::find_if(modules.begin(), modules.end(), [&](const ControllerModuleSpec& m) { return m.name == name; });
  if (it == modules.end())
    throw std::invalid_argument("no module '" + name + "' in the controller " + path + " (modules: " + module_names() +
                                ")");
  modules.erase(it);
}

std::string ControllerSpec::module_names() const {
  std::string out;
  for (const ControllerModuleSpec& m : modules) out += (out.empty() ? "" : ", ") + m.name;
  return out.empty() ? "none" : out;
}

ControllerSpec read_controller_spec(const std::string& path, const std::vector<std::string>& module_paths) {
  ControllerSpec spec;
  spec.path = path;
  if (is_controller_file(path)) {
    const ControllerFile file = read_controller_file(path);
    spec.base = read_weight_set(file.base_path);
    for (const ModuleEntry& e : file.modules)
      add(spec, {e.behaviour, e.weights_path, read_weight_set(e.weights_path), e.active_intervals_s});
  } else {
    spec.base = read_weight_set(path);
  }
  for (const std::string& p : module_paths) {
    WeightSet w = read_weight_set(p);
    add(spec, {w.behaviour, p, std::move(w), {}});
  }
  return spec;
}

void warn_other_robot(const ControllerSpec& spec, const std::string& robot) {
  const auto warn = [&](const WeightSet& w, const std::string& file) {
    if (!w.robot.empty() && w.robot != robot)
      std::fprintf(stderr, "note: %s was learned on robot '%s', it runs here on '%s'\n", file.c_str(), w.robot.c_str(),
                   robot.c_str());
  };
  warn(spec.base, spec.path);
  for (const ControllerModuleSpec& m : spec.modules) warn(m.weights, m.path);
}

AssembledController make_controller(const ControllerSpec& spec, const PluginRegistry& plugins,
                                    const RobotLayout& robot) {
  const auto fit = [&](const WeightSet& w, const std::string& file) {
    const std::string why = layout_mismatch(w, robot);
    if (!why.empty()) throw std::runtime_error(file + ": " + why);
  };
  fit(spec.base, spec.path);
  for (const ControllerModuleSpec& m : spec.modules) fit(m.weights, (spec.path == m.path ? "" : spec.path + ": ") + m.path);
  AssembledController out{Controller(spec.base, robot), {}, {}};
  if (const Behaviour* base = plugins.find(spec.base.behaviour))
    out.behaviours.push_back({base->name, base, learned_params(*base, spec.base, spec.path)});
  using Action = sim::ModuleEvent::Action;
  for (const ControllerModuleSpec& m : spec.modules) {
    // Named by the controller and the module's own file: either may be the one to fix.
    const std::string where = (spec.path == m.path ? "" : spec.path + ": ") + m.path;
    const Behaviour* plugin = plugins.find(m.name);
    if (!plugin)
      throw std::runtime_error(where + ": " + plugins.why_missing(m.name));
    // Known by the behaviour's own name, also when the weight file used an alias.
    const std::string& name = plugin->name;
    out.behaviours.push_back({name, plugin, learned_params(*plugin, m.weights, where)});
    out.controller.add_module(name, plugin, m.weights, out.behaviours.back().params);
    if (m.active_intervals_s.empty()) continue;
    out.events.push_back({0.0, Action::Deactivate, name});  // the intervals' events follow, stable-sorted by time
    for (const auto& [from, to] : m.active_intervals_s) {
      out.events.push_back({from, Action::Activate, name});
      out.events.push_back({to, Action::Deactivate, name});
    }
  }
  return out;
}

}  // namespace locomod
