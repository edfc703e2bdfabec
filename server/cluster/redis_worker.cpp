#include "server/cluster/redis_worker.h"

#include <hiredis/hiredis.h>

#include <chrono>
#include <optional>
#include <vector>

#include <spdlog/spdlog.h>

#include "core/json_intake.h"
#include "server/cluster/redis_protocol.h"

namespace locomod {

namespace rp = redis_protocol;

namespace {

long long now_ms() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

/// The first entry [id, [field, value, ...]] of a list of stream entries, if any.
std::optional<RedisWorker::Entry> first_entry(const redisReply* entries) {
  if (!entries || entries->type != REDIS_REPLY_ARRAY) return std::nullopt;
  for (size_t i = 0; i < entries->elements; ++i) {
    const redisReply* e = entries->element[i];
    // XAUTOCLAIM of Redis 6.2 lists entries deleted meanwhile as nil.
    if (e->type != REDIS_REPLY_ARRAY || e->elements != 2) continue;
    RedisWorker::Entry entry{reply_text(e->element[0]), ""};
    const redisReply* fields = e->element[1];
    for (size_t f = 0; fields && f + 1 < fields->elements; f += 2)
      if (reply_text(fields->element[f]) == "task") entry.task = reply_text(fields->element[f + 1]);
    return entry;
  }
  return std::nullopt;
}

/// The entry of an XREADGROUP reply on the one task stream, if any (nil when it timed out).
std::optional<RedisWorker::Entry> read_entry(const redisReply* read) {
  if (!read || read->type != REDIS_REPLY_ARRAY || read->elements == 0 || read->element[0]->elements != 2)
    return std::nullopt;
  return first_entry(read->element[0]->element[1]);
}

std::vector<std::string> read_command(const std::string& consumer, int block_ms) {
  std::vector<std::string> c = {"XREADGROUP", "GROUP", rp::kGroup, consumer, "COUNT", "1"};
  if (block_ms > 0) c.insert(c.end(), {"BLOCK", std::to_string(block_ms)});
  c.insert(c.end(), {"STREAMS", rp::kTasks, ">"});
  return c;
}

}  // namespace

RolloutOutcome ContextRunner::run(const std::string& job_id, const std::string& job_json, const RolloutTask& task) {
  std::shared_ptr<const RolloutContext> ctx;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = contexts_.find(job_id);
    if (it != contexts_.end()) ctx = it->second;
  }
  if (!ctx) {
    // Built outside the lock: other threads keep running rollouts of other jobs meanwhile.
    std::shared_ptr<const RolloutContext> built =
        rollout_context_from_json(parse_json_text(job_json, "job " + job_id), plugins_);
    std::lock_guard<std::mutex> lock(mutex_);
    ctx = contexts_.emplace(job_id, std::move(built)).first->second;
  }
  return ctx->run(task);
}

bool ContextRunner::knows(const std::string& job_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  return contexts_.count(job_id) > 0;
}

void ContextRunner::forget(const std::string& job_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  contexts_.erase(job_id);
}

RedisWorker::RedisWorker(RedisWorkerOptions options, TaskRunner& runner)
    : options_(std::move(options)), runner_(runner), redis_(options_.url, 5.0 + options_.block_ms / 1000.0) {
  ensure_consumer_group(redis_);
  heartbeat();
}

void RedisWorker::heartbeat() {
  const long long now = now_ms();
  if (now - last_beat_ms_ < rp::kWorkerTtlMs / 5) return;
  redis_.pipeline({{"ZADD", rp::kWorkers, std::to_string(now), options_.name},
                   {"ZREMRANGEBYSCORE", rp::kWorkers, "-inf", std::to_string(now - 10 * rp::kWorkerTtlMs)}});
  last_beat_ms_ = now;
}

long RedisWorker::serve(const std::atomic<bool>& stop) {
  while (!stop.load()) step();
  if (next_) give_back(*next_);
  next_.reset();
  redis_.command({"ZREM", rp::kWorkers, options_.name});
  return rollouts_;
}

