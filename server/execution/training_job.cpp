#include "server/execution/training_job.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "core/home.h"
#include "core/json_fields.h"
#include "core/json_intake.h"
#include "core/plugin_params.h"
#include "core/weight_set_io.h"
#include "server/execution/rollout_task.h"
#include "sim/robot_model.h"

namespace locomod {

namespace fs = std::filesystem;

JobError::JobError(const std::string& origin, std::vector<std::string> problems, const std::string& kind)
    : std::runtime_error([&] {
        std::string msg = origin + ": invalid " + kind;
        for (const std::string& p : problems) msg += "\n  " + p;
        return msg;
      }()),
      problems_(std::move(problems)) {}

namespace {

const std::set<std::string> kKeys = {"name",    "behaviour", "robot",      "base",   "modules",
                                     "initial", "scene",     "scene_params", "scene_ranges", "randomise", "params",
                                     "iterations", "rollouts", "noise", "decay", "rollout_seconds", "seed", "learn",
                                     "holdout", "shared_world"};

constexpr size_t kMaxNameLength = 200;  // a label for logs and folders, not a document
constexpr uint64_t kMaxHoldoutSeeds = 256;  // as many as an iteration's rollouts may be

/// Collects the problems of one job file instead of stopping at the first.
class Checker {
 public:
  explicit Checker(const nlohmann::json& j) : j_(j) {}

  void problem(const std::string& field, const std::string& what) {
    problems_.push_back("field '" + field + "': " + what);
  }
  const std::vector<std::string>& problems() const { return problems_; }

  bool has(const std::string& f) const { return j_.contains(f); }

  bool flag(const std::string& f, bool fallback) {
    if (!has(f)) return fallback;
    if (!j_[f].is_boolean()) {
      problem(f, "expected true or false");
      return fallback;
    }
    return j_[f].get<bool>();
  }

  std::string string(const std::string& f, const std::string& fallback) {
    if (!has(f)) return fallback;
    if (!j_[f].is_string() || j_[f].get<std::string>().empty()) {
      problem(f, "expected a non-empty string");
      return fallback;
    }
    return j_[f].get<std::string>();
  }

  /// Non-negative integers only (every integer field of a job is a count or a seed).
  template <typename T>
  T integer(const std::string& f, T fallback, T lo, T hi) {
    if (!has(f)) return fallback;
    const nlohmann::json& v = j_[f];
    // Parsed text holds positive integers as unsigned, JSON built in code as signed.
    const bool non_negative = v.is_number_unsigned() || (v.is_number_integer() && v.get<int64_t>() >= 0);
    const uint64_t x = non_negative ? v.get<uint64_t>() : 0;
    if (!non_negative || x < uint64_t(lo) || x > uint64_t(hi)) {
      problem(f, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
      return fallback;
    }
    return static_cast<T>(x);
  }

  /// The held-out set: {"seeds": [..] or {"from": N, "count": K}, "every": N}.
  HoldoutSet holdout(int iterations) {
    const nlohmann::json& h = j_["holdout"];
    HoldoutSet out;
    if (!h.is_object()) {
      problem("holdout", "expected {\"seeds\": [seeds] or {\"from\": N, \"count\": K}, \"every\": N}");
      return out;
    }
    for (const auto& [key, value] : h.items())
      if (key != "seeds" && key != "every") problem("holdout." + key, "unknown key (known: seeds, every)");
    const auto seed = [](const nlohmann::json& v, uint64_t& x) {
      if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<int64_t>() >= 0)) return false;
      x = v.get<uint64_t>();
      return true;
    };
    const std::string seeds_form = "expected an array of seeds (integers >= 0) or {\"from\": N, \"count\": K}";
    if (!h.contains("seeds")) {
      problem("holdout.seeds", "missing");
    } else if (const nlohmann::json& s = h["seeds"]; s.is_array()) {
      for (const nlohmann::json& v : s) {
        uint64_t x = 0;
        if (!seed(v, x)) {
          problem("holdout.seeds", seeds_form);
          return {};
        }
        out.seeds.push_back(x);
      }
    } else {
      uint64_t from = 0, count = 0;
      if (!s.is_object() || s.size() != 2 || !s.contains("from") || !s.contains("count") || !seed(s["from"], from) ||
          !seed(s["count"], count) || count > kMaxHoldoutSeeds || from > UINT64_MAX - count) {
        problem("holdout.seeds", seeds_form);
        return {};
      }
      for (uint64_t i = 0; i < count; ++i) out.seeds.push_back(from + i);
    }
    if (h.contains("seeds") && (out.seeds.empty() || out.seeds.size() > kMaxHoldoutSeeds))
      problem("holdout.seeds", "expected 1 to " + std::to_string(kMaxHoldoutSeeds) + " seeds");
    else if (std::set<uint64_t>(out.seeds.begin(), out.seeds.end()).size() != out.seeds.size())
      problem("holdout.seeds", "a seed is listed twice");
    if (h.contains("every")) {
      const nlohmann::json& e = h["every"];
      const bool ok = (e.is_number_unsigned() || e.is_number_integer()) && e.get<int64_t>() >= 1 &&
                      e.get<int64_t>() <= iterations;
      if (!ok)
        problem("holdout.every", "expected an integer in [1, " + std::to_string(iterations) + "] (the iterations)");
      else out.every = e.get<int>();
    }
    return out;
  }

