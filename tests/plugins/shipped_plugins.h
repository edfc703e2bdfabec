// What the plugin tests share: the shipped plugins as the build made them, and hand-made inputs.
#pragma once

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "core/plugin_filter.h"
#include "core/plugin_params.h"
#include "core/plugin_registry.h"
#include "core/plugin_reward.h"
#include "tests/core/layout_support.h"

namespace locomod::test {

/// The names of the plugins of plugins/, as the build found them (tests/plugins/CMakeLists.txt).
inline std::vector<std::string> shipped_names() {
  std::vector<std::string> names;
  std::stringstream list(LOCOMOD_SHIPPED_PLUGINS);
  for (std::string name; std::getline(list, name, ',');) names.push_back(name);
  return names;
}

/// The plugins of plugins/, loaded through dlopen from the build's plugin folder.
inline const PluginRegistry& shipped_plugins() {
  static const PluginRegistry registry = PluginRegistry::load_from({LOCOMOD_BUILD_PLUGIN_DIR});
  return registry;
}

inline const Behaviour& shipped(const std::string& name) { return shipped_plugins().get(name); }

/// The body plan the plugin tests run on unless they say otherwise: MORF's legs and sizes.
inline std::shared_ptr<const RobotView> hexapod_view() {
  static const RobotLayout layout = hexapod();
  static const auto view = std::make_shared<const RobotView>(layout);
  return view;
}

inline std::shared_ptr<const RobotView> view_of(const RobotLayout& layout) {
  return std::make_shared<const RobotView>(layout);
}

inline double rad(double deg) { return deg * M_PI / 180.0; }

/// A rollout with every metric a reward reads set to a distinct, plausible value.
inline RolloutMetrics sample_metrics() {
  RolloutMetrics m{};
  m.duration_s = 6.0;
  m.steps = 360;
  m.distance_m = 0.4;
  m.lateral_m = 0.02;
  m.heading_abs_mean_deg = 2.0;
  m.heading_error_deg = 5.0;
  m.height_mean_m = 0.05;
  m.height_std_m = 0.002;
  m.height_gained_m = 0.12;
  m.roll_abs_mean_deg = 1.5;
  m.roll_std_deg = 0.8;
  m.pitch_abs_mean_deg = 3.0;
  m.slip = 0.6;
  m.width_mean_m = 0.45;
  m.width_max_m = 0.48;
  m.height_box_mean_m = 0.13;
  m.height_max_m = 0.15;
  m.optic_hit_fraction = 0.25;
  m.obstacle_touch = 0.1;
  return m;
}

/// The reward of shipped plugin `name` with its defaults overridden by `overrides`.
inline RewardBreakdown shipped_reward(const std::string& name, const RolloutMetrics& metrics,
                                      const nlohmann::json& overrides = nullptr,
                                      std::shared_ptr<const RobotView> robot = hexapod_view()) {
  const Behaviour& plugin = shipped(name);
  return evaluate_reward(plugin, metrics, resolve_params(plugin, overrides, "test"), *robot);
}

inline double term(const RewardBreakdown& reward, const std::string& name) {
  for (const auto& [key, value] : reward.terms) {
    if (key == name) return value;
  }
  throw std::invalid_argument("no reward term " + name);
}

inline SensorFrame frame_at(double time_s) {
  SensorFrame frame{};
  frame.time_s = time_s;
  return frame;
}

/// Leg signals equal up to rounding.
inline bool near(const LegSignals& a, const LegSignals& b) {
  if (a.size() != b.size()) return false;
  for (size_t leg = 0; leg < a.size(); ++leg) {
    if (std::abs(a[leg] - b[leg]) > 1e-12) return false;
  }
  return true;
}

inline SignalFilter shipped_filter(const std::string& name, const nlohmann::json& overrides = nullptr,
                                   std::shared_ptr<const RobotView> robot = hexapod_view()) {
  const Behaviour& plugin = shipped(name);
  return SignalFilter(plugin, resolve_params(plugin, overrides, "test"), std::move(robot));
}

/// What every advanced module shares: kind, the paper's noise 0.06, its rollout length and
/// inhibitions, and the activation command unchanged on every leg.
inline void check_advanced_module(const std::string& name, double rollout_seconds,
                                  const std::string& inhibits) {
  const Behaviour& p = shipped(name);
  CHECK(p.kind == "advanced");
  CHECK(p.filter == FilterSource::Activation);
  CHECK(p.code == nullptr);  // data only: the host provides its filter and reward
  CHECK(p.noise_sigma == 0.06);
  CHECK(p.rollout_seconds == rollout_seconds);
  std::string listed;
  for (const std::string& name : p.inhibits) listed += (listed.empty() ? "" : ",") + name;
  CHECK(listed == inhibits);
  SignalFilter filter = shipped_filter(name);
  SensorFrame frame = frame_at(3.0);
  frame.roll = 0.3;
  frame.optic_hit = 1;
  frame.has_target = 1;
  frame.heading_error = 0.4;
  CHECK(filter.step(frame, 1.0) == LegSignals{1, 1, 1, 1, 1, 1});
  CHECK(filter.step(frame, 0.0) == LegSignals(6, 0.0));
}

}  // namespace locomod::test
