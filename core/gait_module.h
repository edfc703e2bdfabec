// Weight sets derived from a base gait without learning: a module that damps it (the starting
// point of a module that must first hold on, wall climbing) and the gait moved to another pose.
#pragma once

#include <map>
#include <string>

#include "core/weight_set.h"

namespace locomod {

/// The module that, added to `base`, scales the base's gait around each joint's mean by
/// (1 - damping): per joint (kernels weights each) W_m = damping * (mean(W_b) - W_b), so base +
/// module = mean + (1 - damping) * (W_b - mean). damping = 1 gives the base's constant stance, 0
/// the gait unchanged. `offset` (by joint group name, e.g. {"CF": 0.02}) is added to every weight
/// of its joint, moving the pose the gait is held around: base + module = mean + offset + (1 -
/// damping) * (W_b - mean), e.g. legs placed wider to press on walls. Throws
/// std::invalid_argument when damping is outside [0, 1], the base's weights are not whole joints
/// or an offset names no joint group of the base.
WeightSet damped_gait_module(const WeightSet& base, double damping, const std::string& behaviour,
                             const std::map<std::string, double>& offset = {});

/// The base gait held around another pose: a base weight set whose every weight of a joint group
/// named in `offset` is moved by that amount (e.g. a wider stance for a base learned narrow); the
/// other joints keep their bytes. Throws std::invalid_argument when `base` is not a base weight set,
/// its weights are not whole joints, `offset` is empty or names no joint group of the base.
WeightSet shifted_gait(const WeightSet& base, const std::map<std::string, double>& offset);

}  // namespace locomod
