#include "server/campaigns/campaign.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "core/behaviour_manifest.h"
#include "core/gait_module.h"
#include "core/home.h"
#include "core/json_intake.h"
#include "core/weight_set_io.h"
#include "sim/robot_model.h"

namespace locomod {

namespace {

const std::set<std::string> kCampaignKeys = {"format", "version", "name", "description", "steps"};
const std::set<std::string> kStepKeys = {"id", "job", "damped_gait", "shifted_gait", "eval", "with", "after"};
const std::set<std::string> kDampedGaitKeys = {"base", "damping", "behaviour", "offset"};
const std::set<std::string> kShiftedGaitKeys = {"base", "offset"};

constexpr size_t kMaxSteps = 256;

bool is_reference(const nlohmann::json& v) {
  return v.is_string() && v.get<std::string>().size() > 1 && v.get<std::string>()[0] == '@';
}

/// Every "@id" in v, in order of appearance.
void collect_references(const nlohmann::json& v, std::vector<std::string>& out) {
  if (is_reference(v)) out.push_back(v.get<std::string>().substr(1));
  else if (v.is_structured())
    for (const nlohmann::json& x : v) collect_references(x, out);
}

nlohmann::json replace_references(const nlohmann::json& v,
                                  const std::function<nlohmann::json(const std::string&)>& output) {
  if (is_reference(v)) return output(v.get<std::string>().substr(1));
  if (v.is_object()) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [k, x] : v.items()) out[k] = replace_references(x, output);
    return out;
  }
  if (v.is_array()) {
    nlohmann::json out = nlohmann::json::array();
    for (const nlohmann::json& x : v) out.push_back(replace_references(x, output));
    return out;
  }
  return v;
}

/// Collects a campaign's problems, each naming its field.
struct Problems {
  std::vector<std::string> list;
  void add(const std::string& field, const std::string& what) { list.push_back("field '" + field + "': " + what); }
};

/// The behaviour and robot of the weight set a step makes, for the stand-ins that check the
/// jobs that use it. Empty behaviour: the step makes no weight set (an evaluation).
struct StepOutput {
  std::string behaviour, robot;
};

StepOutput output_of(const CampaignStep& s) {
  if (s.kind == StepKind::eval) return {};
  const nlohmann::json& d = s.definition;
  const auto text = [&](const char* key, const std::string& fallback) {
    const nlohmann::json& v = s.with.contains(key) ? s.with[key] : d.contains(key) ? d[key] : nlohmann::json();
    return v.is_string() ? v.get<std::string>() : fallback;
  };
  const bool base = s.kind == StepKind::derive && s.recipe == DeriveRecipe::shifted_gait;
  return {base ? "base" : text("behaviour", ""), text("robot", sim::kDefaultRobot)};
}

/// A weight set with the behaviour and robot a step will make and zero weights: checks a job
/// that uses the step's output as it will be checked once the output exists.
nlohmann::json stand_in(const StepOutput& o) {
  WeightSet w;
  w.behaviour = o.behaviour;
  w.robot = o.robot;
  try {
    const RobotLayout& layout = sim::robot_model(o.robot).layout;
    w.joint_groups = layout.joint_groups;
    w.weights.assign(static_cast<size_t>(layout.weights_per_set()), 0.0);
  } catch (const std::exception&) {
    w.weights.assign(static_cast<size_t>(3 * kKernels), 0.0);  // the job's own check names the robot
  }
  w.provenance.job = "stand-in";
  return to_json(w);
}

void check_keys(const nlohmann::json& j, const std::set<std::string>& known, const std::string& where,
                Problems& p) {
  for (const auto& [key, value] : j.items())
    if (!known.count(key)) {
      std::string names;
      for (const std::string& k : known) names += (names.empty() ? "" : ", ") + k;
      p.add(where + key, "unknown key (known: " + names + ")");
    }
}

/// Checks a derived step's recipe (damped_gait or shifted_gait) as far as it can be without its base.
void check_derive_definition(const CampaignStep& step, Problems& p) {
  const std::string f = step.field + "." + to_string(step.recipe) + ".";
  const nlohmann::json& d = step.definition;
  const bool damped = step.recipe == DeriveRecipe::damped_gait;
  check_keys(d, damped ? kDampedGaitKeys : kShiftedGaitKeys, f, p);
  if (!d.contains("base")) p.add(f + "base", "missing");
  if (damped) {
    const nlohmann::json& damping = d.value("damping", nlohmann::json());
    if (!damping.is_number() || !(damping.get<double>() >= 0 && damping.get<double>() <= 1))
      p.add(f + "damping", "expected a number in [0, 1]");
    const nlohmann::json& b = d.value("behaviour", nlohmann::json());
    if (!b.is_string() || !valid_behaviour_name(b.get<std::string>()))
      p.add(f + "behaviour", "expected the behaviour the module is for");
  }
  const nlohmann::json& o = d.value("offset", damped ? nlohmann::json::object() : nlohmann::json());
  if (!o.is_object() || (!damped && o.empty()) ||
      !std::all_of(o.begin(), o.end(), [](const nlohmann::json& x) { return x.is_number(); }))
    p.add(f + "offset", "expected an object of numbers by joint group, e.g. {\"CF\": 0.02}");
}

