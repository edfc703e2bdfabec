#include "server/evaluation/evaluation_plan.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <stdexcept>

#include "core/home.h"
#include "core/json_fields.h"
#include "core/metrics_json.h"
#include "server/evaluation/evaluation_recordings.h"
#include "sim/robot_model.h"
#include "sim/scene_loader.h"
#include "sim/start_phases.h"

namespace locomod {

namespace {

namespace fs = std::filesystem;
constexpr const char* kFormat = "locomod.eval";
constexpr int kVersion = 1;
constexpr size_t kMaxSeeds = 100000;

void check_keys(const nlohmann::json& j, const JsonFields& f, const std::set<std::string>& allowed) {
  for (const auto& [key, value] : j.items())
    if (!allowed.count(key)) f.fail(key, "unknown field");
}

/// What `name` stands for by `lookup`; a refused name fails `field`.
std::string resolve(const JsonFields& f, const std::string& field, const std::string& name,
                    const std::function<std::string(const std::string&)>& lookup) {
  try {
    return lookup(name);
  } catch (const std::runtime_error& e) {
    f.fail(field, e.what());
  }
}

std::vector<std::string> strings(const JsonFields& f, const std::string& field) {
  const nlohmann::json& v = f.at(field);
  if (!v.is_array()) f.fail(field, "expected an array of strings");
  std::vector<std::string> out;
  for (size_t i = 0; i < v.size(); ++i) {
    if (!v[i].is_string() || v[i].get<std::string>().empty())
      f.fail(field + "[" + std::to_string(i) + "]", "expected a non-empty string");
    out.push_back(v[i].get<std::string>());
  }
  return out;
}

double finite(const JsonFields& f, const std::string& field, const nlohmann::json& v) {
  if (!v.is_number() || !std::isfinite(v.get<double>())) f.fail(field, "expected a finite number, got " + v.dump());
  return v.get<double>();
}

EvalController controller(const JsonFields& f, const std::string& field, const std::string& label,
                          const PlanNames& names) {
  const nlohmann::json& v = f.at(field);
  EvalController c;
  c.label = label;
  if (v.is_string()) {
    c.path = resolve(f, field, v.get<std::string>(), names.file);
    return c;
  }
  if (!v.is_object())
    f.fail(field, "expected a file name or {\"controller\": ..., \"modules\": [...], \"replace\": [...], \"label\": ...}");
  const JsonFields o = f.object(field);
  check_keys(v, o, {"controller", "modules", "replace", "label"});
  c.path = resolve(o, "controller", o.string("controller"), names.file);
  if (o.has("label")) c.label = o.string("label");
  for (const char* list : {"modules", "replace"})
    if (o.has(list))
      for (const std::string& m : strings(o, list))
        (list == std::string("modules") ? c.modules : c.replace).push_back(resolve(o, list, m, names.file));
  return c;
}

/// A seed: any integer >= 0 (JSON written by code holds small numbers as signed).
uint64_t seed(const JsonFields& f, const std::string& field, const nlohmann::json& v) {
  if (v.is_number_unsigned() || (v.is_number_integer() && v.get<int64_t>() >= 0)) return v.get<uint64_t>();
  f.fail(field, "expected an integer >= 0, got " + v.dump());
}

std::vector<uint64_t> seeds(const JsonFields& f) {
  const nlohmann::json& v = f.at("seeds");
  std::vector<uint64_t> out;
  if (v.is_array()) {
    for (size_t i = 0; i < v.size(); ++i) {
      out.push_back(seed(f, "seeds[" + std::to_string(i) + "]", v[i]));
    }
  } else if (v.is_object() && v.contains("every_start_phase")) {
    const JsonFields r = f.object("seeds");
    check_keys(v, r, {"every_start_phase", "from"});
    if (r.at("every_start_phase") != true) r.fail("every_start_phase", "expected true (a seed for each CPG start phase)");
    const uint64_t from = r.has("from") ? seed(r, "from", r.at("from")) : 0;
    try {
      out = sim::every_start_phase_seeds(from);
    } catch (const std::overflow_error& e) {
      r.fail("from", e.what());
    }
  } else if (v.is_object()) {
    const JsonFields r = f.object("seeds");
    check_keys(v, r, {"from", "count"});
    const uint64_t from = seed(r, "from", r.at("from")), count = seed(r, "count", r.at("count"));
    if (count > kMaxSeeds) r.fail("count", "at most " + std::to_string(kMaxSeeds));
    if (count > 0 && from > UINT64_MAX - (count - 1))
      r.fail("from", "the last seed would be beyond 2^64 - 1 (the range would wrap to 0)");
    for (uint64_t s = 0; s < count; ++s) out.push_back(from + s);
  } else {
    f.fail("seeds", "expected an array of seeds, {\"from\": N, \"count\": K} or {\"every_start_phase\": true}");
  }
  if (out.empty()) f.fail("seeds", "needs at least one seed");
  if (std::set<uint64_t>(out.begin(), out.end()).size() != out.size()) f.fail("seeds", "a seed is listed twice");
  return out;
}

std::vector<uint64_t> recorded_seeds(const JsonFields& f, const std::vector<uint64_t>& seeds) {
  const nlohmann::json& v = f.at("record");
  if (!v.is_array()) f.fail("record", "expected an array of seeds to record, e.g. [101]");
  std::vector<uint64_t> out;
  for (size_t i = 0; i < v.size(); ++i) {
    const std::string field = "record[" + std::to_string(i) + "]";
    out.push_back(seed(f, field, v[i]));
    if (!std::count(seeds.begin(), seeds.end(), out.back()))
      f.fail(field, "seed " + std::to_string(out.back()) + " is not one of the case's seeds");
    if (std::count(out.begin(), out.end(), out.back()) > 1) f.fail(field, "seed listed twice");
  }
  return out;
}

/// Recorded rollouts get file names from their case, point, controller and seed; names that
/// differ only in characters the file name drops would overwrite each other.
void check_recording_names(const EvalPlan& plan, const JsonFields& f) {
  std::map<std::string, std::string> taken;  // file stem -> field that asked for it
  for (size_t i = 0; i < plan.cases.size(); ++i) {
    const EvalCase& c = plan.cases[i];
    for (const EvalController& k : plan.controllers())
      for (const SweepPoint& p : c.points())
        for (uint64_t s : c.record) {
          const std::string stem = recording_stem(c.name, point_label(p), k.label, s), field = c.field + ".record";
          const auto [at, fresh] = taken.emplace(stem, field);
          if (!fresh) f.fail(field, "recording " + stem + ".json would also be written by " + at->second);
        }
  }
}

std::map<std::string, std::vector<double>> sweep(const JsonFields& f) {
  std::map<std::string, std::vector<double>> out;
  const JsonFields s = f.object("set");
  for (const auto& [name, v] : f.at("set").items()) {
    std::vector<double>& values = out[name];
    if (v.is_array()) {
      for (size_t i = 0; i < v.size(); ++i) values.push_back(finite(s, name + "[" + std::to_string(i) + "]", v[i]));
      if (values.empty()) s.fail(name, "needs at least one value");
    } else {
      values.push_back(finite(s, name, v));
    }
  }
  return out;
}

EvalCase eval_case(const nlohmann::json& j, const std::string& origin, size_t index, const sim::SceneRobot& robot,
                   const PlanNames& names) {
  EvalCase c;
  c.field = "cases[" + std::to_string(index) + "]";
  const JsonFields f(j, origin, c.field);
  check_keys(j, f,
             {"name", "scene", "seconds", "stop_at_goal", "seeds", "set", "without", "remove_at", "plot", "record",
              "randomise"});
  c.scene = f.string("scene");
  c.name = f.has("name") ? f.string("name") : c.scene;
  if (f.has("seconds")) c.seconds = f.number("seconds");
  if (!(c.seconds > 0 && c.seconds <= 3600)) f.fail("seconds", "expected 0 < seconds <= 3600");
  if (f.has("stop_at_goal")) c.stop_at_goal = f.boolean("stop_at_goal");
  c.seeds = seeds(f);
  if (f.has("set")) c.sweep = sweep(f);
  if (f.has("without")) c.without = strings(f, "without");
  if (f.has("remove_at")) {
    const JsonFields r = f.object("remove_at");
    for (const auto& [module, t] : f.at("remove_at").items()) {
      c.remove_at[module] = finite(r, module, t);
      if (c.remove_at[module] < 0) r.fail(module, "expected a time >= 0 s");
      if (std::count(c.without.begin(), c.without.end(), module)) r.fail(module, "module is also in \"without\"");
    }
  }
  if (f.has("plot")) {
    c.plot = strings(f, "plot");
    for (size_t i = 0; i < c.plot.size(); ++i)
      if (!is_report_metric(c.plot[i])) f.fail("plot[" + std::to_string(i) + "]", "unknown metric '" + c.plot[i] + "'");
  }
  if (f.has("record")) c.record = recorded_seeds(f, c.seeds);
  if (f.has("randomise")) {
    std::vector<sim::RandomisationProblem> problems;
    c.randomise = sim::randomisation_from_json(f.at("randomise"), "randomise", problems);
    if (!problems.empty()) f.fail(problems.front().first, problems.front().second);
  }
  try {
    names.scene(c.scene);
    sim::load_scene(c.scene, {}, robot);
  } catch (const std::exception& e) {
    f.fail("scene", e.what());
  }
  bool drawn_beyond_phase = c.randomise.any();
  for (const SweepPoint& p : c.points()) {
    try {
      drawn_beyond_phase |= sim::load_scene(c.scene, sim::SceneOverrides(p.begin(), p.end()), robot).com_noise_std > 0;
    } catch (const std::exception& e) {
      f.fail("set", e.what());
    }
  }
  c.exact = !drawn_beyond_phase && sim::covers_every_start_phase(c.seeds);
  return c;
}

LearningGroup learning_group(const nlohmann::json& j, const std::string& origin, size_t index,
                             const PlanNames& names) {
  const JsonFields f(j, origin, "learning[" + std::to_string(index) + "]");
  check_keys(j, f, {"label", "runs"});
  LearningGroup g;
  g.label = f.string("label");
  const std::vector<std::string> runs = strings(f, "runs");
  if (runs.empty()) f.fail("runs", "needs at least one run folder");
  for (size_t i = 0; i < runs.size(); ++i)
    g.runs.push_back(resolve(f, "runs[" + std::to_string(i) + "]", runs[i], names.learning_run));
  return g;
}

}  // namespace

std::vector<SweepPoint> EvalCase::points() const {
  std::vector<SweepPoint> out{SweepPoint{}};
  for (const auto& [name, values] : sweep) {
    std::vector<SweepPoint> next;
    for (const SweepPoint& p : out)
      for (double v : values) {
        next.push_back(p);
        next.back()[name] = v;
      }
    out = std::move(next);
  }
  return out;
}

bool EvalCase::records(uint64_t seed) const { return std::count(record.begin(), record.end(), seed) > 0; }

std::vector<EvalController> EvalPlan::controllers() const {
  std::vector<EvalController> out{controller};
  if (baseline) out.push_back(*baseline);
  return out;
}

std::string point_label(const SweepPoint& p) {
  std::string out;
  char buf[64];
  for (const auto& [name, value] : p) {
    std::snprintf(buf, sizeof buf, "%.6g", value);
    out += (out.empty() ? "" : ", ") + name + "=" + buf;
  }
  return out.empty() ? "-" : out;
}

const std::vector<std::string>& summary_metrics() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    const nlohmann::json fields = to_json(RolloutMetrics{});
    for (const auto& [name, v] : fields.items())
      if (v.is_number()) out.push_back(name);  // flags are bools, final_position an array
    return out;
  }();
  return names;
}

