#include "core/plugin_package.h"

#include <filesystem>
#include <stdexcept>

#include "core/home.h"
#include "core/json_fields.h"
#include "core/json_intake.h"

namespace locomod {

namespace fs = std::filesystem;

namespace {

// `<folder>/<name>` as an absolute path when it is a file there, else "".
std::string beside(const std::string& folder, const std::string& name) {
  std::error_code error;  // a name the file system refuses is simply not there
  const fs::path p = fs::absolute(fs::path(folder) / name, error).lexically_normal();
  return !error && fs::is_regular_file(p, error) ? p.string() : "";
}

// The tree's scene of that name. Not resolve_data_file(), which prefers a file of the name in the
// working folder: a weight file called obstacle.json there must not stand in for the scene.
std::string tree_scene(const std::string& name) {
  fs::path p = fs::path(locomod_home()) / "environments" / name;
  if (p.extension() != ".json") p += ".json";
  return p.string();
}

std::string resolve_scene(const Behaviour& b, const std::string& folder, const PluginChecks& checks) {
  std::string path = beside(folder, b.scene);
  const bool in_folder = !path.empty();
  std::error_code error;
  if (!in_folder) path = tree_scene(b.scene);
  if (!fs::is_regular_file(path, error))
    throw std::runtime_error(b.manifest_file + ": training.scene: '" + b.scene + "' is neither in " + folder +
                             " nor in " + (fs::path(locomod_home()) / "environments").string());
  const std::string problem = checks.scene_problem(path);
  if (!problem.empty()) throw std::runtime_error(b.manifest_file + ": training.scene: " + problem);
  return in_folder ? path : b.scene;
}

std::string resolve_plan(const Behaviour& b, const std::string& folder, size_t index, const std::string& plan) {
  const std::string field = "plans[" + std::to_string(index) + "]";
  std::string path = beside(folder, plan);
  if (path.empty()) path = find_in_folders(plan, {locomod_home()});
  if (path.empty())
    throw std::runtime_error(b.manifest_file + ": " + field + ": '" + plan + "' is neither in " + folder + " nor in " +
                             locomod_home());
  try {
    const nlohmann::json j = read_json_file(path);
    JsonFields(j, path).check_format("locomod.eval", 1);
  } catch (const std::exception& e) {
    throw std::runtime_error(b.manifest_file + ": " + field + ": " + e.what());
  }
  return path;
}

}  // namespace

void resolve_package_files(Behaviour& b, const std::string& folder, const PluginChecks& checks) {
  b.scene = resolve_scene(b, folder, checks);
  for (size_t i = 0; i < b.plans.size(); ++i) b.plans[i] = resolve_plan(b, folder, i, b.plans[i]);
}

}  // namespace locomod