/// Reads one step's fields (not yet its references' targets).
CampaignStep read_step(const nlohmann::json& s, size_t index, const JobPaths& inline_paths,
                       const DefinitionReader& read, Problems& p) {
  CampaignStep step;
  step.field = "steps[" + std::to_string(index) + "]";
  const std::string f = step.field + ".";
  if (!s.is_object()) {
    p.add(step.field, "expected an object");
    return step;
  }
  check_keys(s, kStepKeys, f, p);
  if (!s.contains("id") || !s["id"].is_string() || !valid_behaviour_name(s["id"].get<std::string>()))
    p.add(f + "id", "expected a name of lowercase letters, digits, '_' or '-'");
  else step.id = s["id"].get<std::string>();
  const int kinds = int(s.contains("job")) + int(s.contains("damped_gait")) + int(s.contains("shifted_gait")) +
                    int(s.contains("eval"));
  if (kinds != 1) p.add(step.field, "expected exactly one of 'job', 'damped_gait', 'shifted_gait', 'eval'");
  const char* key = s.contains("job")            ? "job"
                    : s.contains("eval")         ? "eval"
                    : s.contains("shifted_gait") ? "shifted_gait"
                                                 : "damped_gait";
  step.kind = s.contains("job") ? StepKind::job : s.contains("eval") ? StepKind::eval : StepKind::derive;
  if (s.contains("shifted_gait")) step.recipe = DeriveRecipe::shifted_gait;
  step.paths = inline_paths;
  const nlohmann::json& d = s.contains(key) ? s[key] : nlohmann::json();
  if (d.is_string() && step.kind != StepKind::derive) {
    try {
      step.definition = read(d.get<std::string>(), step.paths);
    } catch (const std::exception& e) {
      p.add(f + key, e.what());
    }
  } else if (d.is_object()) {
    step.definition = d;
  } else if (kinds == 1) {
    p.add(f + key, step.kind == StepKind::derive ? "expected an object" : "expected a file path or an object");
  }
  if (step.kind == StepKind::derive && step.definition.is_object()) check_derive_definition(step, p);
  if (s.contains("with")) {
    if (step.kind == StepKind::derive) p.add(f + "with", std::string("a ") + to_string(step.recipe) + " step names its inputs itself");
    else if (!s["with"].is_object()) p.add(f + "with", "expected an object of the fields to replace");
    else step.with = s["with"];
  }
  if (s.contains("after")) {
    const nlohmann::json& a = s["after"];
    if (!a.is_array() || !std::all_of(a.begin(), a.end(), [](const nlohmann::json& x) { return x.is_string(); }))
      p.add(f + "after", "expected a list of step ids");
    else step.after = a.get<std::vector<std::string>>();
  }
  collect_references(step.definition, step.after);
  collect_references(step.with, step.after);
  std::sort(step.after.begin(), step.after.end());
  step.after.erase(std::unique(step.after.begin(), step.after.end()), step.after.end());
  return step;
}

/// The steps in an order where each follows those it needs (file order among the free ones);
/// a cycle leaves steps out, which the caller reports.
std::vector<CampaignStep> in_dependency_order(std::vector<CampaignStep> steps) {
  std::vector<CampaignStep> ordered;
  std::set<std::string> placed;
  for (bool progress = true; progress && !steps.empty();) {
    progress = false;
    for (auto it = steps.begin(); it != steps.end(); ++it)
      if (std::all_of(it->after.begin(), it->after.end(), [&](const std::string& a) { return placed.count(a); })) {
        placed.insert(it->id);
        ordered.push_back(std::move(*it));
        steps.erase(it);
        progress = true;
        break;
      }
  }
  for (CampaignStep& s : steps) ordered.push_back(std::move(s));  // in a cycle: reported, never run
  return ordered;
}

}  // namespace

const char* to_string(StepKind k) {
  switch (k) {
    case StepKind::job: return "job";
    case StepKind::derive: return "derive";
    case StepKind::eval: return "eval";
  }
  return "?";
}

const char* to_string(DeriveRecipe r) { return r == DeriveRecipe::shifted_gait ? "shifted_gait" : "damped_gait"; }

const CampaignStep* Campaign::find(const std::string& id) const {
  for (const CampaignStep& s : steps)
    if (s.id == id) return &s;
  return nullptr;
}

