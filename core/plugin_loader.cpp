#include "core/plugin_loader.h"

#include <dlfcn.h>

#include "core/behaviour_manifest.h"

namespace locomod {

std::string descriptor_problem(const LocomodPlugin& p) {
  if (p.abi_version == 2 || p.abi_version == 3) {
    return "abi_version: plugin was built for ABI " + std::to_string(p.abi_version) +
           ", this locomod speaks ABI 4, in which a behaviour is a folder: manifest.json holds its name, kind, "
           "training defaults, inhibits, parameters and reward terms (formulas over the rollout metrics), and the "
           "library holds only code: filter_reset reads parameters by name with locomod_param(), filter_step no "
           "longer gets them, and reward_term computes only the terms the manifest marks \"code\". See "
           "docs/plugins.md and rebuild against this core/plugin_api.h";
  }
  if (p.abi_version != LOCOMOD_PLUGIN_ABI_VERSION) {
    return "abi_version: plugin was built for ABI " + std::to_string(p.abi_version) +
           ", this locomod speaks ABI " + std::to_string(LOCOMOD_PLUGIN_ABI_VERSION) +
           " (rebuild the plugin against this core/plugin_api.h)";
  }
  if (p.name == nullptr || !valid_behaviour_name(p.name)) {
    return "name: missing or not a name (letters, digits, '_' and '-', at most 64)";
  }
  if (p.filter_step == nullptr && p.filter_state_size != 0) return "filter_state_size: non-zero without filter_step";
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
