// What the server and `locomod worker` processes agree on in Redis: key names and records.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "server/execution/rollout_task.h"

namespace locomod::redis_protocol {

/// Stream of rollout tasks (field "task": to_json(RolloutTask)), read by one consumer group.
inline const std::string kTasks = "locomod:tasks";
inline const std::string kGroup = "locomod-workers";
/// Sorted set: worker name -> last heartbeat (Unix ms).
inline const std::string kWorkers = "locomod:workers";
/// A worker counts as alive this long after its last heartbeat.
constexpr long long kWorkerTtlMs = 15000;
/// Results and notifications expire so that a late duplicate leaves nothing behind for long.
constexpr int kResultTtlS = 3600;

/// The self-contained job (to_json(TrainingJob)); deleted when the job ends, which tells
/// workers to drop its remaining tasks.
inline std::string job_key(const std::string& job) { return "locomod:job:" + job; }
/// Hash k -> result of one iteration: keyed, so a task done twice writes the same entry.
inline std::string results_key(const std::string& job, int iteration) {
  return "locomod:results:" + job + ":" + std::to_string(iteration);
}
/// List a worker pushes k to after storing a result, so the server can block instead of poll.
inline std::string done_key(const std::string& job, int iteration) {
  return "locomod:done:" + job + ":" + std::to_string(iteration);
}

/// Why a worker could not run the job at all (e.g. a plugin it lacks); the server fails the job.
inline std::string error_key(const std::string& job) { return "locomod:error:" + job; }

/// A result entry: the outcome plus who ran it and how long it took (for throughput reports).
struct Result {
  RolloutOutcome outcome;
  std::string worker;
  double seconds = 0;
};
std::string encode(const Result& r);
/// Throws std::runtime_error naming `origin` when the entry is not a result.
Result decode_result(const std::string& text, const std::string& origin);

}  // namespace locomod::redis_protocol

namespace locomod {

class RedisConnection;

/// Creates the task stream's consumer group if it does not exist yet (server and workers both
/// call it, whoever comes first).
void ensure_consumer_group(RedisConnection& redis);

}  // namespace locomod
