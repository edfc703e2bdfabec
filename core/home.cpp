#include "core/home.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>

namespace locomod {

namespace fs = std::filesystem;

std::string install_prefix() {
  // Found from where this code's file lies (the executable, or the Python module), so that an
  // unpacked package works wherever it is unpacked; a copied binary beside no share/ is a build's.
  static const std::string prefix = [] {
    Dl_info info{};
    if (dladdr(reinterpret_cast<void*>(&install_prefix), &info) == 0 || info.dli_fname == nullptr) return std::string();
    std::error_code ec;
    const fs::path file = fs::canonical(info.dli_fname, ec);
    if (ec) return std::string();
    for (fs::path p = file.parent_path(); p.has_relative_path(); p = p.parent_path())
      if (fs::is_directory(p / "share" / "locomod" / "robots", ec)) return p.string();
    return std::string();
  }();
  return prefix;
}

std::string locomod_home() {
  const char* env = std::getenv("LOCOMOD_HOME");
  if (env && *env) return env;
  const std::string prefix = install_prefix();
  return prefix.empty() ? std::string(LOCOMOD_DEFAULT_HOME) : prefix + "/share/locomod";
}

std::string plugin_home() {
  const std::string prefix = install_prefix();
  return prefix.empty() ? std::string(LOCOMOD_BUILD_PLUGIN_DIR) : prefix + "/lib/locomod/plugins";
}

std::vector<std::string> data_search_path() {
  std::vector<std::string> roots{"."};
  if (const char* path = std::getenv("LOCOMOD_PATH")) {
    const std::string all(path);
    for (size_t from = 0; from <= all.size();) {
      const size_t to = std::min(all.find(':', from), all.size());
      if (to > from) roots.push_back(all.substr(from, to - from));
      from = to + 1;
    }
  }
  const char* xdg = std::getenv("XDG_DATA_HOME");
  const char* home = std::getenv("HOME");
  if (xdg && *xdg)
    roots.push_back(std::string(xdg) + "/locomod");
  else if (home && *home)
    roots.push_back(std::string(home) + "/.local/share/locomod");
  roots.push_back(locomod_home());
  return roots;
}

std::vector<std::string> input_folders(const std::string& file_folder) {
  std::vector<std::string> folders{file_folder};
  for (std::string& root : data_search_path()) folders.push_back(std::move(root));
  return folders;
}

std::string without_folder(std::string message, const std::string& folder) {
  std::error_code ec;
  const std::string given = fs::path(folder).lexically_normal().string();
  const std::string canonical = fs::canonical(folder, ec).string();
  for (std::string prefix : {given, canonical}) {
    if (prefix.empty()) continue;
    if (prefix.back() != '/') prefix += '/';
    for (size_t at = message.find(prefix); at != std::string::npos; at = message.find(prefix, at))
      message.erase(at, prefix.size());
  }
  return message;
}

std::string resolve_data_file(const std::string& name_or_path, const std::string& folder) {
  std::error_code ec;  // a name the file system refuses (too long, say) is simply not there
  // A folder of that name (a scene called "base" beside a folder base/) is not the file meant.
  if (fs::is_regular_file(name_or_path, ec) || name_or_path.find('/') != std::string::npos) return name_or_path;
  fs::path name = fs::path(folder) / name_or_path;
  if (name.extension() != ".json") name += ".json";
  const std::string found = find_in_folders(name.string(), data_search_path());
  return found.empty() ? (fs::path(locomod_home()) / name).string() : found;
}

std::string find_in_folders(const std::string& path, const std::vector<std::string>& folders, bool want_folder) {
  const fs::path p(path);
  std::vector<fs::path> candidates;
  if (p.is_absolute())
    candidates.push_back(p);
  else
    for (const std::string& folder : folders) candidates.push_back(fs::path(folder) / p);
  std::error_code ec;  // a name the file system refuses (too long, say) is simply not there
  for (const fs::path& c : candidates)
    if (want_folder ? fs::is_directory(c, ec) : fs::is_regular_file(c, ec)) return c.lexically_normal().string();
  return "";
}

}  // namespace locomod
