#include "core/plugin_registry.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "core/behaviour_manifest.h"
#include "core/home.h"
#include "core/plugin_filter.h"
#include "core/plugin_package.h"
#include "core/plugin_reward.h"

namespace locomod {

namespace fs = std::filesystem;

namespace {

bool holds_manifest(const fs::path& folder) {
  std::error_code error;
  return fs::is_regular_file(folder / "manifest.json", error);
}

bool needs_code(const Behaviour& b) {
  return b.filter == FilterSource::Code ||
         std::any_of(b.reward.begin(), b.reward.end(), [](const RewardTerm& t) { return t.code; });
}

// Code is checked against its manifest on a small robot of four legs, two a side, so that a
// filter or term that reads an undeclared parameter is caught at load, not mid-training.
const RobotView& probe_robot() {
  static const RobotView view([] {
    RobotLayout layout;
    layout.robot = "probe";
    layout.joint_groups = {"hip", "knee"};
    for (int i = 0; i < 4; ++i) {
      LegLayout leg;
      leg.name = "leg" + std::to_string(i);
      leg.tags = {i < 2 ? 1 : -1, i % 2 == 0 ? LOCOMOD_LEG_FRONT : LOCOMOD_LEG_HIND, i % 2 == 0 ? 0.1 : -0.1, 0.5 * ((i + i / 2) % 2)};
      layout.legs.push_back(leg);
    }
    layout.walk_height_m = layout.width_m = layout.height_m = layout.leg_length_m = 0.1;
    return layout;
  }());
  return view;
}

}  // namespace

std::vector<std::string> PluginRegistry::default_folders() {
  std::vector<std::string> folders{plugin_home()};
  if (const char* path = std::getenv("LOCOMOD_PLUGIN_PATH")) {
    std::stringstream list(path);
    std::string folder;
    while (std::getline(list, folder, ':')) {
      if (!folder.empty()) folders.push_back(folder);
    }
  }
  return folders;
}

PluginRegistry PluginRegistry::load_default() { return load_from(default_folders()); }

PluginRegistry PluginRegistry::load_from(const std::vector<std::string>& folders, const PluginChecks& checks) {
  PluginRegistry registry;
  registry.folders_ = folders;
  for (const std::string& folder : folders) registry.load_folder(folder, checks);
  return registry;
}

void PluginRegistry::load_folder(const std::string& folder, const PluginChecks& checks) {
  if (holds_manifest(folder)) return add(folder, checks);
  std::error_code error;
  fs::directory_iterator it(folder, error);
  if (error) {
    diagnostics_.push_back(folder + ": plugin folder not readable: " + error.message());
    return;
  }
  std::vector<std::string> children;
  for (const fs::directory_entry& entry : it) {
    if (entry.is_directory() && holds_manifest(entry.path())) children.push_back(entry.path().string());
  }
  std::sort(children.begin(), children.end());
  for (const std::string& child : children) add(child, checks);
}

Behaviour PluginRegistry::load(const std::string& folder, const PluginChecks& checks, std::string& name) {
  Behaviour b = read_manifest((fs::path(folder) / "manifest.json").string());
  name = b.name;
  resolve_package_files(b, folder, checks);
  const fs::path library = fs::path(folder) / ("lib" + b.name + ".so");
  std::error_code error;
  if (fs::exists(library, error)) {
    libraries_.push_back(PluginLibrary::open(library.string()));
    b.code = &libraries_.back().code();
    b.library_file = library.string();
    if (b.name != b.code->abi().name)
      throw PluginLoadError(b.library_file + ": name: '" + b.code->abi().name + "', its manifest says '" + b.name + "'");
  } else if (needs_code(b)) {
    throw PluginLoadError(b.manifest_file + ": asks for code (a \"code\" filter or term), but " + library.string() +
                          " does not exist");
  }
  if (b.filter == FilterSource::Code && !b.code->abi().filter_step)
    throw PluginLoadError(b.library_file + ": filter_step: NULL, but the manifest's filter is \"code\"");
  const PluginChecks::Probe probe = [&b] {
    std::vector<std::string> problems = reward_problems(b, probe_robot());
    for (const std::string& param : undeclared_filter_params(b, probe_robot()))
      problems.push_back("filter: the library's filter_reset reads parameter '" + param + "', which the manifest does not declare");
    return problems;
  };
  const std::vector<std::string> problems = b.code ? checks.run_probe(b.library_file, probe) : probe();
  if (!problems.empty()) throw PluginLoadError(b.manifest_file + ": " + problems.front() +
                                               (problems.size() > 1 ? " (and " + std::to_string(problems.size() - 1) + " more)" : ""));
  return b;
}

void PluginRegistry::add(const std::string& folder, const PluginChecks& checks) {
  // The same folder may be listed twice (build folder also on LOCOMOD_PLUGIN_PATH): not a clash.
  std::error_code error;
  const std::string canonical = fs::weakly_canonical(folder, error).string();
  const std::string key = error ? folder : canonical;
  if (std::find(seen_folders_.begin(), seen_folders_.end(), key) != seen_folders_.end()) return;
  seen_folders_.push_back(key);
  const size_t libraries = libraries_.size();
  const auto close_new = [&] { libraries_.erase(libraries_.begin() + libraries, libraries_.end()); };
  std::string name = fs::path(folder).lexically_normal().filename().string();
  if (name.empty()) name = fs::path(folder).lexically_normal().parent_path().filename().string();
  try {
    Behaviour b = load(folder, checks, name);
    if (const Behaviour* earlier = find(b.name)) {
      diagnostics_.push_back(b.manifest_file + ": duplicate behaviour name '" + b.name + "', already loaded from " +
                             earlier->manifest_file + "; ignored");
      return close_new();
    }
    behaviours_.push_back(std::move(b));
  } catch (const std::exception& e) {
    diagnostics_.push_back(e.what());
    failed_.emplace_back(name, e.what());
    close_new();
  }
}

const Behaviour* PluginRegistry::find(const std::string& name) const {
  for (const Behaviour& b : behaviours_) {
    if (name == b.name) return &b;
  }
  for (const Behaviour& b : behaviours_) {
    if (std::find(b.aliases.begin(), b.aliases.end(), name) != b.aliases.end()) return &b;
  }
  return nullptr;
}

const Behaviour& PluginRegistry::get(const std::string& name) const {
  if (const Behaviour* b = find(name)) return *b;
  throw std::invalid_argument(why_missing(name));
}

std::string PluginRegistry::why_missing(const std::string& name) const {
  for (const auto& [failed, diagnostic] : failed_)
    if (failed == name) return "behaviour '" + name + "' did not load: " + diagnostic;
  return "unknown behaviour '" + name + "' (loaded: " + known_names() + ")";
}

std::string PluginRegistry::known_names() const {
  std::string names;
  for (const Behaviour& b : behaviours_) names += (names.empty() ? "" : ", ") + b.name;
  return names.empty() ? "none" : names;
}

}  // namespace locomod
