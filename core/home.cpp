#include "core/home.h"

#include <cstdlib>
#include <filesystem>

namespace locomod {

std::string locomod_home() {
  const char* env = std::getenv("LOCOMOD_HOME");
  return env && *env ? std::string(env) : std::string(LOCOMOD_DEFAULT_HOME);
}

std::string resolve_data_file(const std::string& name_or_path, const std::string& folder) {
  namespace fs = std::filesystem;
  if (fs::exists(name_or_path) || name_or_path.find('/') != std::string::npos) return name_or_path;
  fs::path p = fs::path(locomod_home()) / folder / name_or_path;
  if (p.extension() != ".json") p += ".json";
  return p.string();
}

}  // namespace locomod
