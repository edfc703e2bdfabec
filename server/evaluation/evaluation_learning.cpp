#include "server/evaluation/evaluation_learning.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace locomod {

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  return cells;
}

}  // namespace

std::vector<double> read_reward_curve(const std::string& log_csv) {
  std::ifstream in(log_csv);
  if (!in) throw std::runtime_error(log_csv + ": cannot open file");
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(log_csv + ": empty, expected a header line");
  const std::vector<std::string> header = split(line);
  const auto col = std::find(header.begin(), header.end(), "reward_mean");
  if (col == header.end()) throw std::runtime_error(log_csv + ": line 1: no column 'reward_mean'");
  const size_t at = col - header.begin();
  std::vector<double> curve;
  for (int n = 2; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    const std::vector<std::string> cells = split(line);
    const std::string where = log_csv + ": line " + std::to_string(n) + ": reward_mean";
    if (at >= cells.size()) throw std::runtime_error(where + ": missing");
    size_t used = 0;
    double v = NAN;
    try {
      v = std::stod(cells[at], &used);
    } catch (const std::exception&) {
    }
    if (used != cells[at].size() || !std::isfinite(v))
      throw std::runtime_error(where + ": '" + cells[at] + "' is not a finite number");
    curve.push_back(v);
  }
  return curve;
}

LearningCurves learning_curves(std::string label, std::vector<std::string> runs,
                               std::vector<std::vector<double>> curves) {
  LearningCurves c;
  c.label = std::move(label);
  c.runs = std::move(runs);
  c.curves = std::move(curves);
  for (const std::vector<double>& curve : c.curves) c.iterations_to_90pct.push_back(iterations_to_fraction(curve));
  c.band = mean_and_sd(c.curves);
  return c;
}

std::vector<double> run_folder_curve(const std::string& folder) { return read_reward_curve(folder + "/log.csv"); }

std::vector<LearningCurves> plan_learning(const EvalPlan& files, const EvalPlan& written, const CurveReader& read) {
  std::vector<LearningCurves> out;
  for (size_t g = 0; g < files.learning.size(); ++g) {
    std::vector<std::vector<double>> curves;
    for (const std::string& run : files.learning[g].runs) curves.push_back(read(run));
    out.push_back(learning_curves(written.learning[g].label, written.learning[g].runs, std::move(curves)));
  }
  return out;
}

nlohmann::json to_json(const LearningCurves& c) {
  nlohmann::json runs = nlohmann::json::array();
  for (size_t i = 0; i < c.runs.size(); ++i)
    runs.push_back(
        {{"folder", c.runs[i]}, {"iterations", c.curves[i].size()}, {"iterations_to_90pct", c.iterations_to_90pct[i]}});
  std::vector<int> sorted = c.iterations_to_90pct;
  std::sort(sorted.begin(), sorted.end());
  return {{"label", c.label},
          {"runs", runs},
          {"median_iterations_to_90pct", sorted.empty() ? -1 : sorted[sorted.size() / 2]},
          {"reward_mean", c.band.mean},
          {"reward_sd", c.band.sd}};
}

}  // namespace locomod