bool is_report_metric(const std::string& name) {
  const std::vector<std::string>& m = summary_metrics();
  return name == "success_rate" || std::find(m.begin(), m.end(), name) != m.end();
}

PlanNames local_plan_names(const std::string& folder) {
  const std::vector<std::string> folders = input_folders(folder);
  PlanNames names;
  names.file = [folders](const std::string& p) {
    const std::string found = find_in_folders(p, folders);
    if (found.empty()) throw std::runtime_error("no such file: " + p);
    return found;
  };
  names.learning_run = [folders](const std::string& p) {
    const std::string found = find_in_folders(p, folders, true);
    if (found.empty()) throw std::runtime_error("no such folder: " + p);
    if (!fs::is_regular_file(found + "/log.csv")) throw std::runtime_error("no log.csv in " + found);
    return found;
  };
  names.scene = names.robot = [](const std::string&) {};
  return names;
}

PlanNames names_as_written() {
  PlanNames names;
  names.file = names.learning_run = [](const std::string& p) { return p; };
  names.scene = names.robot = [](const std::string&) {};
  return names;
}

EvalPlan parse_eval_plan(const nlohmann::json& j, const std::string& origin, const std::string& folder,
                         const EvalLimits& limits) {
  return parse_eval_plan(j, origin, local_plan_names(folder), limits);
}

