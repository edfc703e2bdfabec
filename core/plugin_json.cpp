#include "core/plugin_json.h"

#include <sstream>

namespace locomod {

namespace {

nlohmann::json split_names(const std::string& list) {
  nlohmann::json names = nlohmann::json::array();
  std::stringstream stream(list);
  std::string name;
  while (std::getline(stream, name, ',')) names.push_back(name);
  return names;
}

}  // namespace

nlohmann::json describe_plugin(const LocomodPlugin& plugin) {
  nlohmann::json params = nlohmann::json::array();
  for (uint32_t i = 0; i < plugin.param_count; ++i) {
    const LocomodParam& p = plugin.params[i];
    params.push_back({{"name", p.name}, {"default", p.value}, {"doc", p.doc ? p.doc : ""}});
  }
  nlohmann::json terms = nlohmann::json::array();
  for (uint32_t i = 0; i < plugin.reward_term_count; ++i) terms.push_back(plugin.reward_terms[i]);
  return {{"name", plugin.name},
          {"kind", plugin.kind},
          {"description", plugin.description},
          {"scene", plugin.scene},
          {"rollout_seconds", plugin.rollout_seconds},
          {"noise_sigma", plugin.noise_sigma},
          {"inhibits", split_names(plugin.inhibits)},
          {"has_filter", plugin.filter_step != nullptr},
          {"params", params},
          {"reward_terms", terms}};
}

nlohmann::json describe_registry(const PluginRegistry& registry) {
  nlohmann::json plugins = nlohmann::json::array();
  for (const PluginLibrary& library : registry.plugins()) {
    nlohmann::json entry = describe_plugin(library.descriptor());
    entry["file"] = library.file();
    plugins.push_back(entry);
  }
  return {{"folders", registry.folders()},
          {"plugins", plugins},
          {"diagnostics", registry.diagnostics()}};
}

}  // namespace locomod
