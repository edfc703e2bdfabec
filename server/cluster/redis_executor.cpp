#include "server/cluster/redis_executor.h"

#include <hiredis/hiredis.h>

#include <chrono>
#include <map>
#include <stdexcept>
#include <thread>

#include <spdlog/spdlog.h>

#include "server/cluster/redis_connection.h"
#include "server/cluster/redis_protocol.h"

namespace locomod {

namespace rp = redis_protocol;

RedisExecutor::RedisExecutor(std::string url, double retry_s) : url_(std::move(url)), retry_s_(retry_s) {
  RedisConnection redis(url_);
  ensure_consumer_group(redis);
}

std::vector<RolloutOutcome> RedisExecutor::run(const std::string& job_id, const RolloutJob& job,
                                               const std::vector<RolloutTask>& tasks,
                                               const std::atomic<bool>* abandon) {
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::duration<double>(retry_s_);
  for (;;) {
    try {
      return attempt(job_id, job, tasks, abandon);
    } catch (const RedisIoError& e) {
      // Starting over is safe: stored results are kept, tasks re-added at most run twice.
      if (std::chrono::steady_clock::now() > give_up || (abandon && abandon->load())) throw;
      spdlog::warn("job {}: {}; retrying", job_id, e.what());
      {
        std::lock_guard<std::mutex> lock(mutex_);
        published_.erase(job_id);  // a restarted Redis may have lost the job
      }
      std::this_thread::sleep_for(std::chrono::seconds(1));
    }
  }
}

std::vector<RolloutOutcome> RedisExecutor::attempt(const std::string& job_id, const RolloutJob& job,
                                                   const std::vector<RolloutTask>& tasks,
                                                   const std::atomic<bool>* abandon) {
  if (tasks.empty()) return {};
  const int iteration = tasks.front().iteration;
  RedisConnection redis(url_);
  ensure_consumer_group(redis);  // a restarted Redis has lost it too
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!published_.count(job_id)) {
      redis.command({"SET", rp::job_key(job_id), job.to_json().dump()});
      published_.insert(job_id);
    }
  }
  const std::string results = rp::results_key(job_id, iteration), done = rp::done_key(job_id, iteration);

  // Results an earlier attempt got stored are kept; only the missing tasks are added.
  std::set<int> wanted, stored;
  for (const RolloutTask& t : tasks) wanted.insert(t.k);
  const RedisReply keys = redis.command({"HKEYS", results});
  for (size_t i = 0; i < keys->elements; ++i) stored.insert(std::stoi(reply_text(keys->element[i])));
  std::vector<std::vector<std::string>> adds;
  for (const RolloutTask& t : tasks)
    if (!stored.count(t.k)) adds.push_back({"XADD", rp::kTasks, "*", "task", to_json(t).dump()});
  for (const RedisReply& r : redis.pipeline(adds))
    if (is_error(r.get())) throw std::runtime_error("redis " + url_ + ": XADD: " + reply_text(r.get()));

  // Block on the notification list rather than poll: one round trip per result. The timeout
  // bounds how late a cancel or a worker's error is seen, and recounts the stored results in
  // case a notification was lost with a restarted Redis.
  while (stored.size() < wanted.size()) {
    if (abandon && abandon->load()) return {};
    const RedisReply popped = redis.command({"BLPOP", done, "0.1"});
    if (popped->type == REDIS_REPLY_ARRAY && popped->elements == 2) {
      const int k = std::stoi(reply_text(popped->element[1]));
      if (wanted.count(k)) stored.insert(k);
      continue;
    }
    const std::vector<RedisReply> progress = redis.pipeline({{"HLEN", results}, {"GET", rp::error_key(job_id)}});
    if (progress[1]->type == REDIS_REPLY_STRING) throw std::runtime_error(reply_text(progress[1].get()));
    if (progress[0]->integer >= static_cast<long long>(tasks.size())) break;
  }

  const RedisReply all = redis.command({"HGETALL", results});
  std::map<int, RolloutOutcome> by_k;
  for (size_t i = 0; i + 1 < all->elements; i += 2) {
    rp::Result r = rp::decode_result(reply_text(all->element[i + 1]), results);
    by_k[std::stoi(reply_text(all->element[i]))] = std::move(r.outcome);
  }
  std::vector<RolloutOutcome> out;
  for (const RolloutTask& t : tasks) {
    const auto it = by_k.find(t.k);
    if (it == by_k.end() || it->second.iteration != iteration || it->second.k != t.k)
      throw std::runtime_error("redis " + url_ + ": " + results + " lacks a result for rollout " + std::to_string(t.k));
    out.push_back(std::move(it->second));
  }
  redis.pipeline({{"DEL", results}, {"DEL", done}});
  return out;
}

void RedisExecutor::forget(const std::string& job_id) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    published_.erase(job_id);
  }
  RedisConnection redis(url_);
  redis.pipeline({{"DEL", rp::job_key(job_id)}, {"DEL", rp::error_key(job_id)}});
}

int RedisExecutor::workers() const {
  try {
    RedisConnection redis(url_, 1.0);
    const long long now = std::chrono::duration_cast<std::chrono::milliseconds>(
                              std::chrono::system_clock::now().time_since_epoch()).count();
    return static_cast<int>(
        redis.command({"ZCOUNT", rp::kWorkers, std::to_string(now - rp::kWorkerTtlMs), "+inf"})->integer);
  } catch (const std::exception&) {
    return 0;  // Redis unreachable: no worker can serve either
  }
}

std::vector<WorkerHeartbeat> RedisExecutor::heartbeats() const {
  RedisConnection redis(url_, 1.0);
  const RedisReply reply = redis.command({"ZREVRANGE", rp::kWorkers, "0", "-1", "WITHSCORES"});
  const double now_ms = std::chrono::duration<double, std::milli>(std::chrono::system_clock::now().time_since_epoch()).count();
  std::vector<WorkerHeartbeat> out;
  for (size_t i = 0; i + 1 < reply->elements; i += 2) {
    WorkerHeartbeat w;
    w.name = reply_text(reply->element[i]);
    const double ms = std::stod(reply_text(reply->element[i + 1]));
    w.last_seen = ms / 1000;
    w.alive = ms >= now_ms - rp::kWorkerTtlMs;
    out.push_back(std::move(w));
  }
  return out;
}

}  // namespace locomod
