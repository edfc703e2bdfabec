// RolloutMetrics as JSON: for `locomod rollout --json`, reports and results sent by workers.
#pragma once

#include <nlohmann/json.hpp>

#include "core/types.h"

namespace locomod {

/// Every field of the metrics under its own name (final_position as [x, y, z], flags as bools).
nlohmann::json to_json(const RolloutMetrics& m);
/// The inverse of to_json; throws std::runtime_error naming a missing or mistyped field.
RolloutMetrics metrics_from_json(const nlohmann::json& j);

}  // namespace locomod
