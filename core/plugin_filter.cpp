#include "core/plugin_filter.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "core/plugin_params.h"

namespace locomod {

namespace {

size_t state_words(const Behaviour& b) {
  const size_t bytes = b.filter == FilterSource::Code ? b.code->abi().filter_state_size : 0;
  return (bytes + sizeof(std::max_align_t) - 1) / sizeof(std::max_align_t);
}

}  // namespace

SignalFilter::SignalFilter(const Behaviour& behaviour, std::vector<double> params, std::shared_ptr<const RobotView> robot)
    : behaviour_(&behaviour), params_(std::move(params)), robot_(std::move(robot)) {
  if (behaviour.filter == FilterSource::Code && (!behaviour.code || !behaviour.code->abi().filter_step))
    throw std::invalid_argument("behaviour '" + behaviour.name + "': its manifest's filter is code, its library has none");
  ParamView check(behaviour, params_);  // throws on a count mismatch
  if (!robot_) throw std::invalid_argument("behaviour '" + behaviour.name + "': filter has no robot");
  state_.resize(state_words(behaviour));
  reset();
}

void SignalFilter::reset() {
  if (!state_.empty()) std::memset(state_.data(), 0, state_.size() * sizeof(std::max_align_t));
  if (behaviour_->filter != FilterSource::Code) return;
  const ParamView params(*behaviour_, params_);
  const std::string refusal = behaviour_->code->reset(state_.data(), params.get(), robot_->get());
  if (!refusal.empty())
    throw std::invalid_argument("behaviour '" + behaviour_->name + "' (" + behaviour_->library_file + ") refuses robot '" +
                                robot_->name() + "': " + refusal);
}

void SignalFilter::step(const SensorFrame& frame, double activation, LegSignals& signal) {
  switch (behaviour_->filter) {
    case FilterSource::None:
      std::fill(signal.begin(), signal.end(), 0.0);
      break;
    case FilterSource::Activation:
      std::fill(signal.begin(), signal.end(), activation);
      break;
    case FilterSource::Code:
      std::fill(signal.begin(), signal.end(), 0.0);
      behaviour_->code->abi().filter_step(state_.data(), robot_->get(), &frame, activation, signal.data());
      break;
  }
}

LegSignals SignalFilter::step(const SensorFrame& frame, double activation) {
  LegSignals signal(robot_->get()->leg_count);
  step(frame, activation, signal);
  return signal;
}

std::vector<std::string> undeclared_filter_params(const Behaviour& behaviour, const RobotView& robot) {
  if (behaviour.filter != FilterSource::Code || !behaviour.code || !behaviour.code->has_filter_reset()) return {};
  std::vector<double> defaults;
  for (const BehaviourParam& p : behaviour.params) defaults.push_back(p.value);
  const ParamView params(behaviour, defaults);
  std::vector<std::max_align_t> scratch(std::max<size_t>(state_words(behaviour), 1));
  behaviour.code->reset(scratch.data(), params.get(), robot.get());  // a refusal of the probe robot is no fault
  return params.unknown();
}

}  // namespace locomod
