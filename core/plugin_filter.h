// One rollout's instance of a plugin's stateful signal filter.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "core/plugin_api.h"
#include "core/robot_layout.h"
#include "core/types.h"

namespace locomod {

/// Owns the filter state a plugin declared (filter_state_size bytes) for one rollout and maps
/// each control step's SensorFrame to one signal S_n per leg of the robot. Copying it copies
/// the state, so a rollout can be forked. A plugin without a filter yields zeros.
class SignalFilter {
 public:
  /// `params` as from resolve_params(); throws std::invalid_argument on a count mismatch.
  /// Calls reset().
  SignalFilter(const LocomodPlugin& plugin, std::vector<double> params, std::shared_ptr<const RobotView> robot);

  /// Zeroes the state and calls the plugin's filter_reset, as at the start of a rollout.
  void reset();
  /// One control step; activation is the module's high-level command (1 for sensory modules).
  /// Writes one signal per leg into `signal`, which must have that size.
  void step(const SensorFrame& frame, double activation, LegSignals& signal);
  /// The same, returning the signals (allocates: for tests and tools, not the control loop).
  LegSignals step(const SensorFrame& frame, double activation = 1.0);

  const LocomodPlugin& plugin() const { return *plugin_; }

 private:
  const LocomodPlugin* plugin_;
  std::vector<double> params_;
  std::shared_ptr<const RobotView> robot_;
  std::vector<std::max_align_t> state_;  // max_align_t: any C struct the plugin declares fits
};

}  // namespace locomod
