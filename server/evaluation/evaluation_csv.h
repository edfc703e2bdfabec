// report.csv of `locomod eval`: one row per rollout, for spreadsheets and plotting scripts.
#pragma once

#include <string>
#include <vector>

#include "server/evaluation/evaluation_plan.h"
#include "server/evaluation/evaluation_runner.h"

namespace locomod {

/// Columns: controller, case, scene, one column per parameter swept in any case (empty where a
/// case does not sweep it), seed, success, failure, then every metric (final_position as
/// final_x, final_y, final_z; flags as 0/1). Numbers in %.9g, text quoted when it has to be.
std::string report_csv(const EvalPlan& plan, const std::vector<EvalRollout>& rollouts);

}  // namespace locomod
