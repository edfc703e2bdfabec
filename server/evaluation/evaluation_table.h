// The short table `locomod eval` prints: per case, point and controller, success and the
// metrics the case plots.
#pragma once

#include <string>
#include <vector>

#include "server/evaluation/evaluation_plan.h"
#include "server/evaluation/evaluation_summary.h"

namespace locomod {

/// One block per case: "point  controller  success [95% CI]  <metric mean +- sd>...", success
/// as "9/10 [60-98%]" (the Wilson interval), the metrics being the case's "plot" list
/// (success_rate is the success column) and distance_m.
std::string report_table(const EvalPlan& plan, const std::vector<EvalGroup>& groups);

}  // namespace locomod