  double number(const std::string& f, double fallback, double lo, double hi, bool open_lo) {
    if (!has(f)) return fallback;
    const nlohmann::json& v = j_[f];
    const double x = v.is_number() ? v.get<double>() : NAN;
    if (!std::isfinite(x) || x > hi || (open_lo ? x <= lo : x < lo)) {
      problem(f, "expected a number in " + std::string(open_lo ? "(" : "[") + std::to_string(lo) + ", " +
                     std::to_string(hi) + "]");
      return fallback;
    }
    return x;
  }

 private:
  const nlohmann::json& j_;
  std::vector<std::string> problems_;
};

bool inside(const fs::path& path, const fs::path& folder) {
  const auto [f, p] = std::mismatch(folder.begin(), folder.end(), path.begin(), path.end());
  return f == folder.end();
}

}  // namespace

std::string confined_path(const std::string& p, const JobPaths& paths, const std::vector<std::string>& roots,
                          bool want_folder) {
  const fs::path path(p);
  if (p.empty() || path.is_absolute() || paths.folders.empty()) return "";
  for (const auto& part : path)
    if (part == ".." || part == ".") return "";
  const auto under = [&](const std::string& r) { return inside(path, fs::path(r)) && path != fs::path(r); };
  const auto root_name = std::find_if(roots.begin(), roots.end(), under);
  if (root_name == roots.end()) return "";
  std::error_code ec;
  const fs::path root = fs::canonical(fs::path(paths.folders.front()) / *root_name, ec);
  if (ec) return "";
  const fs::path file = fs::canonical(fs::path(paths.folders.front()) / path, ec);
  if (ec || !(want_folder ? fs::is_directory(file) : fs::is_regular_file(file)) || !inside(file, root)) return "";
  if (!paths.hidden.empty()) {
    const fs::path hidden = fs::weakly_canonical(paths.hidden, ec);
    if (!ec && inside(file, hidden)) return "";
  }
  return file.string();
}

bool is_scene_name(const std::string& s) {
  return !s.empty() && s.find_first_of("/\\") == std::string::npos && s.find("..") == std::string::npos;
}

bool is_robot_name(const std::string& s) {
  return !s.empty() && s.size() <= 64 &&
         s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-") == std::string::npos;
}

