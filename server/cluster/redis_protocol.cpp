#include "server/cluster/redis_protocol.h"

#include <stdexcept>

#include "core/json_intake.h"
#include "server/cluster/redis_connection.h"

namespace locomod {

void ensure_consumer_group(RedisConnection& redis) {
  namespace rp = redis_protocol;
  // From id 0: tasks added before the first worker joined are still served.
  const std::vector<RedisReply> r = redis.pipeline({{"XGROUP", "CREATE", rp::kTasks, rp::kGroup, "0", "MKSTREAM"}});
  if (is_error(r[0].get()) && !is_error(r[0].get(), "BUSYGROUP"))
    throw std::runtime_error("redis " + redis.url() + ": cannot create consumer group: " + reply_text(r[0].get()));
}

}  // namespace locomod

namespace locomod::redis_protocol {

std::string encode(const Result& r) {
  return nlohmann::json{{"outcome", to_json(r.outcome)}, {"worker", r.worker}, {"seconds", r.seconds}}.dump();
}

Result decode_result(const std::string& text, const std::string& origin) {
  try {
    const nlohmann::json j = parse_json_text(text, origin);
    return {rollout_outcome_from_json(j.at("outcome")), j.at("worker").get<std::string>(), j.at("seconds").get<double>()};
  } catch (const std::exception& e) {
    throw std::runtime_error(origin + ": not a rollout result: " + e.what());
  }
}

}  // namespace locomod::redis_protocol
