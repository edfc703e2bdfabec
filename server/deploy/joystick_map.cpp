#include "server/deploy/joystick_map.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "server/deploy/runtime_command.h"

namespace locomod::deploy {

JoystickMap::JoystickMap(JoystickConfig config) : config_(std::move(config)) {
  for (size_t i = 0; i < config_.buttons.size(); ++i) {
    if (config_.buttons[i].empty()) continue;
    try {
      parse_runtime_command(config_.buttons[i]);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("joystick button " + std::to_string(i) + ": " + e.what());
    }
  }
}

JoystickConfig JoystickMap::default_config(const std::vector<std::string>& modules) {
  JoystickConfig c;
  for (const std::string& m : modules) c.buttons.push_back("toggle " + m);
  return c;
}

std::vector<std::string> JoystickMap::pressed(const JoyMessage& m) {
  std::vector<std::string> commands;
  for (size_t i = 0; i < m.buttons.size() && i < config_.buttons.size(); ++i) {
    const bool was = i < last_buttons_.size() && last_buttons_[i] != 0;
    if (m.buttons[i] != 0 && !was && !config_.buttons[i].empty()) commands.push_back(config_.buttons[i]);
  }
  last_buttons_ = m.buttons;
  return commands;
}

std::optional<double> JoystickMap::steering(const JoyMessage& m) const {
  if (config_.heading_axis >= static_cast<int>(m.axes.size())) return std::nullopt;
  const double d = m.axes[config_.heading_axis];
  if (!std::isfinite(d) || std::abs(d) < config_.deadzone) return std::nullopt;
  return std::clamp(d, -1.0, 1.0) * config_.heading_range;
}

}  // namespace locomod::deploy
