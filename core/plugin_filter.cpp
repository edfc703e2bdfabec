#include "core/plugin_filter.h"

#include <cstring>
#include <stdexcept>
#include <string>

namespace locomod {

SignalFilter::SignalFilter(const LocomodPlugin& plugin, std::vector<double> params)
    : plugin_(&plugin),
      params_(std::move(params)),
      state_((plugin.filter_state_size + sizeof(std::max_align_t) - 1) / sizeof(std::max_align_t)) {
  if (params_.size() != plugin.param_count) {
    throw std::invalid_argument(std::string("plugin '") + plugin.name + "': filter got " +
                                std::to_string(params_.size()) + " parameters, it declares " +
                                std::to_string(plugin.param_count));
  }
  reset();
}

void SignalFilter::reset() {
  if (!state_.empty()) std::memset(state_.data(), 0, state_.size() * sizeof(std::max_align_t));
  if (plugin_->filter_reset != nullptr) plugin_->filter_reset(state_.data(), params_.data());
}

LegSignals SignalFilter::step(const SensorFrame& frame, double activation) {
  LegSignals signal{};
  if (plugin_->filter_step != nullptr) {
    plugin_->filter_step(state_.data(), params_.data(), &frame, activation, signal.data());
  }
  return signal;
}

}  // namespace locomod
