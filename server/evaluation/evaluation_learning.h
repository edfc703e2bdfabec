// Learning curves of repeated training runs, read back from their log.csv files.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/learning_curve.h"
#include "server/evaluation/evaluation_plan.h"

namespace locomod {

/// The mean reward per iteration (column reward_mean) of a log.csv as RunDirectory writes it.
/// Throws std::runtime_error naming the file and the line for a missing column or a bad number.
std::vector<double> read_reward_curve(const std::string& log_csv);

/// The curves of one group of runs, their mean +- SD band and each run's iterations to 90 %
/// of its final improvement.
struct LearningCurves {
  std::string label;
  std::vector<std::string> runs;
  std::vector<std::vector<double>> curves;
  CurveBand band;
  std::vector<int> iterations_to_90pct;
};

/// The band and iterations to 90 % of the given curves (one per run, named by `runs`).
LearningCurves learning_curves(std::string label, std::vector<std::string> runs,
                               std::vector<std::vector<double>> curves);
/// Reads the curve of a learning run as the plan's names resolved it (a folder, or e.g. a job).
using CurveReader = std::function<std::vector<double>(const std::string& run)>;
/// The mean reward curve of a run folder: its log.csv.
std::vector<double> run_folder_curve(const std::string& folder);

/// Every learning group of a plan: the curves of `files`' runs (the plan with its names
/// resolved) read by `read`, named as `written` (the same plan, names as written) names them.
std::vector<LearningCurves> plan_learning(const EvalPlan& files, const EvalPlan& written,
                                          const CurveReader& read = run_folder_curve);
nlohmann::json to_json(const LearningCurves& c);

}  // namespace locomod
