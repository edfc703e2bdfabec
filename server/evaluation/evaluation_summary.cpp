#include "server/evaluation/evaluation_summary.h"

#include <cmath>
#include <map>
#include <tuple>

#include "core/learning_curve.h"
#include "core/metrics_json.h"

namespace locomod {

bool rollout_succeeded(const RolloutMetrics& m) { return m.reached_goal && !m.fell && !m.failed; }

std::vector<EvalGroup> summarise(const std::vector<EvalRollout>& rollouts) {
  using Key = std::tuple<size_t, size_t, size_t>;
  std::map<Key, std::vector<const EvalRollout*>> by_group;
  for (const EvalRollout& r : rollouts) by_group[{r.controller, r.case_index, r.point}].push_back(&r);

  std::vector<EvalGroup> out;
  for (const auto& [key, members] : by_group) {
    EvalGroup g;
    std::tie(g.controller, g.case_index, g.point) = key;
    // One row of summary metrics per valid rollout; mean_and_sd then works column-wise.
    std::vector<std::vector<double>> rows;
    for (const EvalRollout* r : members) {
      ++g.rollouts;
      g.successes += rollout_succeeded(r->metrics);
      if (r->metrics.failed) {
        ++g.failed;
        continue;
      }
      const nlohmann::json m = to_json(r->metrics);
      std::vector<double>& row = rows.emplace_back();
      for (const std::string& name : summary_metrics())
        row.push_back(m[name].is_number() ? m[name].get<double>() : NAN);
    }
    g.success_rate = static_cast<double>(g.successes) / g.rollouts;
    g.success_ci95 = wilson_interval(g.successes, g.rollouts);
    const CurveBand band = mean_and_sd(rows);
    for (size_t i = 0; i < summary_metrics().size(); ++i)
      g.metrics.emplace_back(summary_metrics()[i],
                             rows.empty() ? MetricStats{NAN, NAN} : MetricStats{band.mean[i], band.sd[i]});
    out.push_back(std::move(g));
  }
  return out;
}

}  // namespace locomod
