// The job server's scheduler: queues submitted jobs, trains them through the shared training
// loop, commits every iteration, and resumes unfinished jobs after a restart.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "server/execution/executor.h"
#include "server/jobs/job_check.h"
#include "server/jobs/job_store.h"
#include "server/jobs/runner_pool.h"
#include "server/jobs/weight_files.h"
#include "server/jobs/work_ids.h"

namespace locomod {

struct JobServiceOptions {
  std::string data_dir = "locomod-data";  // locomod.db and weights/
  int max_running = 4;                    // jobs trained at once; they share the executor's workers
  bool durable = false;                   // sync each commit to disk (see JobStore)
  double storage_retry_s = 5;             // how often a job paused by a full disk tries again
};

/// What a JobService tells as its jobs change, e.g. to the event stream. Each callback runs in the
/// thread that made the change (a request's or a training runner's), so it must not block.
struct JobEvents {
  /// The job's new summary: submitted, started, after each committed iteration, finished.
  std::function<void(const JobSummary&)> changed;
  /// A committed iteration: one element of JobService::curve().
  std::function<void(const std::string& id, const nlohmann::json& point)> iteration;
  std::function<void(const std::string& id)> removed;
  /// A line added to the job's log (JobService::log).
  std::function<void(const std::string& id, const JobLogLine& line)> logged;
};

/// `message` without the data folder's path or LOCOMOD_HOME's (given or canonical): what the
/// server stores and answers names files as the tree does, never where this machine keeps them.
std::string without_server_folders(const std::string& message, const std::string& data_dir);

/// Owns the job store and the server's RunnerPool, on which its lane of max_running runners
/// (evaluations and campaigns add theirs) takes the oldest queued job and drives run_training()
/// on it with an observer that commits every finished iteration in one transaction. Jobs left queued or running by an earlier process are resumed from their last
/// committed iteration when the service starts. A job whose commit finds no room (StorageFull)
/// is paused, not failed: it shows as paused with the reason, and tries again from its last
/// committed iteration every storage_retry_s until the write succeeds.
class JobService {
 public:
  JobService(JobServiceOptions options, std::shared_ptr<const PluginRegistry> plugins,
             std::shared_ptr<Executor> executor, JobEvents events = {});
  /// Abandons the iterations in progress; their jobs stay unfinished and resume next start. The
  /// services with lanes on its pool must be gone first.
  ~JobService();
  JobService(const JobService&) = delete;
  JobService& operator=(const JobService&) = delete;

  /// Validates a job file's JSON (paths confined to LOCOMOD_HOME) and queues it; returns its
  /// id. Throws JobError listing every bad field; nothing is stored then. A caller that gives
  /// the `id` (a job id, is_id) may submit again: a job that exists under it is kept as it is.
  /// StorageFull when the database has no room for it.
  /// `origin`: the campaign step that submits it, shown with the job.
  std::string submit(const nlohmann::json& job_file, const std::string& id = "", const JobOrigin& origin = {});
  /// What submit() would find wrong with the file, every field in one pass, without storing it.
  JobCheck check(const nlohmann::json& job_file) const;
  std::vector<JobSummary> list();
  /// The page of jobs `q` asks for (job_list_schema).
  ListPage<JobSummary> list(const ListQuery& q);
  /// Changes the job's notes and tags (JobStore::annotate) and tells events_.changed; false when
  /// there is no such job.
  bool annotate(const std::string& id, const JobNotes& change);
  std::optional<JobSummary> get(const std::string& id);
  nlohmann::json curve(const std::string& id) { return store_.curve(id); }
  /// What the server said about the job (submitted, started, each iteration, why it ended),
  /// its last kJobLogLines lines, oldest first.
  std::vector<JobLogLine> log(const std::string& id) { return store_.log_lines(id); }
  /// The stored job: {"job": the resolved job, "submitted": the job file}, if there is one.
  std::optional<nlohmann::json> definition(const std::string& id);
  /// The file of a weight set (latest, best_mean, best_max) once the job has one; throws
  /// std::invalid_argument for another kind.
  std::optional<std::string> weights_file(const std::string& id, const std::string& kind);
  /// Stops a queued or running job (a running one after at most its rollouts in flight) and
  /// marks it cancelled. False when there is no such job.
  bool cancel(const std::string& id);
  /// Cancels the job if needed and deletes it with its weight files. False when there is none.
  bool remove(const std::string& id);

  const PluginRegistry& plugins() const { return *plugins_; }
  /// The one pool of the server: evaluations and campaigns run their work on it too.
  RunnerPool& pool() { return pool_; }
  Executor& executor() { return *executor_; }
  /// Caps locomod.db at about `bytes` (0: no cap): beyond, writes fail as on a full disk. A
  /// quota for the jobs' data, and how tests fill the disk.
  void limit_storage(int64_t bytes) { store_.limit_size(bytes); }

 private:
  /// One run of the job on the pool: trains until done, cancelled or stopped; returns why to
  /// try again later when its progress found no room.
  std::optional<std::string> train(const std::string& id, const RunControl& control);
  /// The reason shown while the job waits for room to store its progress.
  std::string pause_reason(const std::string& why) const;
  /// Says `text` about the job in the server's log (spdlog, at `level`: info, warn or error; at
  /// debug when `routine`, as each iteration is) and in the job's own, and tells events_.logged.
  /// Never throws: a line that finds no room to be stored is only in the server's log.
  void note(const std::string& id, const std::string& level, const std::string& text, bool routine = false);
  /// Tells events_.changed the job's summary, if it still exists.
  void announce(const std::string& id);
  void set_status(const std::string& id, JobStatus status, const std::string& error = "");
  /// The summary as a client sees it: a paused job's status and reason are held by the pool, not stored.
  JobSummary shown(JobSummary job);

  JobServiceOptions options_;
  std::shared_ptr<const PluginRegistry> plugins_;
  std::shared_ptr<Executor> executor_;
  JobEvents events_;
  JobStore store_;
  WeightFiles weights_;
  RunnerPool pool_;
  RunnerPool::Lane lane_;  // after what its runs use: stops first
};

}  // namespace locomod
