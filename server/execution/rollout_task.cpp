#include "server/execution/rollout_task.h"

#include "core/metrics_json.h"

namespace locomod {

uint64_t rollout_seed(uint64_t job_seed, int iteration, int k) {
  // splitmix64 folded over the three numbers: well mixed, and the same on every machine.
  uint64_t x = job_seed;
  for (const uint64_t part : {uint64_t(uint32_t(iteration)), uint64_t(uint32_t(k))}) {
    x += 0x9E3779B97F4A7C15ull + part;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    x ^= x >> 31;
  }
  return x;
}

std::map<std::string, double> rollout_scene_params(const TrainingJob& job, uint64_t seed) {
  // A stream of its own (k = -1 is no rollout's), so the draws leave the CPG's start phase as it was.
  std::map<std::string, double> params = job.scene_params;
  int i = 0;
  for (const auto& [name, range] : job.scene_ranges) {
    const double u = double(rollout_seed(seed, i++, -1) >> 11) * 0x1.0p-53;  // uniform in [0, 1)
    params[name] = range.first + u * (range.second - range.first);
  }
  return params;
}

nlohmann::json to_json(const RolloutTask& t) {
  return {{"job", t.job_id}, {"iteration", t.iteration}, {"k", t.k}, {"weights", t.weights}, {"seed", t.seed}};
}

RolloutTask rollout_task_from_json(const nlohmann::json& j) {
  return {j.at("job").get<std::string>(), j.at("iteration").get<int>(), j.at("k").get<int>(),
          j.at("weights").get<std::vector<double>>(), j.at("seed").get<uint64_t>()};
}

nlohmann::json to_json(const RolloutOutcome& o) {
  nlohmann::json terms = nlohmann::json::array();
  for (const auto& [name, value] : o.reward.terms) terms.push_back({name, value});
  nlohmann::json j = {{"iteration", o.iteration}, {"k", o.k},          {"reward", o.reward.total},
          {"terms", terms},           {"metrics", to_json(o.metrics)}, {"failure", o.failure}};
  // Only an evaluation's outcomes carry them: a training result stays as small as it was.
  if (!o.rewards.is_null()) j["rewards"] = o.rewards;
  if (!o.recording.is_null()) j["recording"] = o.recording;
  return j;
}

RolloutOutcome rollout_outcome_from_json(const nlohmann::json& j) {
  RolloutOutcome o;
  o.iteration = j.at("iteration").get<int>();
  o.k = j.at("k").get<int>();
  o.reward.total = j.at("reward").get<double>();
  for (const nlohmann::json& t : j.at("terms")) o.reward.terms.emplace_back(t.at(0).get<std::string>(), t.at(1).get<double>());
  o.metrics = metrics_from_json(j.at("metrics"));
  o.failure = j.at("failure").get<std::string>();
  if (j.contains("rewards")) o.rewards = j["rewards"];
  if (j.contains("recording")) o.recording = j["recording"];
  return o;
}

}  // namespace locomod
