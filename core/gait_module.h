// A module weight set that damps a base gait: the starting point of a module that must first
// hold on (wall climbing) rather than walk.
#pragma once

#include <string>

#include "core/weight_set.h"

namespace locomod {

/// The module that, added to `base`, scales the base's gait around each joint's mean by
/// (1 - damping): per joint (kernels weights each) W_m = damping * (mean(W_b) - W_b), so base +
/// module = mean + (1 - damping) * (W_b - mean). damping = 1 gives the base's constant stance, 0
/// the gait unchanged. Throws std::invalid_argument when damping is outside [0, 1] or the base's
/// weights are not whole joints.
WeightSet damped_gait_module(const WeightSet& base, double damping, const std::string& behaviour);

}  // namespace locomod
