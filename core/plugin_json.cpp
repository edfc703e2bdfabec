#include "core/plugin_json.h"

#include "core/plugin_reward.h"

namespace locomod {

nlohmann::json describe_plugin(const Behaviour& b) {
  nlohmann::json params = nlohmann::json::array();
  for (const BehaviourParam& p : b.params) params.push_back({{"name", p.name}, {"default", p.value}, {"doc", p.doc}});
  nlohmann::json terms = nlohmann::json::array();
  for (const RewardTerm& t : b.reward) {
    nlohmann::json term = {{"term", t.name}, {"doc", t.doc}};
    if (t.code) term["code"] = true;
    else term["formula"] = t.formula;
    terms.push_back(term);
  }
  const char* filters[] = {"none", "activation", "code"};
  return {{"name", b.name},
          {"aliases", b.aliases},
          {"kind", b.kind},
          {"description", b.description},
          {"notes", b.notes},
          {"scene", b.scene},
          {"plans", b.plans},
          {"rollout_seconds", b.rollout_seconds},
          {"noise_sigma", b.noise_sigma},
          {"inhibits", b.inhibits},
          {"filter", filters[static_cast<int>(b.filter)]},
          {"params", params},
          {"reward", terms},
          {"manifest", b.manifest_file},
          {"library", b.library_file.empty() ? nlohmann::json() : nlohmann::json(b.library_file)}};
}

nlohmann::json describe_registry(const PluginRegistry& registry) {
  nlohmann::json plugins = nlohmann::json::array();
  for (const Behaviour& b : registry.behaviours()) plugins.push_back(describe_plugin(b));
  nlohmann::json common = nlohmann::json::object();
  for (const auto& [name, formula] : common_reward_quantities()) common[name] = formula;
  return {{"folders", registry.folders()},
          {"plugins", plugins},
          {"common_quantities", common},
          {"diagnostics", registry.diagnostics()}};
}

}  // namespace locomod
