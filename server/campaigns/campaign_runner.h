// `locomod campaign`: a campaign's steps run in this process, independent jobs side by side on
// one executor, each step's files in its own folder so that a second run continues the first.
#pragma once

#include <atomic>
#include <map>
#include <string>

#include "server/campaigns/campaign.h"
#include "server/execution/executor.h"
#include "server/training/training_loop.h"

namespace locomod {

/// Where a step is: waiting for the steps it needs, running, done, failed, or never to run
/// because a step it needs failed (skipped) or the run was stopped (stopped).
enum class StepState { waiting, running, done, failed, skipped, stopped };
const char* to_string(StepState s);

struct CampaignRunOptions {
  std::string out;    // step folders out/<id>/ and out/campaign.json
  int max_jobs = 0;   // training jobs side by side; <= 0: as many as the executor has workers
  EvalLimits eval_limits;  // an evaluation step whose plan costs more fails, saying so
};

/// Told what a campaign run does, from its threads (calls are serialised).
class CampaignProgress {
 public:
  virtual ~CampaignProgress() = default;
  virtual void step_changed(const CampaignStep& step, StepState state, const std::string& detail) = 0;
  virtual void iteration_done(const CampaignStep& step, const TrainingRun& run, const IterationRecord& record) = 0;
};

/// The file a step's output is in: out/<id>/best_mean.json (or best_holdout.json or latest.json,
/// step_weights_kind) for a job, out/<id>/weights.json for a derived set, out/<id>/report.json for
/// an evaluation.
std::string step_output_file(const std::string& out, const CampaignStep& step);

/// Runs every step once the steps it needs are done, the longest chains first; an evaluation
/// step as `locomod eval` runs its plan, on the same executor, its report in out/<id>/. A job step whose
/// folder holds the same job finished is not run again; one begun continues from its state.json
/// bit-identically. A failed step skips the steps that need it; the others go on. Once `stop`
/// turns true, running jobs stop after their rollouts in flight (their state stays, to continue)
/// and nothing new starts. Returns each step's final state.
std::map<std::string, StepState> run_campaign(const Campaign& campaign, Executor& executor,
                                              const PluginRegistry& plugins, const CampaignRunOptions& options,
                                              CampaignProgress& progress, const std::atomic<bool>* stop = nullptr);

}  // namespace locomod
