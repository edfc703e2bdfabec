// The files an evaluation leaves: report.json, report.csv, report.html and the recordings with
// their replay pages. `locomod eval` and the job server's evaluations both write them here.
#pragma once

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "server/evaluation/evaluation_learning.h"
#include "server/evaluation/evaluation_plan.h"
#include "server/evaluation/evaluation_report.h"
#include "server/evaluation/evaluation_runner.h"
#include "server/evaluation/evaluation_summary.h"

namespace locomod {

/// What was written: the report (report.json's document) and its groups (for the table).
struct EvalReport {
  nlohmann::json json;
  std::vector<EvalGroup> groups;
};

/// Summarises the rollouts and writes every file of the report into `out` (created if needed),
/// each atomically. Pages that cannot be made (no template, no plotting library) are told to
/// `warn`; report.json and report.csv are always written. Recordings and their replay pages stop
/// at `recording_quota` bytes in all: one that would pass it is left out, and `warn` told.
/// `jobs`: the jobs whose weights the plan's names stand for (report_json).
EvalReport write_evaluation_report(const std::string& out, const EvalPlan& plan, const std::vector<EvalRollout>& rollouts,
                                   const std::vector<LearningCurves>& learning,
                                   const std::function<void(const std::string&)>& warn,
                                   double recording_quota = std::numeric_limits<double>::infinity(),
                                   const WeightJobs& jobs = {});

}  // namespace locomod
