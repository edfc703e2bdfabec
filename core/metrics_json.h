// RolloutMetrics as JSON: for `locomod rollout --json`, reports and results sent by workers.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/types.h"

namespace locomod {

/// Every field of the metrics under its own name (final_position as [x, y, z], flags as bools).
nlohmann::json to_json(const RolloutMetrics& m);
/// Every number of the metrics by the name to_json gives it (flags 0 or 1, final_position as
/// final_x/_y/_z): what a reward formula may read.
std::vector<std::pair<std::string, double>> metric_values(const RolloutMetrics& m);
/// The inverse of to_json; throws std::runtime_error naming a missing or mistyped field.
RolloutMetrics metrics_from_json(const nlohmann::json& j);

}  // namespace locomod
