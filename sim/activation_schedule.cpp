#include "sim/activation_schedule.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "core/controller.h"

namespace locomod::sim {
namespace {

ModuleSwitch switch_of(Controller& c) {
  return [&c](const std::string& module, double activation) {
    if (c.has_module(module)) c.set_activation(module, activation);
  };
}

}  // namespace

ActivationSchedule::ActivationSchedule(const Scene& scene, std::vector<ModuleEvent> events,
                                       const Controller& controller)
    : events_(std::move(events)), waypoints_(scene) {
  std::stable_sort(events_.begin(), events_.end(),
                   [](const ModuleEvent& a, const ModuleEvent& b) { return a.time_s < b.time_s; });
  for (const ModuleEvent& e : events_)
    if (!controller.has_module(e.module))
      throw std::invalid_argument("module event at " + std::to_string(e.time_s) + " s: no module '" + e.module + "'");
}

void ActivationSchedule::start(Controller& controller) {
  waypoints_.prime(switch_of(controller));
  while (next_ < events_.size() && events_[next_].time_s <= 1e-9) apply(events_[next_++], controller);
}

const SceneWaypoint* ActivationSchedule::advance(double t, double x, double y, Controller& controller) {
  while (next_ < events_.size() && events_[next_].time_s <= t + 1e-9) apply(events_[next_++], controller);
  return track(t, x, y, controller);
}

const SceneWaypoint* ActivationSchedule::track(double t, double x, double y, Controller& controller) {
  return waypoints_.update(t, x, y, switch_of(controller));
}

void ActivationSchedule::apply(const ModuleEvent& e, Controller& c) {
  switch (e.action) {
    case ModuleEvent::Action::Remove:
      c.remove_module(e.module);
      waypoints_.on_module_removed(e.module);
      break;
    case ModuleEvent::Action::Disable:
      c.set_enabled(e.module, false);
      break;
    case ModuleEvent::Action::Enable:
      c.set_enabled(e.module, true);
      break;
    case ModuleEvent::Action::Activate:
      c.set_activation(e.module, 1.0);
      break;
    case ModuleEvent::Action::Deactivate:
      c.set_activation(e.module, 0.0);
      break;
  }
}

}  // namespace locomod::sim
