// What every shipped behaviour shares: it loads with a scene of the tree, its reward is the sum of its
// signed terms, and the common instability (core/plugin_reward.cpp) is capped and in radians.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "core/home.h"

#include "tests/plugins/shipped_plugins.h"

using namespace locomod;
using namespace locomod::test;

TEST_CASE("every shipped plugin loads cleanly with a scene of environments/", "[shipped]") {
  CHECK(shipped_plugins().diagnostics().empty());
  CHECK(shipped_plugins().behaviours().size() == shipped_names().size());
  CHECK(shipped_names().size() >= 9);  // the paper's nine at least
  for (const std::string& name : shipped_names()) {
    INFO(name);
    REQUIRE(shipped_plugins().find(name) != nullptr);
    CHECK(std::filesystem::is_regular_file(locomod::resolve_data_file(shipped(name).scene, "environments")));
  }
}

TEST_CASE("every shipped reward is the sum of its signed terms", "[shipped]") {
  for (const std::string& name : shipped_names()) {
    INFO(name);
    const RewardBreakdown r = shipped_reward(name, sample_metrics());
    double sum = 0.0;
    for (const auto& term : r.terms) sum += term.second;
    CHECK(r.total == Approx(sum).margin(1e-12));
    // The kit's terms keep their signs wherever a plugin uses them.
    for (const auto& [key, value] : r.terms) {
      if (key == "distance") CHECK(value > 0.0);
      if (key == "stability" || key == "slip") CHECK(value < 0.0);
    }
  }
}

TEST_CASE("every shipped instability is capped at stability_max", "[shipped]") {
  RolloutMetrics wobbly = sample_metrics();
  wobbly.height_std_m = 100.0;
  wobbly.roll_abs_mean_deg = wobbly.pitch_abs_mean_deg = 180.0;
  for (const std::string& name : shipped_names()) {
    if (!param_defaults(shipped(name)).contains("stability_max")) continue;  // not the kit's instability
    INFO(name);
    CHECK(term(shipped_reward(name, wobbly), "stability") == Approx(-8.0));
    CHECK(term(shipped_reward(name, wobbly, {{"stability_max", 20.0}}), "stability") ==
          Approx(-20.0));
  }
}

TEST_CASE("the instability reads roll and pitch in radians", "[shipped]") {
  RolloutMetrics m{};
  m.pitch_abs_mean_deg = 10.0;
  const nlohmann::json only_pitch = {{"w_stability", 1.0}, {"stability_pitch", 1.0}};
  CHECK(term(shipped_reward("pipe", m, only_pitch), "stability") == Approx(-rad(10.0)));
  m.roll_abs_mean_deg = 10.0;  // pipe's stability_roll is 16
  CHECK(term(shipped_reward("pipe", m, only_pitch), "stability") == Approx(-17.0 * rad(10.0)));
}
