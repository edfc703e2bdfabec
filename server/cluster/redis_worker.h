// `locomod worker`: serves rollout tasks from the Redis stream of a server started with --redis.
#pragma once

#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "server/cluster/redis_connection.h"
#include "server/execution/rollout_job.h"

namespace locomod {

/// Runs one task of a job (training or evaluation) given as its self-contained JSON.
class TaskRunner {
 public:
  virtual ~TaskRunner() = default;
  virtual RolloutOutcome run(const std::string& job_id, const std::string& job_json, const RolloutTask& task) = 0;
  /// True once the job is cached: run() may then be given an empty job_json.
  virtual bool knows(const std::string& job_id) = 0;
  /// The job ended: drop what is cached for it.
  virtual void forget(const std::string& job_id) = 0;
};

/// The real runner: one RolloutContext per job, built on first use and shared by the threads.
class ContextRunner : public TaskRunner {
 public:
  explicit ContextRunner(std::shared_ptr<const PluginRegistry> plugins) : plugins_(std::move(plugins)) {}
  RolloutOutcome run(const std::string& job_id, const std::string& job_json, const RolloutTask& task) override;
  bool knows(const std::string& job_id) override;
  void forget(const std::string& job_id) override;

 private:
  std::shared_ptr<const PluginRegistry> plugins_;
  std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const RolloutContext>> contexts_;
};

struct RedisWorkerOptions {
  std::string url = "redis://127.0.0.1:6379";
  std::string name;            // consumer name, unique per worker thread
  int claim_after_ms = 60000;  // a task pending this long on another worker is taken over
  int block_ms = 500;          // how long one read waits for a task (bounds how late stop is seen)
};

/// One consumer of the task stream: reads a task (XREADGROUP, or XAUTOCLAIM of one a dead
/// worker left idle), runs it, stores the result under (job, iteration, k), notifies, XACKs,
/// and takes the next task in that same round trip: on a machine whose cores the workers fill,
/// every round trip waits for Redis to be scheduled, so they are kept to two per task.
/// Tasks of jobs that ended (job key gone) or already done are acknowledged without running; a
/// job this worker cannot build (missing plugin, bad scene) is reported under its error key.
class RedisWorker {
 public:
  /// An entry read from the stream: its id and its "task" field.
  struct Entry {
    std::string id, task;
  };

  RedisWorker(RedisWorkerOptions options, TaskRunner& runner);
  /// Serves until `stop`; returns the number of rollouts it ran. Throws when Redis goes away.
  long serve(const std::atomic<bool>& stop);
  /// Takes and handles at most one task; false when there was none within block_ms.
  bool step();
  long rollouts() const { return rollouts_; }

 private:
  bool handle(const Entry& entry);
  void heartbeat();
  /// Hands a task taken but not started back to the stream, for a worker that is stopping.
  void give_back(const Entry& entry);

  RedisWorkerOptions options_;
  TaskRunner& runner_;
  RedisConnection redis_;
  long rollouts_ = 0;
  long long last_beat_ms_ = 0;
  std::optional<Entry> next_;  // taken with the previous result, not yet run
};

}  // namespace locomod