std::string step_weights_kind(const CampaignStep& step) {
  nlohmann::json job = step.definition;
  if (job.is_object() && step.with.is_object()) job.update(step.with);
  return kept_weight_set(job);
}

nlohmann::json resolve_step(const CampaignStep& step,
                            const std::function<nlohmann::json(const std::string&)>& output) {
  nlohmann::json d = step.definition;
  for (const auto& [k, v] : step.with.items()) d[k] = v;
  return replace_references(d, output);
}

WeightSet derive_weights(const CampaignStep& step, const nlohmann::json& resolved) {
  const std::string field = step.field + "." + to_string(step.recipe);
  const WeightSet base = read_weights_field(resolved.at("base"), field + ".base", "step '" + step.id + "'", step.paths);
  const auto offset = resolved.value("offset", std::map<std::string, double>());
  try {
    if (step.recipe == DeriveRecipe::shifted_gait) return shifted_gait(base, offset);
    return damped_gait_module(base, resolved.at("damping").get<double>(), resolved.at("behaviour").get<std::string>(),
                              offset);
  } catch (const std::invalid_argument& e) {
    throw JobError("step '" + step.id + "'", {"field '" + field + "': " + e.what()}, "campaign");
  }
}

namespace {

/// format, version, name and description.
void read_header(const nlohmann::json& j, const std::string& origin, Campaign& c, Problems& p) {
  check_keys(j, kCampaignKeys, "", p);
  // Compared as JSON: j.value() would throw on a value of another type (a 500 on the server).
  if (!j.contains("format") || j["format"] != "locomod.campaign") p.add("format", "expected \"locomod.campaign\"");
  if (!j.contains("version") || j["version"] != 1) p.add("version", "expected 1");
  for (const char* key : {"name", "description"})
    if (j.contains(key) && !j[key].is_string()) p.add(key, "expected a string");
  c.name = j.contains("name") && j["name"].is_string() ? j["name"].get<std::string>()
                                                       : std::filesystem::path(origin).stem().string();
  c.description = j.contains("description") && j["description"].is_string() ? j["description"].get<std::string>() : "";
}

/// The evaluation steps' costs, on the file as it is: a campaign too big to run is refused
/// before its steps are copied, resolved and checked (each of those walks the file).
void refuse_costly_evaluations(const nlohmann::json& steps, const EvalLimits& limits, const std::string& origin,
                               Problems& p) {
  const size_t before = p.list.size();
  for (size_t i = 0; i < steps.size() && i < kMaxSteps; ++i) {
    const nlohmann::json& s = steps[i];
    if (!s.is_object() || !s.contains("eval") || !s["eval"].is_object()) continue;
    const std::string field = "steps[" + std::to_string(i) + "]";
    if (const auto problem = eval_cost_problem(s["eval"], s.contains("with") ? s["with"] : nlohmann::json(), limits,
                                               field + ".eval."))
      p.list.push_back(field + ": " + *problem);
  }
  if (p.list.size() > before) throw JobError(origin, p.list, "campaign");
}

/// Unique ids, dependencies on steps that exist, and no cycle; the steps in dependency order.
std::vector<CampaignStep> ordered_steps(std::vector<CampaignStep> read_steps,
                                        const std::map<std::string, std::string>& field_of, Problems& p) {
  for (const CampaignStep& s : read_steps)
    for (const std::string& a : s.after) {
      if (a == s.id) p.add(s.field, "depends on itself");
      else if (!field_of.count(a)) p.add(s.field, "names no step '" + a + "'");
    }
  std::vector<CampaignStep> steps = in_dependency_order(std::move(read_steps));
  std::set<std::string> placed;
  for (const CampaignStep& s : steps) {
    const bool ready = std::all_of(s.after.begin(), s.after.end(), [&](const std::string& a) { return placed.count(a); });
    placed.insert(s.id);
    if (!ready && std::all_of(s.after.begin(), s.after.end(), [&](const std::string& a) { return field_of.count(a); }))
      p.add(s.field, "is part of a dependency cycle");
  }
  return steps;
}

/// Each job and derived step as it will run, its references stood in by weight sets of the
/// behaviour and robot their steps make: a typo in the last step fails now, not hours later.
void check_as_run(const CampaignStep& s, const std::map<std::string, StepOutput>& outputs, const std::string& origin,
                  const PluginRegistry& plugins, const EvalLimits* eval_limits, Problems& p) {
  std::vector<std::string> bad;
  const auto output = [&](const std::string& id) {
    const StepOutput& o = outputs.at(id);
    if (o.behaviour.empty()) {
      bad.push_back(id);
      return nlohmann::json("@" + id);
    }
    return s.kind == StepKind::eval ? nlohmann::json("@" + id) : stand_in(o);
  };
  const nlohmann::json resolved = resolve_step(s, output);
  for (const std::string& id : bad) p.add(s.field, "uses '" + id + "', an evaluation, which makes no weight set");
  if (!bad.empty()) return;
  try {
    if (s.kind == StepKind::job) parse_job(resolved, origin + ": " + s.field, plugins, s.paths);
    if (s.kind == StepKind::derive && !is_reference(s.definition.at("base"))) derive_weights(s, resolved);
    if (s.kind == StepKind::eval && !resolved.is_object()) p.add(s.field + ".eval", "expected an evaluation plan");
    else if (s.kind == StepKind::eval && eval_limits)
      if (const auto problem = eval_cost_problem(resolved, *eval_limits, s.field + ".eval."))
        p.list.push_back(s.field + " (" + s.id + "): " + *problem);
  } catch (const JobError& e) {
    for (const std::string& problem : e.problems()) p.list.push_back(s.field + " (" + s.id + "): " + problem);
  }
}

}  // namespace

