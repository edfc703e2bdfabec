// Reading and writing weight sets as JSON (locomod format; import of the original's files).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "core/robot_layout.h"
#include "core/weight_set.h"

namespace locomod {

/// Reads a weight set: the locomod format, or the original implementation's RL_job_*.json
/// (behaviour taken from the file name). Throws std::runtime_error naming the file and field.
WeightSet read_weight_set(const std::string& path);

/// The locomod JSON form {"format": "locomod.weights", "version": 1, ...}.
nlohmann::json to_json(const WeightSet& w);

/// Parses the locomod JSON form; `origin` (usually the file path) is named in every error.
WeightSet weight_set_from_json(const nlohmann::json& j, const std::string& origin);

/// A short, stable name of the 60 weights (FNV-1a over their JSON text, as 16 hex digits): equal
/// for equal weights on any machine, different for a base that was re-learned.
std::string weight_fingerprint(const WeightSet& w);

/// A base set of `layout`'s robot in its neutral stance: every kernel of a joint group at the
/// group's stance weight, no rhythm yet (where a base's learning starts).
WeightSet stance_set(const RobotLayout& layout);

/// Why `w` cannot drive `layout`'s legs (other joint names, another joint count), or "" when it
/// can. Which robot a set was learned on is for the caller to judge: a set may be tried on a
/// robot of the same joints.
std::string layout_mismatch(const WeightSet& w, const RobotLayout& layout);

/// The largest magnitude a stored weight may have. Learned weights stay within a few units; a
/// huge one would overflow the motor layer's sums into NaN joint targets.
inline constexpr double kMaxWeightMagnitude = 1e3;

/// Writes atomically (temporary file in the same folder, then rename) so that a reader never
/// sees half a file.
void write_weight_set(const std::string& path, const WeightSet& w);

}  // namespace locomod
