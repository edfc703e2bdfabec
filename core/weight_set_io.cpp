#include "core/weight_set_io.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "core/atomic_file.h"
#include "core/json_fields.h"

namespace locomod {

namespace {
constexpr const char* kFormat = "locomod.weights";
constexpr int kVersion = 1;

// `joints`: joints per leg the set must have, 0 when any whole number will do.
void copy_weights(const JsonFields& f, const std::string& field, WeightSet& w, size_t joints) {
  const auto values = joints ? f.numbers(field, joints * kKernels) : f.numbers(field);
  if (values.size() % kKernels)
    f.fail(field, std::to_string(values.size()) + " weights, expected " + std::to_string(kKernels) +
                      " per joint of a leg");
  for (size_t i = 0; i < values.size(); ++i)
    if (std::abs(values[i]) > kMaxWeightMagnitude)
      f.fail(field + "[" + std::to_string(i) + "]", "expected a weight in [-1000, 1000]");
  w.weights = values;
}

// The original implementation's data/RL_job_<module>.json: its base (RL_job_base) is its
// ParameterSet, a module its SensorParameterSet. The set keeps the original's name; the
// registry knows ours by it (a manifest's aliases: "tilt" is posture's).
WeightSet import_original(const nlohmann::json& j, const std::string& path) {
  const std::string stem = std::filesystem::path(path).stem().string();
  const std::string prefix = "RL_job_";
  if (stem.rfind(prefix, 0) != 0 || stem.size() == prefix.size())
    throw std::runtime_error(path + ": field 'format': missing, and the file name is not RL_job_<behaviour>.json "
                                    "of the original implementation");
  const JsonFields f(j, path);
  WeightSet w;
  w.behaviour = stem.substr(prefix.size());
  // The original ran MORF only.
  w.robot = "morf";
  w.joint_groups = {"BC", "CF", "FT"};
  if (f.string("checked") != "indirect") f.fail("checked", "only the \"indirect\" encoding is supported");
  copy_weights(f, w.behaviour == "base" ? "ParameterSet" : "SensorParameterSet", w, w.joint_groups.size());
  w.provenance.job = "original:" + stem;
  w.provenance.iteration = f.integer("iteration");
  return w;
}
}  // namespace

nlohmann::json to_json(const WeightSet& w) {
  const Provenance& p = w.provenance;
  nlohmann::json j = {{"format", kFormat},
                      {"version", kVersion},
                      {"behaviour", w.behaviour},
                      {"robot", w.robot},
                      {"kernels", w.kernels},
                      {"encoding", w.encoding},
                      {"weights", w.weights},
                      {"provenance",
                       {{"job", p.job}, {"iteration", p.iteration}, {"reward", p.reward}, {"seed", p.seed},
                        {"locomod_version", p.locomod_version}}}};
  if (!w.params.empty()) j["params"] = w.params;
  if (!w.learned_on.empty()) j["learned_on"] = w.learned_on;
  if (!w.joint_groups.empty()) j["joint_groups"] = w.joint_groups;
  return j;
}

WeightSet weight_set_from_json(const nlohmann::json& j, const std::string& origin) {
  const JsonFields f(j, origin);
  f.check_format(kFormat, kVersion);
  WeightSet w;
  w.behaviour = f.string("behaviour");
  if (w.behaviour.empty()) f.fail("behaviour", "must not be empty");
  w.robot = f.string("robot");
  w.kernels = f.integer("kernels");
  if (w.kernels != kKernels) f.fail("kernels", "only " + std::to_string(kKernels) + " kernels are supported");
  w.encoding = f.string("encoding");
  if (w.encoding != "indirect") f.fail("encoding", "only \"indirect\" is supported");
  if (f.has("joint_groups")) w.joint_groups = f.strings("joint_groups");
  copy_weights(f, "weights", w, w.joint_groups.size());
  // Which plugin parameters exist is the plugin's business; it is checked where the set is deployed.
  if (f.has("params")) {
    const JsonFields params = f.object("params");
    for (const auto& [name, value] : j.at("params").items()) w.params[name] = params.number(name);
  }
  if (f.has("learned_on")) w.learned_on = f.string("learned_on");
  // Provenance is optional so that hand-made weight files stay short.
  if (f.has("provenance")) {
    const JsonFields p = f.object("provenance");
    Provenance& out = w.provenance;
    if (p.has("job")) out.job = p.string("job");
    if (p.has("iteration")) out.iteration = p.integer("iteration");
    if (p.has("reward")) out.reward = p.number("reward");
    if (p.has("seed")) out.seed = p.unsigned64("seed");
    if (p.has("locomod_version")) out.locomod_version = p.string("locomod_version");
  }
  return w;
}

WeightSet read_weight_set(const std::string& path) {
  const nlohmann::json j = read_json_file(path);
  if (j.is_object() && !j.contains("format") && j.contains("ParameterSet")) return import_original(j, path);
  return weight_set_from_json(j, path);
}

void write_weight_set(const std::string& path, const WeightSet& w) {
  for (size_t i = 0; i < w.weights.size(); ++i)
    if (!std::isfinite(w.weights[i]))
      throw std::runtime_error(path + ": field 'weights[" + std::to_string(i) + "]': not finite, not written");
  const std::string text = to_json(w).dump(2) + "\n";
  write_file_atomically(path, text);
}

WeightSet stance_set(const RobotLayout& layout) {
  WeightSet w;
  w.behaviour = "base";
  w.robot = layout.robot;
  w.joint_groups = layout.joint_groups;
  for (double stance : layout.stance) w.weights.insert(w.weights.end(), kKernels, stance);
  return w;
}

std::string layout_mismatch(const WeightSet& w, const RobotLayout& layout) {
  const auto joints = [](size_t n) { return std::to_string(n) + (n == 1 ? " joint" : " joints"); };
  const auto names = [](const std::vector<std::string>& v) {
    std::string out;
    for (const std::string& s : v) out += (out.empty() ? "" : ", ") + s;
    return "[" + out + "]";
  };
  const std::string set = "the " + w.behaviour + " set (robot '" + w.robot + "')";
  if (!w.joint_groups.empty() && w.joint_groups != layout.joint_groups)
    return set + " drives legs of joints " + names(w.joint_groups) + ", robot '" + layout.robot + "' has " +
           names(layout.joint_groups);
  if (static_cast<int>(w.weights.size()) != layout.weights_per_set())
    return set + " has " + std::to_string(w.weights.size()) + " weights, for legs of " +
           joints(w.weights.size() / kKernels) + "; robot '" + layout.robot + "' has legs of " +
           joints(layout.joints_per_leg());
  return "";
}

std::string weight_fingerprint(const WeightSet& w) {
  uint64_t h = 14695981039346656037ull;
  for (const unsigned char c : nlohmann::json(w.weights).dump()) h = (h ^ c) * 1099511628211ull;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

}  // namespace locomod