Campaign parse_campaign(const nlohmann::json& j, const std::string& origin, const PluginRegistry& plugins,
                        const JobPaths& inline_paths, const DefinitionReader& read,
                        const EvalLimits* eval_limits) {
  if (!j.is_object()) throw JobError(origin, {"top level: expected a JSON object"}, "campaign");
  Problems p;
  Campaign c;
  read_header(j, origin, c, p);
  const nlohmann::json& steps = j.value("steps", nlohmann::json());
  if (!steps.is_array() || steps.empty() || steps.size() > kMaxSteps)
    p.add("steps", "expected a list of 1 to " + std::to_string(kMaxSteps) + " steps");
  if (eval_limits && steps.is_array()) refuse_costly_evaluations(steps, *eval_limits, origin, p);
  std::vector<CampaignStep> read_steps;
  std::map<std::string, std::string> field_of;  // id -> its step's field
  for (size_t i = 0; steps.is_array() && i < steps.size() && i < kMaxSteps; ++i) {
    CampaignStep s = read_step(steps[i], i, inline_paths, read, p);
    if (!s.id.empty() && field_of.count(s.id)) p.add(s.field + ".id", "'" + s.id + "' is also " + field_of[s.id]);
    else if (!s.id.empty()) field_of[s.id] = s.field;
    read_steps.push_back(std::move(s));
  }
  std::map<std::string, StepOutput> outputs;
  for (const CampaignStep& s : read_steps) outputs[s.id] = output_of(s);
  c.steps = ordered_steps(std::move(read_steps), field_of, p);
  if (!p.list.empty()) throw JobError(origin, p.list, "campaign");
  for (const CampaignStep& s : c.steps) check_as_run(s, outputs, origin, plugins, eval_limits, p);
  if (!p.list.empty()) throw JobError(origin, p.list, "campaign");
  return c;
}

namespace {

/// Reads a step's file as read_campaign_file() and inline_campaign_file() find it: relative to
/// the campaign's folder, then the data search path (core/home.h).
DefinitionReader reader_beside(const std::string& campaign_path) {
  const std::vector<std::string> folders = input_folders(std::filesystem::path(campaign_path).parent_path().string());
  return [folders](const std::string& file, JobPaths& paths) {
    const std::string found = find_in_folders(file, folders);
    if (found.empty()) throw std::runtime_error("no such file: " + file);
    paths = JobPaths{input_folders(std::filesystem::path(found).parent_path().string()), false, ""};
    return read_json_file(found);
  };
}

}  // namespace

Campaign read_campaign_file(const std::string& path, const PluginRegistry& plugins, const EvalLimits& eval_limits) {
  const JobPaths campaign_paths{input_folders(std::filesystem::path(path).parent_path().string()), false, ""};
  return parse_campaign(read_json_file(path), path, plugins, campaign_paths, reader_beside(path), &eval_limits);
}

nlohmann::json inline_campaign_file(const std::string& path) {
  nlohmann::json j = read_json_file(path);
  const DefinitionReader read = reader_beside(path);
  if (!j.contains("steps") || !j["steps"].is_array()) return j;  // the server names what is wrong
  for (nlohmann::json& step : j["steps"])
    for (const char* key : {"job", "eval"})
      if (step.is_object() && step.contains(key) && step[key].is_string()) {
        JobPaths unused;
        try {
          step[key] = read(step[key].get<std::string>(), unused);
        } catch (const std::exception& e) {
          const std::string id = step.contains("id") && step["id"].is_string() ? step["id"].get<std::string>() : "?";
          throw std::runtime_error(path + ": step '" + id + "': " + e.what());
        }
      }
  return j;
}

}  // namespace locomod
