// Plain data types shared by every layer: what a control step reads and writes, what a rollout
// measures and what a reward returns.
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "core/plugin_api.h"

namespace locomod {

constexpr int kLegs = LOCOMOD_LEGS;
constexpr int kJointGroups = 3;
/// The joint groups in the order of their weight blocks and of a leg's joints.
constexpr const char* kJointGroupNames[kJointGroups] = {"BC", "CF", "FT"};
constexpr int kJoints = kLegs * kJointGroups;
constexpr int kKernels = 20;
constexpr int kWeightsPerSet = kKernels * kJointGroups;  // 60, "indirect" tripod encoding

/// Sensor readings of one control step (see LocomodSensorFrame).
using SensorFrame = LocomodSensorFrame;
/// Everything a rollout measured (see LocomodRolloutMetrics).
using RolloutMetrics = LocomodRolloutMetrics;

/// Joint position targets of one control step in controller convention, ordered
/// BC0, CF0, FT0, BC1, ..., FT5 (radians; the robot layer applies signs and clamps).
using JointTargets = std::array<double, kJoints>;

/// Per-leg input signals S_n of one module (the paper's B_n neuron inputs).
using LegSignals = std::array<double, kLegs>;

/// A reward and the named terms it was made of.
struct RewardBreakdown {
  double total = 0.0;
  std::vector<std::pair<std::string, double>> terms;
};

}  // namespace locomod
