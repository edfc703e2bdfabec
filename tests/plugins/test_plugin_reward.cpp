#include "core/plugin_reward.h"

#include <catch2/catch.hpp>

#include <stdexcept>

#include "tests/plugins/shipped_plugins.h"

using locomod::Behaviour;
using locomod::evaluate_reward;
using locomod::reward_problems;
using locomod::test::hexapod_view;

namespace {

double code_term(const char* term, const LocomodRolloutMetrics* m, const LocomodParams* p, const LocomodRobot* robot) {
  (void)robot;
  return std::string(term) == "lateral" ? -locomod_param(p, "w_lateral") * m->lateral_m : 0.0;
}
const locomod::PluginCode kCode = locomod::PluginCode::from_descriptor(
    {LOCOMOD_PLUGIN_ABI_VERSION, sizeof(LocomodPlugin), "probe", 0, nullptr, nullptr, code_term});

Behaviour probe() {
  Behaviour b;
  b.name = "probe";
  b.kind = "advanced";
  b.filter = locomod::FilterSource::Activation;
  b.code = &kCode;
  b.params = {{"w_distance", 2.0, ""}, {"w_slip", 0.5, ""}, {"w_lateral", 1.0, ""}};
  b.reward = {{"distance", "w_distance * distance_m", false, ""},
              {"slip", "-w_slip * slip", false, ""},
              {"width", "-(width_max_m - robot_width_m)", false, ""},
              {"lateral", "", true, ""}};
  return b;
}

}  // namespace

TEST_CASE("evaluate_reward returns every named term in order and their sum", "[plugin_reward]") {
  LocomodRolloutMetrics m{};
  m.distance_m = 0.5;
  m.slip = 0.4;
  m.width_max_m = 0.5;
  m.lateral_m = 0.25;
  const locomod::RewardBreakdown r = evaluate_reward(probe(), m, {3.0, 1.0, 2.0}, *hexapod_view());
  REQUIRE(r.terms.size() == 4);
  CHECK(r.terms[0] == std::make_pair(std::string("distance"), 1.5));
  CHECK(r.terms[1].first == "slip");
  CHECK(r.terms[1].second == Approx(-0.4));
  CHECK(r.terms[2].second == Approx(-(0.5 - hexapod_view()->get()->width_m)));
  CHECK(r.terms[3] == std::make_pair(std::string("lateral"), -0.5));
  CHECK(r.total == r.terms[0].second + r.terms[1].second + r.terms[2].second + r.terms[3].second);
}

TEST_CASE("a formula gives the bits the C expression of the same shape gives", "[plugin_reward]") {
  Behaviour b = probe();
  b.params.push_back({"w_stability", 1.0, ""});
  b.params.push_back({"stability_height_std", 120.0, ""});
  b.params.push_back({"stability_heading", 3.0, ""});
  b.params.push_back({"stability_roll", 4.0, ""});
  b.params.push_back({"stability_pitch", 4.0, ""});
  b.params.push_back({"stability_max", 8.0, ""});
  b.reward = {{"stability", "-instability", false, ""}};
  const LocomodRolloutMetrics m = locomod::test::sample_metrics();
  const auto rad = [](double deg) { return deg * (3.14159265358979323846 / 180.0); };
  const double raw = 120.0 * m.height_std_m + 3.0 * rad(m.heading_abs_mean_deg) + 4.0 * rad(m.roll_abs_mean_deg) +
                     4.0 * rad(m.pitch_abs_mean_deg);
  const double c = -(1.0 * raw < 8.0 ? 1.0 * raw : 8.0);
  std::vector<double> values;
  for (const auto& p : b.params) values.push_back(p.value);
  CHECK(evaluate_reward(b, m, values, *hexapod_view()).total == c);  // exactly, not approximately
}

TEST_CASE("evaluate_reward rejects a parameter count that does not match", "[plugin_reward]") {
  CHECK_THROWS_AS(evaluate_reward(probe(), LocomodRolloutMetrics{}, {1.0}, *hexapod_view()), std::invalid_argument);
}

TEST_CASE("reward_problems names each broken term", "[plugin_reward]") {
  CHECK(reward_problems(probe(), *hexapod_view()).empty());
  Behaviour b = probe();
  b.reward[1].formula = "-w_slipp * slip";
  b.reward.push_back({"height", "-height_error", false, ""});  // needs desired_height
  b.params.push_back({"slip", 1.0, ""});                        // shadows a metric
  const std::vector<std::string> problems = reward_problems(b, *hexapod_view());
  REQUIRE(problems.size() == 3);
  CHECK(problems[0] == "parameters: 'slip' is the name of a metric or quantity the reward reads");
  CHECK_THAT(problems[1], Catch::StartsWith("reward[1] (slip).formula: bad expression '-w_slipp * slip'"));
  CHECK_THAT(problems[2], Catch::Contains("the common quantity height_error") && Catch::Contains("'desired_height'"));
  b = probe();
  b.code = nullptr;
  CHECK(reward_problems(b, *hexapod_view()) ==
        std::vector<std::string>{"reward[3] (lateral): marked code, but the behaviour's library has no reward_term"});
}
