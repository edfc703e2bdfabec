#include "core/plugin_filter.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

namespace locomod {

SignalFilter::SignalFilter(const LocomodPlugin& plugin, std::vector<double> params,
                           std::shared_ptr<const RobotView> robot)
    : plugin_(&plugin),
      params_(std::move(params)),
      robot_(std::move(robot)),
      state_((plugin.filter_state_size + sizeof(std::max_align_t) - 1) / sizeof(std::max_align_t)) {
  if (params_.size() != plugin.param_count) {
    throw std::invalid_argument(std::string("plugin '") + plugin.name + "': filter got " +
                                std::to_string(params_.size()) + " parameters, it declares " +
                                std::to_string(plugin.param_count));
  }
  if (!robot_) throw std::invalid_argument(std::string("plugin '") + plugin.name + "': filter has no robot");
  reset();
}

void SignalFilter::reset() {
  if (!state_.empty()) std::memset(state_.data(), 0, state_.size() * sizeof(std::max_align_t));
  if (plugin_->filter_reset != nullptr) plugin_->filter_reset(state_.data(), params_.data(), robot_->get());
}

void SignalFilter::step(const SensorFrame& frame, double activation, LegSignals& signal) {
  std::fill(signal.begin(), signal.end(), 0.0);
  if (plugin_->filter_step != nullptr)
    plugin_->filter_step(state_.data(), params_.data(), robot_->get(), &frame, activation, signal.data());
}

LegSignals SignalFilter::step(const SensorFrame& frame, double activation) {
  LegSignals signal(robot_->get()->leg_count);
  step(frame, activation, signal);
  return signal;
}

}  // namespace locomod