namespace {

/// Resolves a path of a job file; returns "" (and records why) when it is not allowed or absent.
std::string resolve_path(Checker& c, const std::string& field, const std::string& p, const JobPaths& paths) {
  if (!paths.confined) {
    const std::string found = find_in_folders(p, paths.folders);
    if (found.empty()) c.problem(field, "no such file: " + p);
    return found;
  }
  const std::string found = confined_path(p, paths);
  if (found.empty())
    c.problem(field, "no file '" + printable(p) + "' under the server tree's weights/, jobs/ or environments/");
  return found;
}

/// Reads a weight set and records its file in job.sources; "file.json#ParameterSet" takes that
/// field of weights from a JSON file (the original's RL_job files carry initial base weights
/// there).
WeightSet load_weights(Checker& c, const std::string& field, const std::string& spec, const JobPaths& paths,
                       const std::string& behaviour, TrainingJob& job) {
  const size_t hash = spec.find('#');
  const std::string file = resolve_path(c, field, spec.substr(0, hash), paths);
  if (file.empty()) return {};
  job.sources[field] = hash == std::string::npos ? file : file + spec.substr(hash);
  try {
    if (hash == std::string::npos) return read_weight_set(file);
    const std::string key = spec.substr(hash + 1);
    const nlohmann::json doc = read_json_file(file);
    const JsonFields f(doc, file);
    WeightSet w;
    w.behaviour = behaviour;
    w.weights = f.numbers(key);
    w.provenance.job = spec;
    return w;
  } catch (const std::exception& e) {
    c.problem(field, paths.confined ? without_folder(e.what(), paths.folders.front()) : e.what());
    return {};
  }
}

/// A weight field: a path (load_weights) or a weight set inline, as a campaign passes on the
/// output of one job to the next; job.sources then names the job that made it.
WeightSet weights_field(Checker& c, const std::string& field, const nlohmann::json& value, const JobPaths& paths,
                        const std::string& behaviour, TrainingJob& job) {
  if (value.is_string() && !value.get<std::string>().empty())
    return load_weights(c, field, value.get<std::string>(), paths, behaviour, job);
  if (!value.is_object()) {
    c.problem(field, "expected a weight-set path or a weight set (an object)");
    return {};
  }
  try {
    WeightSet w = weight_set_from_json(value, "inline weight set");
    job.sources[field] = "inline weight set of job '" + w.provenance.job + "'";
    return w;
  } catch (const std::exception& e) {
    c.problem(field, e.what());
    return {};
  }
}

void check_unknown_keys(const nlohmann::json& j, Checker& c) {
  for (const auto& [key, value] : j.items())
    if (!kKeys.count(key))
      c.problem(key, "unknown key (known: behaviour, name, robot, base, modules, initial, scene, scene_params, "
                     "scene_ranges, randomise, params, iterations, rollouts, noise, decay, rollout_seconds, seed, "
                     "learn, holdout, shared_world)");
}

/// behaviour (the plugin that learns it, or nullptr) and name.
const Behaviour* read_behaviour(Checker& c, const PluginRegistry& plugins, TrainingJob& job) {
  job.behaviour = c.string("behaviour", "");
  if (!c.has("behaviour")) c.problem("behaviour", "missing");
  const Behaviour* plugin = job.behaviour.empty() ? nullptr : plugins.find(job.behaviour);
  if (plugin) job.kind = plugin->kind;
  if (!job.behaviour.empty() && !plugin)
    c.problem("behaviour", plugins.why_missing(job.behaviour));
  job.name = c.string("name", job.behaviour);
  if (job.name.size() > kMaxNameLength)
    c.problem("name", "expected at most " + std::to_string(kMaxNameLength) + " characters");
  return plugin;
}

/// robot: the layout of the robot it names, or nullptr when it names none that loads.
const RobotLayout* read_robot(Checker& c, const JobPaths& paths, TrainingJob& job) {
  job.robot = c.string("robot", sim::kDefaultRobot);
  if (paths.confined && !is_robot_name(job.robot)) {
    c.problem("robot", "expected the name of a robot under the server tree's robots/ (letters, digits, '_', '-')");
    return nullptr;
  }
  try {
    return &sim::robot_model(job.robot).layout;
  } catch (const std::exception& e) {
    c.problem("robot", paths.confined ? without_folder(e.what(), paths.folders.front()) : e.what());
    return nullptr;
  }
}

/// Why a set does not fit the robot: it must drive legs like this robot's and be learned on it.
std::string misfit(const RobotLayout* layout, const WeightSet& w) {
  if (!layout) return "";
  const std::string why = layout_mismatch(w, *layout);
  if (!why.empty()) return why;
  if (w.robot != layout->robot) return "was learned on robot '" + w.robot + "', not '" + layout->robot + "'";
  return "";
}

/// iterations, rollouts, seed, decay, noise, rollout_seconds, scene, holdout and shared_world.
void read_schedule(Checker& c, const Behaviour* plugin, TrainingJob& job) {
  job.iterations = c.integer<int>("iterations", 100, 1, 10000);
  job.rollouts = c.integer<int>("rollouts", 8, 2, 256);
  job.seed = c.integer<uint64_t>("seed", 1, 0, UINT64_MAX);
  job.decay = c.number("decay", 0.995, 0.0, 1.0, true);
  job.noise = c.number("noise", plugin ? plugin->noise_sigma : 0.02, 0.0, 10.0, true);
  job.rollout_seconds = c.number("rollout_seconds", plugin ? plugin->rollout_seconds : 6.0, 0.0, 600.0, true);
  job.scene = c.string("scene", plugin ? plugin->scene : "");
  job.shared_world = c.flag("shared_world", false);
  if (c.has("holdout")) {
    job.holdout = c.holdout(job.iterations);
    if (const std::string why = holdout_overlap(job); !why.empty()) c.problem("holdout.seeds", why);
  }
}

/// learn: the joint groups the job learns (every group of the robot by default).
void read_learn(Checker& c, const nlohmann::json& j, const RobotLayout* layout, TrainingJob& job) {
  if (c.has("learn")) {
    const nlohmann::json& l = j["learn"];
    std::set<std::string> groups;
    const std::vector<std::string> known = layout ? layout->joint_groups : std::vector<std::string>{};
    std::string names;
    for (const std::string& g : known) names += (names.empty() ? "" : ", ") + g;
    for (const nlohmann::json& g : l.is_array() ? l : nlohmann::json::array())
      if (g.is_string() && std::count(known.begin(), known.end(), g.get<std::string>()))
        groups.insert(g.get<std::string>());
    if (!l.is_array() || l.empty() || groups.size() != l.size())
      c.problem("learn", "expected a list of distinct joint groups out of the robot's " + names);
    else job.learn = l.get<std::vector<std::string>>();
  } else if (layout) {
    job.learn = layout->joint_groups;
  }
}

/// scene_params, scene_ranges and randomise: what every rollout meets.
void read_variation(Checker& c, const nlohmann::json& j, TrainingJob& job) {
  if (c.has("scene_params")) {
    const nlohmann::json& sp = j["scene_params"];
    if (!sp.is_object()) c.problem("scene_params", "expected an object {name: number}");
    else
      for (const auto& [k, v] : sp.items()) {
        if (!v.is_number() || !std::isfinite(v.get<double>())) c.problem("scene_params." + k, "expected a finite number");
        else job.scene_params[k] = v.get<double>();
      }
  }
  if (c.has("scene_ranges")) {
    const nlohmann::json& sr = j["scene_ranges"];
    if (!sr.is_object()) c.problem("scene_ranges", "expected an object {name: [lo, hi]}");
    else
      for (const auto& [k, v] : sr.items()) {
        const bool pair = v.is_array() && v.size() == 2 && v[0].is_number() && v[1].is_number() &&
                          std::isfinite(v[0].get<double>()) && std::isfinite(v[1].get<double>());
        if (!pair || v[0].get<double>() > v[1].get<double>())
          c.problem("scene_ranges." + k, "expected [lo, hi], two finite numbers with lo <= hi");
        else if (job.scene_params.count(k))
          c.problem("scene_ranges." + k, "is also fixed in scene_params; give it in one of them");
        else job.scene_ranges[k] = {v[0].get<double>(), v[1].get<double>()};
      }
  }
  if (c.has("randomise")) {
    std::vector<sim::RandomisationProblem> problems;
    job.randomise = sim::randomisation_from_json(j["randomise"], "randomise", problems);
    for (const auto& [field, what] : problems) c.problem(field, what);
  }
}

/// params, checked against the plugin's.
void read_params(Checker& c, const nlohmann::json& j, const Behaviour* plugin, TrainingJob& job) {
  if (c.has("params")) job.param_overrides = j["params"];
  if (plugin) {
    try {
      job.params = resolve_params(*plugin, c.has("params") ? j["params"] : nlohmann::json(), "params");
    } catch (const std::exception& e) {
      c.problem("params", e.what());
    }
  }
}

/// base: the set a module job learns on (the robot's committed base by default).
void read_base(Checker& c, const nlohmann::json& j, const PluginRegistry& plugins, const JobPaths& paths,
               const RobotLayout* layout, TrainingJob& job) {
  const std::string default_base = "weights/" + (layout ? layout->robot : job.robot) + "/base.json";
  job.base = weights_field(c, "base", c.has("base") ? j["base"] : nlohmann::json(default_base), paths, "base", job);
  const Behaviour* base_behaviour = plugins.find(job.base.behaviour);
  if (!job.base.behaviour.empty() && !(base_behaviour && base_behaviour->is_base()))
    c.problem("base", "is a '" + job.base.behaviour + "' weight set, not a base");
  else if (const std::string why = job.base.behaviour.empty() ? "" : misfit(layout, job.base); !why.empty())
    c.problem("base", why);
}

/// One frozen module of modules[i], added to the job when it fits.
void read_module(Checker& c, const nlohmann::json& m, const std::string& field, const PluginRegistry& plugins,
                 const JobPaths& paths, const RobotLayout* layout, std::map<std::string, std::string>& taken,
                 TrainingJob& job) {
  const std::string base_id = job.base.behaviour.empty() ? "" : weight_fingerprint(job.base);
  WeightSet w = weights_field(c, field, m, paths, "", job);
  if (w.behaviour.empty()) return;
  const Behaviour* plugin = plugins.find(w.behaviour);
  if (plugin) w.behaviour = plugin->name;  // the set may name it by an alias
  if (!plugin) c.problem(field, "no plugin for behaviour '" + w.behaviour + "'");
  else if (w.behaviour == job.behaviour || plugin->is_base())
    c.problem(field, "'" + w.behaviour + "' cannot be a frozen module of this job");
  else if (taken.count(w.behaviour))
    c.problem(field, "a second '" + w.behaviour + "' module (the first is " + taken[w.behaviour] + ")");
  else if (const std::string why = misfit(layout, w); !why.empty())
    c.problem(field, why);
  else if (!w.learned_on.empty() && !base_id.empty() && w.learned_on != base_id)
    c.problem(field, "was learned on another base (" + w.learned_on + "), not on this job's base (" + base_id + ")");
  else try {
      learned_params(*plugin, w, job.sources.at(field));  // checked here so that no rollout fails on it
      taken[w.behaviour] = field;
      job.modules.push_back(std::move(w));
    } catch (const std::invalid_argument& e) {
      c.problem(field, e.what());
    }
}

/// modules: the frozen modules the job learns beside.
void read_modules(Checker& c, const nlohmann::json& m, const PluginRegistry& plugins, const JobPaths& paths,
                  const RobotLayout* layout, TrainingJob& job) {
  std::map<std::string, std::string> taken;  // behaviour -> the field that brought it
  if (!m.is_array()) c.problem("modules", "expected an array of weight sets (paths or objects)");
  else if (m.size() + 2 > plugins.behaviours().size())
    c.problem("modules", "expected at most " + std::to_string(plugins.behaviours().size() - 2) +
                             " modules: one per loaded behaviour other than the base and this job's");
  else
    for (size_t i = 0; i < m.size(); ++i)
      read_module(c, m[i], "modules[" + std::to_string(i) + "]", plugins, paths, layout, taken, job);
}

/// initial: where PI^BB starts (a base from the robot's neutral stance, a module from nothing).
void read_initial(Checker& c, const nlohmann::json& j, const JobPaths& paths, const RobotLayout* layout,
                  TrainingJob& job) {
  if (c.has("initial")) {
    job.initial = weights_field(c, "initial", j["initial"], paths, job.behaviour, job);
    const std::string why = layout && !job.initial.weights.empty() ? layout_mismatch(job.initial, *layout) : "";
    if (!why.empty()) c.problem("initial", why);
  } else if (layout) {
    job.initial.weights =
        job.learns_base() ? stance_set(*layout).weights : std::vector<double>(layout->weights_per_set(), 0.0);
  }
  job.initial.behaviour = job.behaviour;
  if (layout) {
    job.initial.robot = layout->robot;
    job.initial.joint_groups = layout->joint_groups;
  }
  job.initial.provenance = {};
}

}  // namespace

