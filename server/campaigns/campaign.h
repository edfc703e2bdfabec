// A campaign: training jobs, derived weight sets and evaluations with their dependencies, as a
// campaign file lists them (docs/campaigns.md). Run locally by `locomod campaign` and on the job
// server by POST /campaigns; both read it through parse_campaign().
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/plugin_registry.h"
#include "server/evaluation/evaluation_cost.h"
#include "server/execution/training_job.h"

namespace locomod {

/// What a step makes: a training job's best weights, a weight set derived from another
/// (damped_gait, shifted_gait), or an evaluation report.
enum class StepKind { job, derive, eval };
const char* to_string(StepKind k);

/// How a derived step makes its weight set; to_string gives the step's key in the campaign file.
enum class DeriveRecipe { damped_gait, shifted_gait };
const char* to_string(DeriveRecipe r);

/// One step. Strings "@id" in its definition or `with` stand for step id's output (its weight
/// set; for an evaluation plan, where that weight set is).
struct CampaignStep {
  std::string id;
  StepKind kind = StepKind::job;
  std::string field;           // "steps[3]", for errors found later
  DeriveRecipe recipe = DeriveRecipe::damped_gait;  // for a derived step
  nlohmann::json definition;   // the job file's JSON, the derived step's object or the plan's JSON
  JobPaths paths;              // where the definition's relative paths resolve
  nlohmann::json with = nlohmann::json::object();  // fields of the definition replaced
  std::vector<std::string> after;  // every step this one needs: its "@" references and "after"
};

/// The weight set a job step passes on and a campaign keeps: kept_weight_set of its job with
/// `with` applied.
std::string step_weights_kind(const CampaignStep& step);

/// A validated campaign, its steps in an order where each comes after the steps it needs.
struct Campaign {
  std::string name;
  std::string description;
  std::vector<CampaignStep> steps;
  const CampaignStep* find(const std::string& id) const;
};

/// Reads a step's "job" or "eval" path: returns its JSON and sets the paths its own relative
/// paths resolve against. Throws std::runtime_error naming the file.
using DefinitionReader = std::function<nlohmann::json(const std::string& path, JobPaths& paths)>;

/// Validates a campaign file's JSON: its keys, unique step ids, references to existing steps
/// whose outputs fit (a weight set where a job needs one), no cycles, and every job as it will
/// be trained (each "@" reference stood in by a weight set of the behaviour and robot that step
/// makes), and every evaluation's cost within `eval_limits` (check_eval_cost, from its text;
/// nullptr: not checked, for a campaign read back whose steps are checked as they start).
/// Inline definitions resolve against `inline_paths`. Throws JobError (kind "campaign")
/// listing every problem.
Campaign parse_campaign(const nlohmann::json& j, const std::string& origin, const PluginRegistry& plugins,
                        const JobPaths& inline_paths, const DefinitionReader& read,
                        const EvalLimits* eval_limits);
/// Reads a campaign file; a step's "job" or "eval" path resolves against the campaign's folder.
Campaign read_campaign_file(const std::string& path, const PluginRegistry& plugins,
                            const EvalLimits& eval_limits = {});

/// The campaign file with every step's "job" or "eval" path replaced by that file's JSON, as a
/// job server takes a campaign (the files' own relative paths then resolve in the server's tree).
/// Throws std::runtime_error naming a file that is not there.
nlohmann::json inline_campaign_file(const std::string& path);

/// The step's definition with its "with" applied and every "@id" replaced by output(id).
nlohmann::json resolve_step(const CampaignStep& step, const std::function<nlohmann::json(const std::string&)>& output);

/// The weight set a derived step (damped_gait, shifted_gait) makes, from its resolved definition.
WeightSet derive_weights(const CampaignStep& step, const nlohmann::json& resolved);

}  // namespace locomod
