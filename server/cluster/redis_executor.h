// The scale-out executor: rollout tasks on a Redis stream, run by `locomod worker` processes.
#pragma once

#include <mutex>
#include <set>
#include <string>

#include "server/execution/executor.h"

namespace locomod {

/// A `locomod worker` as its heartbeats show it.
struct WorkerHeartbeat {
  std::string name;
  double last_seen = 0;  // Unix seconds of its last heartbeat
  bool alive = false;    // that heartbeat is recent enough for it to count in workers()
};

/// Publishes each job once (self-contained JSON under its key), adds an iteration's tasks to
/// the task stream and collects the results keyed by (job, iteration, k). Results already
/// there (from a run before a server crash, or a duplicate) are reused, never counted twice.
/// Every run() uses its own connection, so jobs on several threads proceed independently. A
/// lost connection (Redis restarted) is retried for a while, re-adding the missing tasks.
class RedisExecutor : public Executor {
 public:
  /// Connects once to check the URL and creates the consumer group; throws naming the URL.
  /// `retry_s`: how long run() keeps reconnecting before the job fails.
  explicit RedisExecutor(std::string url, double retry_s = 60);

  std::vector<RolloutOutcome> run(const std::string& job_id, const RolloutJob& job,
                                  const std::vector<RolloutTask>& tasks,
                                  const std::atomic<bool>* abandon) override;
  /// Deletes the job's key: workers then drop its remaining tasks.
  void forget(const std::string& job_id) override;
  /// Workers whose heartbeat is recent.
  int workers() const override;
  /// Every worker with a heartbeat in Redis (the dead ones until the workers prune them), most
  /// recent first. Throws naming the URL when Redis cannot be reached.
  std::vector<WorkerHeartbeat> heartbeats() const;

 private:
  std::vector<RolloutOutcome> attempt(const std::string& job_id, const RolloutJob& job,
                                      const std::vector<RolloutTask>& tasks, const std::atomic<bool>* abandon);

  std::string url_;
  double retry_s_;
  std::mutex mutex_;
  std::set<std::string> published_;
};

}  // namespace locomod
