// The server's evaluations in SQLite (tables evals and eval_rollouts of locomod.db): each
// evaluation's plan and self-contained work, and every finished rollout, so that an evaluation
// cut short by a crash resumes where it was and ends with the same report.
#pragma once

#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "server/execution/rollout_task.h"
#include "server/jobs/job_store.h"
#include "server/jobs/sqlite_db.h"
#include "server/jobs/store_table.h"

namespace locomod {

/// One row of the evals table: what GET /evals and GET /evals/{id} report.
struct EvalSummary {
  std::string id, name;
  JobStatus status = JobStatus::queued;
  std::string error;
  int done = 0, total = 0;          // rollouts finished, of the evaluation
  double created = 0, updated = 0;  // Unix seconds
};

/// GET /evals/{id}: {"id", "name", "state", "done", "total", "error", "created", "updated"}, plus
/// "report" (the links of report.html, .json and .csv) once done.
nlohmann::json to_json(const EvalSummary& e);

/// What an evaluation needs to (re)start.
struct StoredEval {
  std::string origin;       // the plan's name in messages and report.json's plan.path
  nlohmann::json plan;      // the plan as it runs, its names as written (names_as_written)
  nlohmann::json work;      // to_json(EvaluationWork): the weights inline
  nlohmann::json learning;  // [{"label", "runs", "curves"}], read at submission
  std::map<int, RolloutOutcome> outcomes;  // finished rollouts by index
};

/// All access to the evaluation tables. Thread-safe: its own connection behind a mutex, beside
/// JobStore's on the same file (WAL; SqliteDb waits for the other's commits).
class EvalStore : public StoreTable<EvalSummary> {
 public:
  explicit EvalStore(const std::string& path, bool durable = false);

  void create(const std::string& id, const std::string& name, const StoredEval& eval, int total);
  StoredEval load(const std::string& id);
  void set_status(const std::string& id, JobStatus status, const std::string& error = "");
  /// Stores a batch of finished rollouts and the new count in one transaction. A rollout stored
  /// before (a batch run again after a crash) keeps its first outcome, which is the same.
  void commit_rollouts(const std::string& id, const std::vector<RolloutOutcome>& outcomes);
};

/// What GET /evals filters (state), sorts and searches (name, id) by.
const ListSchema& eval_list_schema();

}  // namespace locomod