TrainingJob parse_job(const nlohmann::json& j, const std::string& origin, const PluginRegistry& plugins,
                      const JobPaths& paths) {
  if (!j.is_object()) throw JobError(origin, {"top level: expected a JSON object"});
  Checker c(j);
  check_unknown_keys(j, c);
  TrainingJob job;
  const Behaviour* plugin = read_behaviour(c, plugins, job);
  const RobotLayout* layout = read_robot(c, paths, job);
  read_schedule(c, plugin, job);
  read_learn(c, j, layout, job);
  read_variation(c, j, job);
  read_params(c, j, plugin, job);
  const bool base = job.learns_base();
  if (base && c.has("base")) c.problem("base", "a base job learns the base itself; use 'initial' to start elsewhere");
  if (base && c.has("modules")) c.problem("modules", "a base job runs without modules");
  if (!base) read_base(c, j, plugins, paths, layout, job);
  if (c.has("modules")) read_modules(c, j["modules"], plugins, paths, layout, job);
  read_initial(c, j, paths, layout, job);
  if (!c.problems().empty()) throw JobError(origin, c.problems());
  return job;
}

WeightSet read_weights_field(const nlohmann::json& value, const std::string& field, const std::string& origin,
                             const JobPaths& paths) {
  const nlohmann::json holder = nlohmann::json::object();
  Checker c(holder);
  TrainingJob unused;
  WeightSet w = weights_field(c, field, value, paths, "", unused);
  if (!c.problems().empty()) throw JobError(origin, c.problems());
  return w;
}

