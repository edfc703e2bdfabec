#include "core/home.h"

#include <cstdlib>
#include <filesystem>

namespace locomod {

std::string locomod_home() {
  const char* env = std::getenv("LOCOMOD_HOME");
  return env && *env ? std::string(env) : std::string(LOCOMOD_DEFAULT_HOME);
}

std::string without_folder(std::string message, const std::string& folder) {
  std::error_code ec;
  const std::string given = std::filesystem::path(folder).lexically_normal().string();
  const std::string canonical = std::filesystem::canonical(folder, ec).string();
  for (std::string prefix : {given, canonical}) {
    if (prefix.empty()) continue;
    if (prefix.back() != '/') prefix += '/';
    for (size_t at = message.find(prefix); at != std::string::npos; at = message.find(prefix, at))
      message.erase(at, prefix.size());
  }
  return message;
}

std::string resolve_data_file(const std::string& name_or_path, const std::string& folder) {
  namespace fs = std::filesystem;
  std::error_code ec;  // a name the file system refuses (too long, say) is simply not there
  if (fs::exists(name_or_path, ec) || name_or_path.find('/') != std::string::npos) return name_or_path;
  fs::path p = fs::path(locomod_home()) / folder / name_or_path;
  if (p.extension() != ".json") p += ".json";
  return p.string();
}

std::string find_in_folders(const std::string& path, const std::vector<std::string>& folders, bool want_folder) {
  namespace fs = std::filesystem;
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
