// `locomod home`: where this locomod finds its data and plugins, and what it found where.
#include <cstdio>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "core/home.h"
#include "core/plugin_registry.h"
#include "server/cli/commands.h"

namespace locomod::cli {
namespace {

namespace fs = std::filesystem;

/// The data folders `locomod home` reports, as resolve_data_file and job paths use them.
const char* const kDataFolders[] = {"robots", "environments", "jobs", "weights", "plans"};

/// The names under a folder: its JSON files without ".json", and its sub-folders; sorted.
std::vector<std::string> names_in(const fs::path& dir) {
  std::set<std::string> names;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const fs::path p = entry.path();
    if (p.extension() == ".json") names.insert(p.stem().string());
    else if (entry.is_directory()) names.insert(p.filename().string());  // jobs/morf/, a behaviour
  }
  return {names.begin(), names.end()};
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "(empty)" : out;
}

void print_data(const std::vector<std::string>& roots) {
  std::printf("data search path (a bare name is taken from the first folder that has it):\n");
  for (size_t i = 0; i < roots.size(); ++i) {
    std::error_code ec;
    const fs::path abs = fs::absolute(roots[i], ec);
    std::printf("  %zu. %s%s\n", i + 1, abs.lexically_normal().string().c_str(),
                fs::is_directory(roots[i], ec) ? "" : " (absent)");
  }
  for (const char* folder : kDataFolders) {
    std::set<std::string> seen;
    for (size_t i = 0; i < roots.size(); ++i) {
      const fs::path dir = fs::path(roots[i]) / folder;
      std::error_code ec;
      if (!fs::is_directory(dir, ec)) continue;
      std::vector<std::string> here, shadowed;
      for (const std::string& n : names_in(dir)) (seen.insert(n).second ? here : shadowed).push_back(n);
      std::printf("%s/ from %zu: %s\n", folder, i + 1, joined(here).c_str());
      if (!shadowed.empty()) std::printf("  (hidden by an earlier folder: %s)\n", joined(shadowed).c_str());
    }
  }
}

void print_plugins() {
  std::printf("behaviour folders (the first of a name wins):\n");
  for (const std::string& folder : PluginRegistry::default_folders()) {
    std::vector<std::string> behaviours;
    std::error_code ec;
    for (const std::string& n : names_in(folder))
      if (fs::is_regular_file(fs::path(folder) / n / "manifest.json", ec)) behaviours.push_back(n);
    std::printf("  %s: %s\n", folder.c_str(), fs::is_directory(folder, ec) ? joined(behaviours).c_str() : "(absent)");
  }
}

void run_home() {
  const std::string prefix = install_prefix();
  std::printf("locomod %s, %s\n", LOCOMOD_VERSION,
              prefix.empty() ? ("built from the source tree " + std::string(LOCOMOD_DEFAULT_HOME)).c_str()
                             : ("installed under " + prefix).c_str());
  std::printf("home (shipped robots, scenes, jobs, weights, plans): %s\n", locomod_home().c_str());
  print_data(data_search_path());
  print_plugins();
}

}  // namespace

void register_home(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "home", "Print where data is looked for (the current folder, LOCOMOD_PATH, ~/.local/share/locomod, then the "
              "shipped home) and where behaviours are, with what each folder holds");
  cmd->callback(run_home);
}

}  // namespace locomod::cli
