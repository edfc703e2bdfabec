// One rollout's instance of a behaviour's signal filter.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "core/behaviour.h"
#include "core/robot_layout.h"
#include "core/types.h"

namespace locomod {

/// Maps each control step's SensorFrame to one signal S_n per leg of the robot, as the
/// behaviour's filter says: zeros (the base), the activation command on every leg (advanced
/// modules), or the library's filter, whose state (filter_state_size bytes) it owns. Copying it
/// copies the state, so a rollout can be forked.
class SignalFilter {
 public:
  /// `params` as from resolve_params(); throws std::invalid_argument on a count mismatch.
  /// Calls reset(), so a robot the filter refuses fails here.
  SignalFilter(const Behaviour& behaviour, std::vector<double> params, std::shared_ptr<const RobotView> robot);

  /// Zeroes the state and calls the library's filter_reset, as at the start of a rollout.
  /// Throws std::invalid_argument naming the behaviour, its library and the robot when the
  /// filter refuses the robot, with the reason it gave.
  void reset();
  /// One control step; activation is the module's high-level command (1 for sensory modules).
  /// Writes one signal per leg into `signal`, which must have that size.
  void step(const SensorFrame& frame, double activation, LegSignals& signal);
  /// The same, returning the signals (allocates: for tests and tools, not the control loop).
  LegSignals step(const SensorFrame& frame, double activation = 1.0);

  const Behaviour& behaviour() const { return *behaviour_; }

 private:
  const Behaviour* behaviour_;
  std::vector<double> params_;
  std::shared_ptr<const RobotView> robot_;
  std::vector<std::max_align_t> state_;  // max_align_t: any C struct the plugin declares fits
};

/// The parameters the library's filter_reset reads that `behaviour`'s manifest does not
/// declare (it runs the reset once on scratch state with the defaults, on `robot`); empty for
/// a filter that is not code.
std::vector<std::string> undeclared_filter_params(const Behaviour& behaviour, const RobotView& robot);

}  // namespace locomod