EvalPlan parse_eval_plan(const nlohmann::json& j, const std::string& origin, const PlanNames& names,
                         const EvalLimits& limits) {
  const JsonFields f(j, origin);
  check_keys(j, f,
             {"format", "version", "name", "robot", "label", "controller", "modules", "baseline", "cases", "learning"});
  f.check_format(kFormat, kVersion);
  check_eval_cost(j, origin, limits);  // before any list of seeds, points or scenes is made
  EvalPlan plan;
  plan.path = origin;
  plan.name = f.has("name") ? f.string("name") : fs::path(origin).stem().string();
  if (plan.name.empty() || plan.name.find('/') != std::string::npos) f.fail("name", "expected a name without '/'");
  if (f.has("robot")) plan.robot = f.string("robot");
  sim::SceneRobot robot;
  try {
    names.robot(plan.robot);
    robot = sim::robot_model(plan.robot).scene_variables();
  } catch (const std::exception& e) {
    f.fail("robot", e.what());
  }
  plan.controller = controller(f, "controller", f.has("label") ? f.string("label") : "controller", names);
  if (f.has("modules"))
    for (const std::string& m : strings(f, "modules"))
      plan.controller.modules.push_back(resolve(f, "modules", m, names.file));
  if (f.has("baseline")) {
    plan.baseline = controller(f, "baseline", "baseline", names);
    if (plan.baseline->label == plan.controller.label) f.fail("baseline", "needs a label other than the controller's");
  }
  const nlohmann::json& cases = f.at("cases");
  if (!cases.is_array() || cases.empty()) f.fail("cases", "expected a non-empty array of cases");
  for (size_t i = 0; i < cases.size(); ++i) {
    plan.cases.push_back(eval_case(cases[i], origin, i, robot, names));
    for (size_t k = 0; k < i; ++k)
      if (plan.cases[k].name == plan.cases[i].name)
        f.fail("cases[" + std::to_string(i) + "].name",
               "'" + plan.cases[i].name + "' is used by cases[" + std::to_string(k) + "] too");
  }
  check_recording_names(plan, f);
  if (f.has("learning")) {
    const nlohmann::json& learning = f.at("learning");
    if (!learning.is_array()) f.fail("learning", "expected an array of {\"label\", \"runs\"}");
    for (size_t i = 0; i < learning.size(); ++i)
      plan.learning.push_back(learning_group(learning[i], origin, i, names));
  }
  return plan;
}

EvalPlan read_eval_plan(const std::string& path, const EvalLimits& limits) {
  return parse_eval_plan(read_json_file(path), path, fs::path(path).parent_path().string(), limits);
}

}  // namespace locomod
