// Plain data types shared by every layer: what a control step reads and writes, what a rollout
// measures and what a reward returns.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/plugin_api.h"

namespace locomod {

/// RBF kernels of the premotor network; a weight set has kKernels weights per joint of a leg.
constexpr int kKernels = 20;

/// Sensor readings of one control step (see LocomodSensorFrame).
using SensorFrame = LocomodSensorFrame;
/// Everything a rollout measured (see LocomodRolloutMetrics).
using RolloutMetrics = LocomodRolloutMetrics;

/// Joint position targets of one control step in controller convention, leg by leg and within
/// a leg in the robot's joint-group order (radians; the robot layer applies signs, zeros and
/// clamps). Sized by the robot: legs x joints per leg.
using JointTargets = std::vector<double>;

/// Per-leg input signals S_n of one module (the paper's B_n neuron inputs), one per leg.
using LegSignals = std::vector<double>;

/// A reward and the named terms it was made of.
struct RewardBreakdown {
  double total = 0.0;
  std::vector<std::pair<std::string, double>> terms;
};

}  // namespace locomod
