// report.json of `locomod eval`: the plan as run, the summary per group and every rollout.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "server/evaluation/evaluation_learning.h"
#include "server/evaluation/evaluation_plan.h"
#include "server/evaluation/evaluation_runner.h"
#include "server/evaluation/evaluation_summary.h"

namespace locomod {

/// The jobs whose weights names of a plan stand for, as the job server knows them: "job:<id>" ->
/// {"id", "name"}. `locomod eval` has none.
using WeightJobs = std::map<std::string, nlohmann::json>;

/// {"format": "locomod.eval-report", "version": 1, "plan", "controllers", "cases" (with their
/// sweep points), "summary" (per controller, case and point: success rate and its 95 % Wilson
/// interval "success_ci95" [lo, hi], mean/sd of the summary metrics), "rollouts" (every
/// rollout's metrics), "learning", "recordings" (per recorded rollout: controller, case, point,
/// seed and its files under recordings/)}. A controller whose file or "replace" names one of
/// `jobs` says so in "jobs": [{"id", "name", "as": "controller" or "replace"}]. No times or host
/// names: the same plan gives the same document.
nlohmann::json report_json(const EvalPlan& plan, const std::vector<EvalRollout>& rollouts,
                           const std::vector<EvalGroup>& groups, const std::vector<LearningCurves>& learning,
                           const WeightJobs& jobs = {});

}  // namespace locomod
