// The job server's evaluations: plans submitted over HTTP (or by a campaign) run on the
// training executor, batch by batch, every batch committed to SQLite, and written out as the
// same report files as `locomod eval`.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "server/evaluation/evaluation_runner.h"
#include "server/execution/evaluation_work.h"
#include "server/jobs/eval_store.h"
#include "server/jobs/job_service.h"

namespace locomod {

/// A plan the server refuses, with every problem found (a 400 lists them), each naming its field.
class PlanError : public std::runtime_error {
 public:
  explicit PlanError(std::vector<std::string> problems);
  const std::vector<std::string>& problems() const { return problems_; }

 private:
  std::vector<std::string> problems_;
};

struct EvalServiceOptions {
  std::string data_dir = "locomod-data";  // the job service's: locomod.db, and evals/<id>/ for reports
  int max_running = 2;                    // evaluations run at once, beside the training jobs
  bool durable = false;                   // sync each commit to disk (see JobStore)
  size_t batch = kEvalBatch;              // rollouts per executor call and per commit
  EvalLimits limits;                      // a plan that costs more is refused (PlanError)
  double storage_retry_s = 5;             // an evaluation that found no room to store tries again after
  /// Told to_json(summary) after every change of state or progress, from the thread that made it
  /// (a runner, or the caller of submit or cancel).
  std::function<void(const nlohmann::json&)> on_change;
};

/// Owns the evaluation tables and a lane of max_running runners on a JobService's pool, whose
/// executor, plugins and jobs it uses: a plan's "job:<id>" names that job's best_mean weights (a
/// controller, baseline, module or replace entry) or its learning curve (a learning run).
/// Evaluations left queued or running by an earlier process resume when the service starts.
class EvalService {
 public:
  EvalService(EvalServiceOptions options, JobService& jobs);
  /// Abandons the batches in progress; their evaluations resume at the next start.
  ~EvalService();
  EvalService(const EvalService&) = delete;
  EvalService& operator=(const EvalService&) = delete;

  /// Validates a plan (the format of `locomod eval`; its cost within the limits, reckoned before
  /// anything is built; paths confined like a submitted job's, scenes and robots by name) and
  /// queues it; returns its id. `origin` names the plan in
  /// messages and in report.json. Throws PlanError; nothing is stored then.
  /// A caller that gives the `id` (an evaluation id, is_id) may submit again: an evaluation that exists
  /// under it is kept as it is.
  std::string submit(const nlohmann::json& plan, const std::string& origin = "submitted plan",
                     const std::string& id = "");
  /// "Evaluate this job's best weights with this plan": `plan` is a plan or the path of one
  /// under plans/ or jobs/ of LOCOMOD_HOME; the job's best_mean joins the plan's
  /// controller (a base replaces its base, a module its module of that behaviour or is added).
  /// Nothing when there is no such job; throws PlanError.
  std::optional<std::string> evaluate_job(const std::string& job_id, const nlohmann::json& plan);

  /// What a plan may cost here: the campaign service checks its evaluation steps against these.
  const EvalLimits& limits() const { return options_.limits; }
  std::vector<EvalSummary> list() { return store_.list(); }
  /// The page of evaluations `q` asks for (eval_list_schema).
  ListPage<EvalSummary> list(const ListQuery& q) { return store_.query(q); }
  std::optional<EvalSummary> get(const std::string& id) { return store_.get(id); }
  /// A file of a finished evaluation's report: report.html, report.json, report.csv or one of
  /// the recordings its report.json lists; nothing for any other name.
  std::optional<std::string> report_file(const std::string& id, const std::string& name);
  /// Stops a queued or running evaluation and marks it cancelled. False when there is none.
  bool cancel(const std::string& id);
  /// Cancels it if needed and deletes it with its report files. False when there is none.
  bool remove(const std::string& id);

 private:
  /// One run of the evaluation on the pool: batches until done, cancelled or stopped; returns
  /// why to try again later when a batch found no room.
  std::optional<std::string> run(const std::string& id, const RunControl& control);
  /// Writes the report of a finished evaluation and marks it done.
  void finish(const std::string& id, const EvalPlan& plan, const EvaluationWork& work, const nlohmann::json& learning,
              const std::map<int, RolloutOutcome>& done);
  /// Marks an evaluation cancelled while it waited; one that cannot be stored stays unfinished
  /// and resumes at the next start.
  void mark_cancelled(const std::string& id);
  void changed(const std::string& id);
  std::string report_dir(const std::string& id) const;

  EvalServiceOptions options_;
  JobService& jobs_;
  EvalStore store_;
  RunnerPool::Lane lane_;  // after what its runs use: stops first
};

}  // namespace locomod
