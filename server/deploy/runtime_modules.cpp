#include "server/deploy/runtime_modules.h"

#include <algorithm>
#include <stdexcept>

namespace locomod::deploy {

RuntimeModules::RuntimeModules(const ControllerSpec& spec, const PluginRegistry& plugins,
                               const AssembledController& assembled, Note note)
    : schedule_(assembled.events), note_(std::move(note)) {
  for (const ControllerModuleSpec& m : spec.modules) {
    Module mod;
    mod.behaviour = plugins.find(m.name);
    mod.name = mod.behaviour->name;
    for (const ScoredBehaviour& b : assembled.behaviours)
      if (b.name == mod.name) mod.params = b.params;
    mod.weights = m.weights;
    modules_.push_back(std::move(mod));
  }
  std::stable_sort(schedule_.begin(), schedule_.end(),
                   [](const sim::ModuleEvent& a, const sim::ModuleEvent& b) { return a.time_s < b.time_s; });
}

RuntimeModules::Module& RuntimeModules::module(const std::string& name) {
  for (Module& m : modules_)
    if (m.name == name) return m;
  std::string known;
  for (const Module& m : modules_) known += (known.empty() ? "" : ", ") + m.name;
  throw std::invalid_argument("no module '" + name + "' (modules: " + (known.empty() ? "none" : known) + ")");
}

void RuntimeModules::apply(const RuntimeCommand& c, Controller& controller) {
  using K = RuntimeCommand::Kind;
  Module& m = module(c.module);
  if (c.kind == K::Activate || c.kind == K::Deactivate) {
    m.activation = c.kind == K::Activate ? c.value : 0.0;
    if (m.present) controller.set_activation(m.name, m.activation);
    return note_("module " + m.name + " activation " + std::to_string(m.activation));
  }
  if (c.kind == K::Add) {
    if (m.present) throw std::invalid_argument("module '" + m.name + "' is already in");
    controller.add_module(m.name, m.behaviour, m.weights, m.params);
    controller.set_activation(m.name, m.activation);
    m.present = m.enabled = true;
    m.off_because.clear();
    return note_("module " + m.name + " added back");
  }
  if (c.kind == K::Remove) {
    if (!m.present) throw std::invalid_argument("module '" + m.name + "' is already removed");
    controller.remove_module(m.name);
    m.present = false;
    m.off_because = "removed";
    return note_("module " + m.name + " removed");
  }
  if (!m.present) throw std::invalid_argument("module '" + m.name + "' is removed: 'add " + m.name + "' puts it back");
  const bool on = c.kind == K::Toggle ? !m.enabled : c.kind == K::Enable;
  controller.set_enabled(m.name, on);
  m.enabled = on;
  m.off_because = on ? "" : "command";
  note_("module " + m.name + (on ? " enabled" : " disabled"));
}

void RuntimeModules::run_schedule(double t_s, Controller& controller) {
  while (next_event_ < schedule_.size() && schedule_[next_event_].time_s <= t_s + 1e-9) {
    const sim::ModuleEvent& e = schedule_[next_event_++];
    Module& m = module(e.module);
    m.activation = e.action == sim::ModuleEvent::Action::Activate ? 1.0 : 0.0;
    if (m.present) controller.set_activation(m.name, m.activation);
  }
}

bool RuntimeModules::sensors_heard(const SensorSnapshot& s) const {
  for (const Module& m : modules_)
    if (m.present && m.enabled && m.behaviour)
      for (const std::string& sensor : m.behaviour->sensors)
        if (messages_heard(sensor, s) == 0) return false;
  return true;
}

void RuntimeModules::disable_without_sensors(const SensorWatchdog& w, const std::map<std::string, std::string>& labels,
                                             const SensorSnapshot& s, double now_s, Controller& controller) {
  for (Module& m : modules_) {
    if (!m.present || !m.enabled || !m.behaviour) continue;
    for (const std::string& sensor : m.behaviour->sensors) {
      const SensorVerdict v = judge_sensor(w, sensor, labels.at(sensor), s, now_s);
      if (v.fresh()) continue;
      controller.set_enabled(m.name, false);
      m.enabled = false;
      m.off_because = v.reason;
      note_("module " + m.name + " disabled: " + v.reason + " ('enable " + m.name + "' when it is back)");
      break;
    }
  }
}

std::vector<std::string> RuntimeModules::names() const {
  std::vector<std::string> names;
  for (const Module& m : modules_) names.push_back(m.name);
  return names;
}

void RuntimeModules::fill(std::vector<ModuleStatus>& out) const {
  out.resize(modules_.size());
  for (size_t i = 0; i < modules_.size(); ++i) {
    const Module& m = modules_[i];
    out[i].name = m.name;
    out[i].present = m.present;
    out[i].enabled = m.enabled;
    out[i].activation = m.activation;
    out[i].off_because = m.off_because;
  }
}

}  // namespace locomod::deploy
