#include "core/behaviour_manifest.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/json_fields.h"
#include "core/plugin_params.h"

namespace locomod {

namespace {

std::string name_field(const JsonFields& f, const std::string& field) {
  const std::string name = f.string(field);
  if (!valid_behaviour_name(name)) f.fail(field, "'" + printable(name) + "' is not a name (letters, digits, '_' and '-', at most 64)");
  return name;
}

FilterSource filter_source(const JsonFields& f, const std::string& kind) {
  const std::string fallback = kind == "base" ? "none" : kind == "advanced" ? "activation" : "code";
  const std::string source = f.has("filter") ? f.string("filter") : fallback;
  if (source != "none" && source != "activation" && source != "code")
    f.fail("filter", "expected \"none\", \"activation\" or \"code\"");
  if ((kind == "base") != (source == "none"))
    f.fail("filter", kind == "base" ? "a base has no filter (\"none\")" : "a " + kind + " module needs a signal (\"activation\" or \"code\")");
  return source == "none" ? FilterSource::None : source == "activation" ? FilterSource::Activation : FilterSource::Code;
}

std::vector<BehaviourParam> read_params(const JsonFields& f) {
  std::vector<BehaviourParam> params;
  if (!f.has("parameters")) return params;
  if (!f.at("parameters").is_array()) f.fail("parameters", "expected an array of {name, value, doc}");
  std::set<std::string> seen;
  for (size_t i = 0; i < f.at("parameters").size(); ++i) {
    const JsonFields p = f.element("parameters", i);
    p.check_keys({"name", "value", "doc"});
    BehaviourParam param{name_field(p, "name"), p.number("value"), p.has("doc") ? p.string("doc") : ""};
    if (!seen.insert(param.name).second) p.fail("name", "duplicate parameter '" + param.name + "'");
    if (std::abs(param.value) > kMaxParamMagnitude) p.fail("value", "must be in [-1e6, 1e6]");
    params.push_back(std::move(param));
  }
  return params;
}

std::vector<RewardTerm> read_reward(const JsonFields& f) {
  if (!f.at("reward").is_array() || f.at("reward").empty()) f.fail("reward", "expected a non-empty array of terms");
  std::vector<RewardTerm> terms;
  std::set<std::string> seen;
  for (size_t i = 0; i < f.at("reward").size(); ++i) {
    const JsonFields t = f.element("reward", i);
    t.check_keys({"term", "formula", "code", "doc"});
    RewardTerm term{name_field(t, "term"), "", t.has("code") && t.boolean("code"), t.has("doc") ? t.string("doc") : ""};
    if (!seen.insert(term.name).second) t.fail("term", "duplicate term '" + term.name + "'");
    if (term.code == t.has("formula")) t.fail("formula", "give a formula, or \"code\": true for a term the library computes");
    if (!term.code) term.formula = t.string("formula");
    terms.push_back(std::move(term));
  }
  return terms;
}

}  // namespace

bool valid_behaviour_name(const std::string& name) {
  if (name.empty() || name.size() > 64) return false;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
    if (!ok) return false;
  }
  return true;
}

Behaviour read_manifest(const std::string& path) {
  const nlohmann::json j = read_json_file(path);
  const JsonFields f(j, path);
  f.check_format("locomod.behaviour", 1);
  f.check_keys({"format", "version", "name", "aliases", "kind", "description", "notes", "training", "inhibits", "sensors", "filter", "parameters", "reward", "plans"});
  Behaviour b;
  b.manifest_file = path;
  b.name = name_field(f, "name");
  if (f.has("aliases")) {
    for (const std::string& alias : f.strings("aliases")) {
      if (!valid_behaviour_name(alias)) f.fail("aliases", "'" + printable(alias) + "' is not a name");
      b.aliases.push_back(alias);
    }
  }
  b.kind = f.string("kind");
  if (b.kind != "base" && b.kind != "primitive" && b.kind != "advanced")
    f.fail("kind", "expected \"base\", \"primitive\" or \"advanced\"");
  b.description = f.string("description");
  if (f.has("notes")) b.notes = f.string("notes");
  const JsonFields training = f.object("training");
  training.check_keys({"scene", "rollout_seconds", "noise_sigma"});
  b.scene = training.string("scene");
  if (b.scene.empty()) training.fail("scene", "expected a scene file name");
  b.rollout_seconds = training.number("rollout_seconds");
  if (!(b.rollout_seconds > 0.0)) training.fail("rollout_seconds", "must be > 0");
  b.noise_sigma = training.number("noise_sigma");
  if (b.noise_sigma < 0.0) training.fail("noise_sigma", "must be >= 0");
  if (f.has("inhibits")) {
    if (!f.at("inhibits").is_array()) f.fail("inhibits", "expected an array of module names");
    for (size_t i = 0; i < f.at("inhibits").size(); ++i) {
      const nlohmann::json& name = f.at("inhibits")[i];
      if (!name.is_string() || !valid_behaviour_name(name.get<std::string>()))
        f.fail("inhibits[" + std::to_string(i) + "]", "expected a module name");
      b.inhibits.push_back(name.get<std::string>());
    }
  }
  if (f.has("sensors")) {
    const nlohmann::json& sensors = f.at("sensors");
    if (!sensors.is_array()) f.fail("sensors", "expected an array of sensor names");
    for (size_t i = 0; i < sensors.size(); ++i) {
      const auto& known = behaviour_sensors();
      if (!sensors[i].is_string() || std::find(known.begin(), known.end(), sensors[i].get<std::string>()) == known.end())
        f.fail("sensors[" + std::to_string(i) + "]", "expected \"imu\" or \"range\"");
      b.sensors.push_back(sensors[i].get<std::string>());
    }
  }
  if (f.has("plans")) b.plans = f.strings("plans");
  b.filter = filter_source(f, b.kind);
  b.params = read_params(f);
  b.reward = read_reward(f);
  return b;
}

}  // namespace locomod
