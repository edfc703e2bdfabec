#include "core/plugin_loader.h"

#include <dlfcn.h>

#include <cstddef>

#include "core/behaviour_manifest.h"

namespace locomod {

namespace {

// The descriptor as ABI 4 laid it out; plugins built before ABI 5 still return this.
struct Abi4Descriptor {
  uint32_t abi_version;
  const char* name;
  uint32_t filter_state_size;
  Abi4FilterReset filter_reset;
  decltype(LocomodPlugin::filter_step) filter_step;
  decltype(LocomodPlugin::reward_term) reward_term;
};

// The fields every descriptor of ABI 5 on must hold: header and name.
constexpr size_t kSmallestDescriptor = offsetof(LocomodPlugin, filter_state_size);
// A struct_size past this is no descriptor but garbage (the ABI would need hundreds of callbacks).
constexpr size_t kLargestDescriptor = 64 * 1024;

const char* kAbi3Change =
    ", in which a behaviour is a folder: manifest.json holds its name, kind, training defaults, inhibits, "
    "parameters and reward terms (formulas over the rollout metrics), and the library holds only code: "
    "filter_reset reads parameters by name with locomod_param(), filter_step no longer gets them, and "
    "reward_term computes only the terms the manifest marks \"code\". See docs/plugins.md and rebuild against "
    "this core/plugin_api.h";

}  // namespace

PluginCode code_of(const LocomodPlugin& p) {
  if (p.abi_version != 4) return PluginCode::from_descriptor(p);
  const auto& old = reinterpret_cast<const Abi4Descriptor&>(p);
  return PluginCode::from_abi4(old.name, old.filter_state_size, old.filter_reset, old.filter_step, old.reward_term);
}

std::string descriptor_problem(const LocomodPlugin& p) {
  const std::string speaks = ", this locomod speaks ABI " + std::to_string(LOCOMOD_PLUGIN_ABI_VERSION) + " (and 4)";
  if (p.abi_version == 2 || p.abi_version == 3)
    return "abi_version: plugin was built for ABI " + std::to_string(p.abi_version) + speaks + kAbi3Change;
  if (p.abi_version != LOCOMOD_PLUGIN_ABI_VERSION && p.abi_version != 4) {
    return "abi_version: plugin was built for ABI " + std::to_string(p.abi_version) + speaks +
           " (rebuild the plugin against this core/plugin_api.h)";
  }
  if (p.abi_version != 4 && (p.struct_size < kSmallestDescriptor || p.struct_size > kLargestDescriptor)) {
    return "struct_size: " + std::to_string(p.struct_size) + " is no descriptor size (expected sizeof(LocomodPlugin), " +
           std::to_string(sizeof(LocomodPlugin)) + " here; start the descriptor with LOCOMOD_PLUGIN_HEADER)";
  }
  const PluginCode normalised = code_of(p);
  const LocomodPlugin& code = normalised.abi();
  if (code.name == nullptr || !valid_behaviour_name(code.name)) {
    return "name: missing or not a name (letters, digits, '_' and '-', at most 64)";
  }
  if (code.filter_step == nullptr && code.filter_state_size != 0)
    return "filter_state_size: non-zero without filter_step";
  return "";
}

void PluginLibrary::Closer::operator()(void* handle) const { dlclose(handle); }

PluginLibrary::PluginLibrary(std::unique_ptr<void, Closer> handle, std::unique_ptr<const PluginCode> code,
                             std::string file)
    : handle_(std::move(handle)), code_(std::move(code)), file_(std::move(file)) {}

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
  return PluginLibrary(std::move(handle), std::make_unique<const PluginCode>(code_of(*descriptor)), path);
}

}  // namespace locomod
