#include "server/evaluation/evaluation_table.h"

#include <algorithm>
#include <cstdio>

#include "server/evaluation/evaluation_report.h"

namespace locomod {

namespace {

std::vector<std::string> columns(const EvalCase& c) {
  std::vector<std::string> out;
  for (const std::string& m : c.plot)
    if (m != "success_rate") out.push_back(m);
  if (!std::count(out.begin(), out.end(), "distance_m")) out.push_back("distance_m");
  return out;
}

std::string pad(const std::string& s, size_t width) {
  return s.size() >= width ? s + " " : s + std::string(width - s.size(), ' ');
}

}  // namespace

std::string report_table(const EvalPlan& plan, const std::vector<EvalGroup>& groups) {
  const std::vector<EvalController> controllers = plan.controllers();
  size_t label_width = 12;
  for (const EvalController& c : controllers) label_width = std::max(label_width, c.label.size() + 2);
  std::string out;
  char buf[96];
  for (size_t ci = 0; ci < plan.cases.size(); ++ci) {
    const EvalCase& c = plan.cases[ci];
    const std::vector<SweepPoint> points = c.points();
    const std::vector<std::string> metrics = columns(c);
    size_t point_width = 8;
    for (const SweepPoint& p : points) point_width = std::max(point_width, point_label(p).size() + 2);
    out += "case " + c.name + " (" + c.scene + ", " + std::to_string(c.seeds.size()) +
           (c.exact ? " seeds: every start phase, rates exact" : " seeds") + ")\n  ";
    out += pad("point", point_width) + pad("controller", label_width) +
           pad(c.exact ? "success (exact)" : "success [95% CI]", 30);
    for (const std::string& m : metrics) out += pad(m, 22);
    out += "\n";
    for (const EvalGroup& g : groups) {
      if (g.case_index != ci) continue;
      // The rate with its 95 % Wilson interval (none for an exact rate); failed rollouts are left
      // out of the metric means, so say how many there were.
      int n = c.exact ? std::snprintf(buf, sizeof buf, "%d/%d exact", g.successes, g.rollouts)
                      : std::snprintf(buf, sizeof buf, "%d/%d [%.0f-%.0f%%]", g.successes, g.rollouts,
                                      100 * g.success_ci95.lo, 100 * g.success_ci95.hi);
      if (g.failed > 0) std::snprintf(buf + n, sizeof buf - n, " (%d failed)", g.failed);
      out += "  " + pad(point_label(points[g.point]), point_width) + pad(controllers[g.controller].label, label_width) +
             pad(buf, 30);
      for (const std::string& m : metrics) {
        const auto it = std::find_if(g.metrics.begin(), g.metrics.end(), [&](const auto& s) { return s.first == m; });
        if (g.failed == g.rollouts)
          std::snprintf(buf, sizeof buf, "-");
        else
          std::snprintf(buf, sizeof buf, "%.4g +- %.2g", it->second.mean, it->second.sd);
        out += pad(buf, 22);
      }
      out += "\n";
    }
  }
  return out;
}

}  // namespace locomod
