#include "core/plugin_loader.h"

#include <dlfcn.h>

#include <cmath>
#include <set>
#include <sstream>

namespace locomod {

namespace {

// Plugin names end up in job files, URLs and folder names: keep them to a safe alphabet.
bool valid_name(const std::string& name) {
  if (name.empty() || name.size() > 64) return false;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-';
    if (!ok) return false;
  }
  return true;
}

bool valid_kind(const std::string& kind) {
  return kind == "base" || kind == "primitive" || kind == "advanced";
}

std::string inhibits_problem(const std::string& inhibits) {
  if (inhibits.empty()) return "";
  std::stringstream list(inhibits);
  std::string item;
  while (std::getline(list, item, ',')) {
    if (!valid_name(item)) return "inhibits: '" + inhibits + "' is not a comma-separated list of names";
  }
  if (inhibits.back() == ',') return "inhibits: '" + inhibits + "' ends with a comma";
  return "";
}

std::string params_problem(const LocomodPlugin& p) {
  if (p.param_count > 0 && p.params == nullptr) return "params: NULL with param_count > 0";
  std::set<std::string> seen;
  for (uint32_t i = 0; i < p.param_count; ++i) {
    const LocomodParam& param = p.params[i];
    const std::string where = "params[" + std::to_string(i) + "]";
    if (param.name == nullptr || !valid_name(param.name)) return where + ".name: missing or not a name";
    if (!seen.insert(param.name).second) return where + ".name: duplicate '" + param.name + "'";
    if (!std::isfinite(param.value)) return where + " (" + param.name + ").value: not finite";
  }
  return "";
}

std::string terms_problem(const LocomodPlugin& p) {
  if (p.reward_term_count > 0 && p.reward_terms == nullptr) {
    return "reward_terms: NULL with reward_term_count > 0";
  }
  std::set<std::string> seen;
  for (uint32_t i = 0; i < p.reward_term_count; ++i) {
    const char* term = p.reward_terms[i];
    const std::string where = "reward_terms[" + std::to_string(i) + "]";
    if (term == nullptr || !valid_name(term)) return where + ": missing or not a name";
    if (!seen.insert(term).second) return where + ": duplicate '" + term + "'";
  }
  return "";
}

std::string filter_problem(const LocomodPlugin& p) {
  const std::string kind = p.kind;
  if (p.filter_step == nullptr) {
    if (kind != "base") return "filter_step: NULL, but a " + kind + " module needs a signal filter";
    if (p.filter_state_size != 0) return "filter_state_size: non-zero without filter_step";
  }
  return "";
}

}  // namespace

std::string descriptor_problem(const LocomodPlugin& p) {
  if (p.abi_version == 2) {
    return "abi_version: plugin was built for ABI 2, this locomod speaks ABI 3, in which a plugin runs "
           "on any legged robot: filter_reset, filter_step and reward receive the robot (its leg count, "
           "each leg's side, position and phase, its sizes), filter_step writes one signal per leg "
           "(robot->leg_count, no longer 6) and the sensor frame's foot arrays hold leg_count entries. "
           "Address legs by their tags, not their index, and rebuild against this core/plugin_api.h";
  }
  if (p.abi_version != LOCOMOD_PLUGIN_ABI_VERSION) {
    return "abi_version: plugin was built for ABI " + std::to_string(p.abi_version) +
           ", this locomod speaks ABI " + std::to_string(LOCOMOD_PLUGIN_ABI_VERSION) +
           " (rebuild the plugin against this core/plugin_api.h)";
  }
  if (p.name == nullptr || !valid_name(p.name)) {
    return "name: missing or not a name (letters, digits, '_' and '-', at most 64)";
  }
  if (p.kind == nullptr || !valid_kind(p.kind)) {
    return "kind: must be \"base\", \"primitive\" or \"advanced\"";
  }
  if (p.description == nullptr) return "description: NULL";
  if (p.scene == nullptr || p.scene[0] == '\0') return "scene: missing";
  if (!(p.rollout_seconds > 0.0) || !std::isfinite(p.rollout_seconds)) {
    return "rollout_seconds: must be finite and > 0";
  }
  if (!(p.noise_sigma >= 0.0) || !std::isfinite(p.noise_sigma)) {
    return "noise_sigma: must be finite and >= 0";
  }
  if (p.inhibits == nullptr) return "inhibits: NULL (use \"\" for none)";
  if (p.reward == nullptr) return "reward: NULL";
  for (const std::string& problem :
       {inhibits_problem(p.inhibits), params_problem(p), terms_problem(p), filter_problem(p)}) {
    if (!problem.empty()) return problem;
  }
  return "";
}

void PluginLibrary::Closer::operator()(void* handle) const { dlclose(handle); }

PluginLibrary::PluginLibrary(std::unique_ptr<void, Closer> handle, const LocomodPlugin* descriptor,
                             std::string file)
    : handle_(std::move(handle)), descriptor_(descriptor), file_(std::move(file)) {}

PluginLibrary PluginLibrary::open(const std::string& path) {
  // RTLD_LOCAL: two plugins may define the same helper symbols without clashing.
  std::unique_ptr<void, Closer> handle(dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL));
  if (!handle) {
    const char* why = dlerror();
    throw PluginLoadError(path + ": cannot load: " + (why ? why : "unknown dlopen error"));
  }
  dlerror();  // clear, so that a NULL symbol is told apart from a failed lookup
  void* symbol = dlsym(handle.get(), LOCOMOD_PLUGIN_ENTRY_NAME);
  if (symbol == nullptr) {
    throw PluginLoadError(path + ": no entry point '" LOCOMOD_PLUGIN_ENTRY_NAME
                          "' (export it with extern \"C\" and default visibility)");
  }
  auto entry = reinterpret_cast<LocomodPluginEntryFn>(symbol);
  const LocomodPlugin* descriptor = entry();
  if (descriptor == nullptr) {
    throw PluginLoadError(path + ": " LOCOMOD_PLUGIN_ENTRY_NAME " returned NULL");
  }
  const std::string problem = descriptor_problem(*descriptor);
  if (!problem.empty()) throw PluginLoadError(path + ": " + problem);
  return PluginLibrary(std::move(handle), descriptor, path);
}

}  // namespace locomod
