#include "core/controller_file.h"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "core/json_fields.h"
#include "core/weight_set_io.h"

namespace locomod {

namespace {
constexpr const char* kFormat = "locomod.controller";
constexpr int kVersion = 1;

std::string resolve(const std::filesystem::path& folder, const std::string& p) {
  const std::filesystem::path path(p);
  return (path.is_absolute() ? path : (folder / path)).lexically_normal().string();
}

std::vector<std::pair<double, double>> read_intervals(const nlohmann::json& active, const JsonFields& f,
                                                      const std::string& field) {
  if (!active.is_array()) f.fail(field, "expected an array of [t0, t1] pairs");
  std::vector<std::pair<double, double>> out;
  for (size_t i = 0; i < active.size(); ++i) {
    const std::string at = field + "[" + std::to_string(i) + "]";
    const nlohmann::json& pair = active[i];
    if (!pair.is_array() || pair.size() != 2 || !pair[0].is_number() || !pair[1].is_number())
      f.fail(at, "expected [t0, t1] in seconds");
    const double t0 = pair[0].get<double>(), t1 = pair[1].get<double>();
    if (!(t0 >= 0) || !(t1 > t0) || !std::isfinite(t1)) f.fail(at, "needs finite 0 <= t0 < t1");
    out.emplace_back(t0, t1);
  }
  return out;
}
}  // namespace

ControllerFile read_controller_file(const std::string& path) {
  const nlohmann::json j = read_json_file(path);
  const JsonFields f(j, path);
  f.check_format(kFormat, kVersion);
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  ControllerFile c;
  c.base_path = resolve(folder, f.string("base"));
  // Read every referenced weight set now, so that a bad controller fails here, naming its file.
  const auto read_referenced = [&](const JsonFields& fields, const std::string& field, const std::string& file) {
    try {
      return read_weight_set(file);
    } catch (const std::runtime_error& e) {
      fields.fail(field, e.what());
    }
  };
  read_referenced(f, "base", c.base_path);

  const nlohmann::json& modules = f.at("modules");
  if (!modules.is_array()) f.fail("modules", "expected an array");
  for (size_t i = 0; i < modules.size(); ++i) {
    const std::string at = "modules[" + std::to_string(i) + "]";
    if (!modules[i].is_object()) f.fail(at, "expected a JSON object");
    const JsonFields m(modules[i], path, at);
    ModuleEntry e;
    e.weights_path = resolve(folder, m.string("weights"));
    const WeightSet w = read_referenced(m, "weights", e.weights_path);
    e.behaviour = m.has("behaviour") ? m.string("behaviour") : w.behaviour;
    if (m.has("active")) e.active_intervals_s = read_intervals(m.at("active"), m, "active");
    for (const ModuleEntry& other : c.modules)
      if (other.behaviour == e.behaviour) m.fail("behaviour", "module '" + e.behaviour + "' listed twice");
    c.modules.push_back(std::move(e));
  }
  return c;
}

}  // namespace locomod
