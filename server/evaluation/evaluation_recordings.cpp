#include "server/evaluation/evaluation_recordings.h"

#include <cctype>
#include <cmath>

namespace locomod {

namespace {

constexpr double kTraceRateHz = 20;

std::string file_part(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '.')
      out += c;
    else if (out.empty() || out.back() != '_')
      out += '_';
  }
  return out.empty() ? "_" : out;
}

double rounded(double x) { return std::round(x * 1e4) / 1e4; }

double abs_sum(const nlohmann::json& values) {
  double s = 0;
  for (const nlohmann::json& v : values) s += std::abs(v.get<double>());
  return s;
}

}  // namespace

std::string recording_stem(const std::string& case_name, const std::string& point, const std::string& controller,
                           uint64_t seed) {
  return file_part(case_name) + "-" + file_part(point) + "-" + file_part(controller) + "-" + std::to_string(seed);
}

nlohmann::json recording_trace(const nlohmann::json& recording, const std::string& label) {
  const nlohmann::json& frames = recording.at("frames");
  const nlohmann::json& modules = recording.at("modules");
  const size_t joints = recording.at("joints").size();
  const double dt = frames.size() > 1 ? frames[1].at("t").get<double>() - frames[0].at("t").get<double>() : 1.0;
  const size_t stride = std::max<size_t>(1, static_cast<size_t>(std::lround(1 / (kTraceRateHz * dt))));

  nlohmann::json t = nlohmann::json::array();
  nlohmann::json targets(joints, nlohmann::json::array()), positions(joints, nlohmann::json::array());
  nlohmann::json contribution(modules.size() > 0 ? modules.size() - 1 : 0, nlohmann::json::array());
  for (size_t i = 0; i < frames.size(); i += stride) {
    const nlohmann::json& f = frames[i];
    t.push_back(rounded(f.at("t").get<double>()));
    for (size_t j = 0; j < joints; ++j) {
      targets[j].push_back(rounded(f.at("targets")[j].get<double>()));
      positions[j].push_back(rounded(f.at("positions")[j].get<double>()));
    }
    const nlohmann::json& c = f.at("contributions");
    const double base = abs_sum(c[0]);
    for (size_t m = 1; m < modules.size(); ++m)
      contribution[m - 1].push_back(c[m].is_null() || base == 0 ? nlohmann::json() : nlohmann::json(rounded(abs_sum(c[m]) / base)));
  }
  nlohmann::json others = nlohmann::json::array();
  for (size_t m = 1; m < modules.size(); ++m) others.push_back(modules[m]);
  return {{"label", label},           {"t", t},          {"joints", recording.at("joints")}, {"targets", targets},
          {"positions", positions},   {"modules", others}, {"contribution", contribution}};
}

}  // namespace locomod
