// Campaigns on the job server: each step becomes a job of the JobService once the steps it
// needs are done, with their best weights inline. A step's job id follows from the campaign's
// and the step's, so a restarted server neither loses nor repeats a step.
#pragma once

#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "server/campaigns/campaign.h"
#include "server/jobs/campaign_store.h"
#include "server/jobs/job_service.h"

namespace locomod {

class EvalService;

/// The id of the job that trains `step` of campaign `campaign` (is_job_id's form).
std::string step_job_id(const std::string& campaign, const std::string& step);

/// Owns the campaigns table and a thread that moves every running campaign on: it submits the
/// jobs whose inputs are done and marks campaigns done or failed. Campaigns left running by an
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
  /// Cancels the campaign's queued and running jobs; false when there is no such campaign.
  bool cancel(const std::string& id);
  /// Cancels, then deletes the campaign with its jobs; false when there is none.
  bool remove(const std::string& id);

 private:
  const Campaign& campaign(const StoredCampaign& stored);
  /// A submitted campaign is checked whole (`check_costs`); one read back is not, so that a
  /// step that cannot run under this server's limits fails as it starts, saying why.
  Campaign parse(const nlohmann::json& file, bool check_costs) const;
  /// One pass over a running campaign: submits what is ready, records an end. Returns its status.
  nlohmann::json advance(const StoredCampaign& stored, bool submit_ready);
  nlohmann::json output(const std::string& campaign_id, const Campaign& c, const std::string& step);
  void drive();

  JobService& jobs_;
  EvalService* evals_;
  std::string data_dir_;
  CampaignStore store_;
  std::mutex mutex_;  // guards parsed_, refused_, stopping_; held while a campaign is advanced
  std::map<std::string, Campaign> parsed_;
  /// "campaign/step" -> why the step's job or evaluation was refused: no job holds that reason.
  /// After a restart the campaign's own error keeps it.
  std::map<std::string, std::string> refused_;
  bool stopping_ = false;
  std::condition_variable wake_;
  std::thread driver_;  // last: stops before the rest goes
};

}  // namespace locomod
