#include "server/evaluation/evaluation_csv.h"

#include <cstdio>
#include <set>

#include "core/metrics_json.h"
#include "server/evaluation/evaluation_summary.h"

namespace locomod {

namespace {

std::string number(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", x);
  return buf;
}

std::string cell(const nlohmann::json& v) {
  if (v.is_boolean()) return v.get<bool>() ? "1" : "0";
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  if (v.is_number()) return number(v.get<double>());
  return "";  // null: a non-finite value
}

std::string text(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

std::string report_csv(const EvalPlan& plan, const std::vector<EvalRollout>& rollouts) {
  std::set<std::string> params;
  for (const EvalCase& c : plan.cases)
    for (const auto& [name, values] : c.sweep) params.insert(name);
  const nlohmann::json fields = to_json(RolloutMetrics{});

  std::string csv = "controller,case,scene";
  for (const std::string& p : params) csv += "," + p;
  csv += ",seed,success,failure";
  for (const auto& [name, v] : fields.items())
    csv += name == "final_position" ? ",final_x,final_y,final_z" : "," + name;
  csv += "\n";

  const std::vector<EvalController> controllers = plan.controllers();
  std::vector<std::vector<SweepPoint>> points;
  for (const EvalCase& c : plan.cases) points.push_back(c.points());
  for (const EvalRollout& r : rollouts) {
    const EvalCase& c = plan.cases[r.case_index];
    const SweepPoint& point = points[r.case_index][r.point];
    csv += text(controllers[r.controller].label) + "," + text(c.name) + "," + text(c.scene);
    for (const std::string& p : params) csv += "," + (point.count(p) ? number(point.at(p)) : "");
    csv += "," + std::to_string(r.seed) + "," + (rollout_succeeded(r.metrics) ? "1" : "0") + "," + text(r.failure);
    const nlohmann::json m = to_json(r.metrics);
    for (const auto& [name, v] : fields.items()) {
      if (name != "final_position") {
        csv += "," + cell(m[name]);
        continue;
      }
      for (const nlohmann::json& x : m[name]) csv += "," + cell(x);
    }
    csv += "\n";
  }
  return csv;
}

}  // namespace locomod
