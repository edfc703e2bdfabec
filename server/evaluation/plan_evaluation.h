// A plan file evaluated end to end, as `locomod eval` and the Python module's evaluate() run it.
#pragma once

#include <functional>
#include <string>

#include "server/evaluation/evaluation_output.h"
#include "server/evaluation/evaluation_plan.h"
#include "server/evaluation/evaluation_runner.h"
#include "server/execution/executor.h"

namespace locomod {

/// A plan file read twice: with its paths as found (to run it) and as the file writes them (to
/// name them in its report, wherever it runs).
struct PlanFile {
  EvalPlan plan;
  EvalPlan written;
};

/// Reads `path` under `limits`; a non-empty `robot` replaces the plan's robot in both.
PlanFile read_plan_file(const std::string& path, const std::string& robot, const EvalLimits& limits);

/// Runs every rollout of the plan on `executor` in batches that keep every worker busy, then
/// writes the report into `out` (see write_evaluation_report).
EvalReport evaluate_plan(const PlanFile& file, const std::string& out, Executor& executor, const EvalProgress& progress,
                         const std::function<void(const std::string&)>& warn, double recording_quota);

}  // namespace locomod