bool TrainingJob::holdout_due(int iteration) const {
  return !holdout.seeds.empty() && ((iteration + 1) % holdout.every == 0 || iteration + 1 == iterations);
}

namespace {

std::string kept_weight_set(bool held_out, bool shared_world) {
  return held_out ? "best_holdout" : shared_world ? "latest" : "best_mean";
}

}  // namespace

std::string kept_weight_set(const nlohmann::json& job) {
  const auto set = [&job](const char* key) { return job.is_object() && job.contains(key) && !job[key].is_null(); };
  return kept_weight_set(set("holdout"), set("shared_world") && job["shared_world"] == true);
}

std::string kept_weight_set(const TrainingJob& job) {
  return kept_weight_set(!job.holdout.seeds.empty(), job.shared_world);
}

uint64_t TrainingJob::training_seed(int iteration, int k) const {
  return rollout_seed(seed, iteration, shared_world ? 0 : k);
}

std::string holdout_overlap(const TrainingJob& job) {
  if (job.holdout.seeds.empty()) return "";
  const std::set<uint64_t> held(job.holdout.seeds.begin(), job.holdout.seeds.end());
  for (int i = 0; i < job.iterations; ++i)
    for (int k = 0; k < job.rollouts; ++k)
      if (const uint64_t s = job.training_seed(i, k); held.count(s))
        return "seed " + std::to_string(s) + " is also the seed of training rollout " + std::to_string(k) +
               " of iteration " + std::to_string(i) + " (job seed " + std::to_string(job.seed) +
               "); held-out seeds must be disjoint from the training seeds";
  return "";
}