void RedisWorker::give_back(const Entry& entry) {
  // A copy at the end of the stream is served by the others at once, where the taken entry
  // would wait claim_after_ms for XAUTOCLAIM; should both run, the keyed result makes it harmless.
  redis_.pipeline({{"XADD", rp::kTasks, "*", "task", entry.task},
                   {"XACK", rp::kTasks, rp::kGroup, entry.id},
                   {"XDEL", rp::kTasks, entry.id}});
}

bool RedisWorker::step() {
  heartbeat();
  std::optional<Entry> entry = std::move(next_);
  next_.reset();
  if (!entry) {
    // With nothing in hand, tasks a dead worker left behind come first: they hold up an
    // iteration already.
    const RedisReply claimed = redis_.command({"XAUTOCLAIM", rp::kTasks, rp::kGroup, options_.name,
                                               std::to_string(options_.claim_after_ms), "0-0", "COUNT", "1"});
    if (claimed->elements >= 2) entry = first_entry(claimed->element[1]);
  }
  if (!entry) entry = read_entry(redis_.command(read_command(options_.name, options_.block_ms)).get());
  if (!entry) return false;
  handle(*entry);
  return true;
}

bool RedisWorker::handle(const Entry& entry) {
  const std::vector<std::string> ack = {"XACK", rp::kTasks, rp::kGroup, entry.id};
  const std::vector<std::string> del = {"XDEL", rp::kTasks, entry.id};
  RolloutTask task;
  try {
    task = rollout_task_from_json(parse_json_text(entry.task, "task " + entry.id));
  } catch (const std::exception& e) {
    spdlog::warn("worker {}: dropping malformed task {}: {}", options_.name, entry.id, e.what());
    redis_.pipeline({ack, del});
    return false;
  }
  const std::string job = rp::job_key(task.job_id), results = rp::results_key(task.job_id, task.iteration);
  const std::string k = std::to_string(task.k);
  const bool cached = runner_.knows(task.job_id);
  const std::vector<RedisReply> state =
      redis_.pipeline({{cached ? "EXISTS" : "GET", job}, {"HEXISTS", results, k}});
  const bool job_gone = cached ? state[0]->integer == 0 : state[0]->type == REDIS_REPLY_NIL;
  if (job_gone || state[1]->integer == 1) {
    // The job ended, or another worker already stored this result: nothing left to do.
    if (job_gone) runner_.forget(task.job_id);
    redis_.pipeline({ack, del});
    return false;
  }
  rp::Result result;
  const auto start = std::chrono::steady_clock::now();
  try {
    result.outcome = runner_.run(task.job_id, cached ? "" : reply_text(state[0].get()), task);
  } catch (const std::exception& e) {
    // Rollouts never throw (a blow-up is a failed outcome): this worker cannot build the job
    // at all. Waiting would hang the job, so the server is told and fails it.
    spdlog::error("worker {}: cannot run job {}: {}", options_.name, task.job_id, e.what());
    redis_.pipeline({{"SET", rp::error_key(task.job_id), "worker " + options_.name + ": " + e.what(), "EX",
                      std::to_string(rp::kResultTtlS)},
                     ack,
                     del});
    return false;
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.worker = options_.name;
  const std::string done = rp::done_key(task.job_id, task.iteration), ttl = std::to_string(rp::kResultTtlS);
  const std::vector<RedisReply> stored = redis_.pipeline({{"HSET", results, k, rp::encode(result)},
                                                          {"EXPIRE", results, ttl},
                                                          {"RPUSH", done, k},
                                                          {"EXPIRE", done, ttl},
                                                          ack,
                                                          del,
                                                          read_command(options_.name, 0)});
  for (const RedisReply& r : stored)
    if (is_error(r.get())) throw std::runtime_error("redis " + options_.url + ": storing a result: " + reply_text(r.get()));
  next_ = read_entry(stored.back().get());
  ++rollouts_;
  return true;
}

}  // namespace locomod
