// An evaluation plan (`locomod eval PLAN.json`): which controllers run which cases, over
// which seeds and scene-parameter sweeps (docs/evaluation.md).
#pragma once

#include <cstdint>
#include <map>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "server/evaluation/evaluation_cost.h"
#include "sim/robot_config.h"
#include "sim/rollout_randomisation.h"

namespace locomod {

/// A controller under evaluation: a controller file or base weight set plus extra modules, and
/// weight sets that replace its base or its module of their behaviour.
struct EvalController {
  std::string label;
  std::string path;
  std::vector<std::string> modules;
  std::vector<std::string> replace;
};

/// Scene parameter values of one point of a case's sweep grid.
using SweepPoint = std::map<std::string, double>;

/// One scene run over seeds x every point of its sweep grid, optionally with modules taken
/// away before the start ("without") or in the middle of the run ("remove_at", a sensor fault).
struct EvalCase {
  std::string name;
  std::string field;  // "cases[2]", for errors found later
  std::string scene;
  double seconds = 6;
  bool stop_at_goal = false;  // a rollout ends when the body reaches the scene's goal
  std::vector<uint64_t> seeds;
  std::map<std::string, std::vector<double>> sweep;  // parameter -> values
  std::vector<std::string> without;
  std::map<std::string, double> remove_at;  // module -> time (s)
  std::vector<std::string> plot;            // metrics the report plots first
  std::vector<uint64_t> record;             // seeds whose rollouts are recorded (a subset of seeds)
  sim::RolloutRandomisation randomise;      // what each rollout draws from its seed, as in a job
  bool exact = false;  // nothing drawn but the start phase, and every phase run: rates are the scene's, not a sample's

  /// The grid of the sweep (one empty point when nothing is swept), last parameter fastest.
  std::vector<SweepPoint> points() const;
  bool records(uint64_t seed) const;
};

/// Training runs whose learning curves (log.csv) the report shows as mean +- SD.
struct LearningGroup {
  std::string label;
  std::vector<std::string> runs;  // run folders
};

/// A validated plan with every path resolved.
struct EvalPlan {
  std::string path;
  std::string name;
  std::string robot = sim::kDefaultRobot;
  EvalController controller;
  std::optional<EvalController> baseline;
  std::vector<EvalCase> cases;
  std::vector<LearningGroup> learning;

  /// Every controller evaluated, the plan's first, then the baseline.
  std::vector<EvalController> controllers() const;
};

/// "plate_height=0.05, friction=0.5", or "-" when nothing is swept.
std::string point_label(const SweepPoint& p);

/// The metrics a summary gives mean +- SD of: every number of RolloutMetrics (not the flags,
/// which success_rate covers, nor final_position), in the order of its JSON form.
const std::vector<std::string>& summary_metrics();

/// Metrics a plot or table may name: summary_metrics() plus "success_rate".
bool is_report_metric(const std::string& name);

/// What the names in a plan stand for. Each function returns what the plan runs with, or throws
/// std::runtime_error saying why the name is refused; the parser adds the plan and the field.
struct PlanNames {
  std::function<std::string(const std::string&)> file;          // controllers, modules, replace
  std::function<std::string(const std::string&)> learning_run;  // a learning group's run
  std::function<void(const std::string&)> scene;                // may refuse a scene name
  std::function<void(const std::string&)> robot;                // may refuse a robot name
};

/// `locomod eval`'s: paths against `folder`, then the data search path (core/home.h); a
/// learning run is a folder holding log.csv; any scene or robot.
PlanNames local_plan_names(const std::string& folder);
/// Every name as written, nothing looked up: to read back a plan whose names were checked when
/// it was submitted.
PlanNames names_as_written();

/// Checks {"format": "locomod.eval", "version": 1, ...}, then its cost against `limits`
/// (check_eval_cost, before anything is built), and resolves its names with `names`.
/// Scenes are loaded with every sweep point so that a bad parameter fails here. Throws
/// std::runtime_error naming `origin` and the field ("plan.json: cases[1].set.plate_height[2]:
/// expected a number").
EvalPlan parse_eval_plan(const nlohmann::json& j, const std::string& origin, const PlanNames& names,
                         const EvalLimits& limits = {});
/// With local_plan_names(folder).
EvalPlan parse_eval_plan(const nlohmann::json& j, const std::string& origin, const std::string& folder,
                         const EvalLimits& limits = {});
/// Reads and parses a plan file; its name defaults to the file's stem.
EvalPlan read_eval_plan(const std::string& path, const EvalLimits& limits = {});

}  // namespace locomod
