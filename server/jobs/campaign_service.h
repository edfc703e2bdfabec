// Campaigns on the job server: each step becomes a job of the JobService once the steps it
// needs are done, with their best weights inline. A step's job (or evaluation) id follows from the campaign's
// and the step's, so a restarted server neither loses nor repeats a step.
#pragma once

#include <map>
#include <mutex>
#include <optional>
#include <string>

#include "server/campaigns/campaign.h"
#include "server/jobs/campaign_store.h"
#include "server/jobs/job_service.h"

namespace locomod {

class EvalService;

/// The id of the job that trains `step` of campaign `campaign`: a job id (is_id), bare for a
/// campaign stored with a bare id, so that its steps' jobs are found again.
std::string step_job_id(const std::string& campaign, const std::string& step);
/// The same for the evaluation of an evaluation step.
std::string step_eval_id(const std::string& campaign, const std::string& step);

/// Owns the campaigns table and a lane on the job service's pool that moves a running campaign on
/// (submits the steps whose inputs are done, marks the campaign done or failed) when it is
/// submitted and whenever a job or evaluation leaves the pool. Campaigns left running by an
/// earlier process go on when the service starts.
class CampaignService {
 public:
  /// Without `evals` a campaign's evaluation steps fail, saying so.
  CampaignService(JobService& jobs, const std::string& data_dir, EvalService* evals = nullptr);
  ~CampaignService();
  CampaignService(const CampaignService&) = delete;
  CampaignService& operator=(const CampaignService&) = delete;

  /// Validates a campaign whose jobs are inline (paths confined as for submitted jobs; each
  /// evaluation step's cost within the evaluation service's limits) and starts it; returns its id. Throws JobError (kind "campaign") listing every problem.
  std::string submit(const nlohmann::json& file);
  /// What GET /campaigns/{id} answers: the campaign and each step's state, job and error.
  std::optional<nlohmann::json> status(const std::string& id);
  /// A line per campaign: id, name, state, steps done and in all, times.
  nlohmann::json list();
  /// The lines of the page of campaigns `q` asks for (campaign_list_schema).
  ListPage<nlohmann::json> list(const ListQuery& q);
  /// Cancels the campaign's queued and running jobs; false when there is no such campaign.
  bool cancel(const std::string& id);
  /// Cancels, then deletes the campaign with its jobs; false when there is none.
  bool remove(const std::string& id);

 private:
  /// A step as GET /campaigns/{id} shows it; an empty state: not started ("waiting" or "skipped").
  struct StepView {
    std::string state, error;
    nlohmann::json job, eval;
  };
  const Campaign& campaign(const StoredCampaign& stored);
  /// A submitted campaign is checked whole (`check_costs`); one read back is not, so that a
  /// step that cannot run under this server's limits fails as it starts, saying why.
  Campaign parse(const nlohmann::json& file, bool check_costs) const;
  /// One pass over a campaign: with `submit_ready`, submits what is ready and records an end.
  /// Returns its status. Call with mutex_ held.
  nlohmann::json advance(const StoredCampaign& stored, bool submit_ready);
  /// The step's state from its job or evaluation, submitting it first when `ready`.
  StepView step(const StoredCampaign& stored, const Campaign& c, const CampaignStep& s, bool inputs_done, bool ready);
  StepView job_step(const StoredCampaign& stored, const Campaign& c, const CampaignStep& s, bool ready);
  StepView eval_step(const StoredCampaign& stored, const CampaignStep& s, bool ready);
  /// Stores the campaign's end once nothing of it is busy; returns its state and error.
  std::pair<std::string, std::string> conclude(const StoredCampaign& stored, bool over, int done, size_t steps,
                                               const std::string& failures);
  nlohmann::json output(const std::string& campaign_id, const Campaign& c, const std::string& step);
  /// The pool's run of a campaign: one pass that submits what is ready; returns why to try
  /// again when there was no room to store.
  std::optional<std::string> move_on(const std::string& id);
  /// Queues a pass over every running campaign (one already queued is not queued twice).
  void queue_running();

  JobService& jobs_;
  EvalService* evals_;
  std::string data_dir_;
  CampaignStore store_;
  std::mutex mutex_;  // guards parsed_ and refused_; held while a campaign is advanced
  std::map<std::string, Campaign> parsed_;
  /// "campaign/step" -> why the step's job or evaluation was refused: no job holds that reason.
  /// After a restart the campaign's own error keeps it.
  std::map<std::string, std::string> refused_;
  RunnerPool::Lane lane_;  // last: stops before the rest goes
};

}  // namespace locomod