TrainingJob read_job_file(const std::string& path, const PluginRegistry& plugins, const std::string& robot) {
  const JobPaths paths{input_folders(fs::path(path).parent_path().string()), false, ""};
  nlohmann::json j = read_json_file(path);
  if (!robot.empty() && j.is_object()) j["robot"] = robot;
  return parse_job(j, path, plugins, paths);
}

nlohmann::json to_json(const TrainingJob& job) {
  nlohmann::json modules = nlohmann::json::array();
  for (const WeightSet& w : job.modules) modules.push_back(to_json(w));
  nlohmann::json j = {{"format", "locomod.training_job"},
                      {"version", 1},
                      {"name", job.name},
                      {"behaviour", job.behaviour},
                      {"robot", job.robot},
                      {"scene", job.scene},
                      {"scene_params", job.scene_params},
                      {"scene_ranges", job.scene_ranges},
                      {"params", job.param_overrides},
                      {"base", job.learns_base() ? nlohmann::json() : to_json(job.base)},
                      {"modules", modules},
                      {"initial", to_json(job.initial)},
                      {"sources", job.sources},
                      {"iterations", job.iterations},
                      {"rollouts", job.rollouts},
                      {"noise", job.noise},
                      {"decay", job.decay},
                      {"rollout_seconds", job.rollout_seconds},
                      {"seed", job.seed},
                      {"learn", job.learn}};
  // Only a job that randomises says so: every other job's job.json stays as it was (a campaign
  // compares it to continue a step).
  if (job.randomise.any()) j["randomise"] = sim::to_json(job.randomise);
  if (!job.holdout.seeds.empty()) j["holdout"] = {{"seeds", job.holdout.seeds}, {"every", job.holdout.every}};
  if (job.shared_world) j["shared_world"] = true;
  return j;
}

