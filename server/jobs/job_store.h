// The job database (SQLite, WAL): jobs, their iterations and rollouts. It is the source of truth
// of the server; weight files are derived from it.
#pragma once

#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "server/execution/iteration_record.h"
#include "server/execution/training_job.h"
#include "server/jobs/list_query.h"
#include "server/jobs/sqlite_db.h"
#include "server/jobs/store_table.h"

namespace locomod {

/// paused: held back by a full disk (StorageFull) and retried; never stored, as the disk has no
/// room for it: the database keeps the job queued or running, and a restart resumes it.
enum class JobStatus { queued, running, done, failed, cancelled, paused };
const char* to_string(JobStatus s);
JobStatus job_status_from_string(const std::string& s);
/// done, failed or cancelled: the job will not run again.
bool is_final(JobStatus s);

/// One row of the jobs table: what GET /jobs and GET /jobs/{id} report.
struct JobSummary {
  std::string id;
  std::string name, behaviour, robot;
  JobStatus status = JobStatus::queued;
  std::string error;
  int iteration = 0;   // finished iterations
  int iterations = 0;  // of the job
  std::optional<double> sigma;  // noise of the next iteration
  std::optional<double> mean_reward, best_mean_reward, best_max_reward;
  double seconds_per_iteration = 0;  // recent average, 0 before the first
  double created = 0, updated = 0;   // Unix seconds
  std::string notes;                 // the user's, free text
  std::vector<std::string> tags;     // the user's, sorted
  std::string campaign, step;        // the campaign and step that made the job, if one did
};

/// A change of the user's notes on a job: what is given replaces what was.
struct JobNotes {
  std::optional<std::string> notes;
  std::optional<std::vector<std::string>> tags;
};

/// One line of a job's log: when (Unix seconds), how grave ("info", "warn" or "error"), what.
struct JobLogLine {
  double time = 0;
  std::string level, text;
};

/// Where a job came from, when a campaign submitted it.
struct JobOrigin {
  std::string campaign, step;
};

/// What a job needs to (re)start: its resolved job and the state after its last iteration; and
/// the job file as it was submitted, for those who read the job's definition.
struct StoredJob {
  nlohmann::json job;        // to_json(TrainingJob)
  nlohmann::json state;      // RunProgress::state, null before the first iteration
  nlohmann::json submitted;  // the job file's JSON
};

/// All access to the job tables of locomod.db. Thread-safe: one connection behind a mutex
/// (commits are small).
class JobStore : public StoreTable<JobSummary> {
 public:
  /// Opens or creates the database; `durable` syncs every commit to disk (survives power loss,
  /// at one fsync per iteration) instead of only at WAL checkpoints (survives a process crash).
  /// Refuses (runtime_error naming the file) a file of zero bytes, one that is not an intact
  /// SQLite database, and another program's database; a missing file is a fresh database.
  explicit JobStore(const std::string& path, bool durable = false);
  /// Caps the database at about `bytes` (0: no cap); writes beyond throw StorageFull, as on a full disk.
  void limit_size(int64_t bytes);

  void create(const std::string& id, const TrainingJob& job, const nlohmann::json& submitted,
              const JobOrigin& origin = {});
  StoredJob load(const std::string& id);
  void set_status(const std::string& id, JobStatus status, const std::string& error = "");

  /// Commits one finished iteration in one transaction: its rollouts, the iteration row and
  /// the job's new state. Throws if the job is gone or the iteration was committed before.
  void commit_iteration(const RunProgress& run, const IterationRecord& record, double seconds);

  /// Replaces the job's notes and/or tags in one transaction; false when there is no such job.
  bool annotate(const std::string& id, const JobNotes& change);

  /// Appends a line to the job's log and drops what is older than its last kJobLogLines; a job
  /// that is gone gets none.
  void log(const std::string& id, const JobLogLine& line);
  /// The job's log, oldest first (empty for no such job).
  std::vector<JobLogLine> log_lines(const std::string& id);

  /// The learning curve: one object per committed iteration from `first_iteration` on, in order.
  nlohmann::json curve(const std::string& id, int first_iteration = 0);
  /// The rollouts of one iteration (reward, terms, failure), in rollout order.
  nlohmann::json rollouts(const std::string& id, int iteration);
};

/// How many lines of its log a job keeps: a line per iteration, the last ones matter.
constexpr int kJobLogLines = 500;

/// What GET /jobs filters (state, behaviour, robot, tag, campaign), sorts and searches by.
const ListSchema& job_list_schema();

}  // namespace locomod
