#include "server/redis_protocol.h"

#include <stdexcept>

#include "core/json_intake.h"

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
