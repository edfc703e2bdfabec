// The minimal plugin of docs/plugins.md, extracted from the page and built by CMake.
#include <catch2/catch.hpp>

#include "tests/plugins/shipped_plugins.h"

using namespace locomod;
using namespace locomod::test;

TEST_CASE("the documented example plugin loads and behaves as the page says", "[docs_example]") {
  const PluginRegistry registry = PluginRegistry::load_from({LOCOMOD_TEST_FIXTURE_DIR "/docs"});
  CHECK(registry.diagnostics().empty());
  const Behaviour& plugin = registry.get("yaw_hold");
  CHECK(std::string(plugin.kind) == "primitive");

  SignalFilter filter(plugin, resolve_params(plugin, nullptr, "test"), hexapod_view());
  SensorFrame frame = frame_at(0.0);
  frame.yaw = 1.0;  // the start heading
  CHECK(filter.step(frame) == LegSignals(6, 0.0));
  frame.yaw = 1.5;  // turned left by 0.5 rad: y = 0.1 * 0.5
  const LegSignals s = filter.step(frame);
  CHECK(s[0] == Approx(0.05));
  CHECK(s[5] == Approx(-0.05));

  RolloutMetrics m{};
  m.distance_m = 0.5;
  m.heading_change_deg = -10.0;
  const RewardBreakdown r = evaluate_reward(plugin, m, resolve_params(plugin, {{"w_heading", 0.1}}, "test"), *hexapod_view());
  CHECK(term(r, "heading") == Approx(-1.0));
  CHECK(r.total == Approx(0.5 - 1.0));
}