TrainingJob training_job_from_json(const nlohmann::json& j, const PluginRegistry& plugins) {
  const std::string origin = "resolved job";
  const JsonFields f(j, origin);
  f.check_format("locomod.training_job", 1);
  TrainingJob job;
  job.name = f.string("name");
  job.behaviour = f.string("behaviour");
  job.robot = f.string("robot");
  job.scene = f.string("scene");
  job.scene_params = f.at("scene_params").get<std::map<std::string, double>>();
  // Jobs stored before scene ranges existed have none.
  if (f.has("scene_ranges"))
    job.scene_ranges = f.at("scene_ranges").get<std::map<std::string, std::pair<double, double>>>();
  if (f.has("randomise")) {
    std::vector<sim::RandomisationProblem> problems;
    job.randomise = sim::randomisation_from_json(f.at("randomise"), "randomise", problems);
    if (!problems.empty()) f.fail(problems.front().first, problems.front().second);
  }
  job.param_overrides = f.at("params");
  const Behaviour& behaviour = plugins.get(job.behaviour);
  job.kind = behaviour.kind;
  job.params = resolve_params(behaviour, job.param_overrides, origin + ": params");
  if (!job.learns_base()) job.base = weight_set_from_json(f.at("base"), origin + ": base");
  for (const nlohmann::json& m : f.at("modules")) job.modules.push_back(weight_set_from_json(m, origin + ": modules"));
  job.initial = weight_set_from_json(f.at("initial"), origin + ": initial");
  // Jobs stored before weight sets recorded their joints: the robot's.
  if (job.initial.joint_groups.empty()) job.initial.joint_groups = sim::robot_model(job.robot).layout.joint_groups;
  // Jobs stored before sources were recorded have none.
  if (f.has("sources")) job.sources = f.at("sources").get<std::map<std::string, std::string>>();
  job.iterations = f.integer("iterations");
  job.rollouts = f.integer("rollouts");
  job.noise = f.number("noise");
  job.decay = f.number("decay");
  job.rollout_seconds = f.number("rollout_seconds");
  job.seed = f.unsigned64("seed");
  if (f.has("learn")) job.learn = f.at("learn").get<std::vector<std::string>>();  // jobs stored before it: all
  if (f.has("holdout")) {
    const JsonFields h = f.object("holdout");
    job.holdout.seeds = h.at("seeds").get<std::vector<uint64_t>>();
    job.holdout.every = int(h.integer("every"));
  }
  job.shared_world = f.has("shared_world") && f.boolean("shared_world");
  return job;
}

WeightSet TrainingJob::learned_set(const std::vector<double>& weights) const {
  WeightSet out;
  out.behaviour = behaviour;
  // The initial set carries the robot's name and joints (robot may be a robot file's path).
  out.robot = initial.robot;
  out.joint_groups = initial.joint_groups;
  out.weights = weights;
  for (const auto& [name, value] : param_overrides.items()) out.params[name] = value.get<double>();
  if (!learns_base()) out.learned_on = weight_fingerprint(base);
  return out;
}

}  // namespace locomod
