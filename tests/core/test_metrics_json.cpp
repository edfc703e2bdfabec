#include <catch2/catch.hpp>

#include <cmath>

#include "core/metrics_json.h"

using namespace locomod;

TEST_CASE("metrics survive a JSON round trip, NaN included") {
  RolloutMetrics m{};
  m.distance_m = 0.42;
  m.steps = 360;
  m.slip = 0.25;
  m.height_max_m = NAN;
  m.final_position[1] = -0.5;
  m.reached_goal = 1;
  const nlohmann::json j = to_json(m);
  CHECK(j["distance_m"] == 0.42);
  CHECK(j["reached_goal"] == true);
  CHECK(j["height_max_m"].is_null());
  const RolloutMetrics back = metrics_from_json(nlohmann::json::parse(j.dump()));
  CHECK(back.distance_m == 0.42);
  CHECK(back.steps == 360);
  CHECK(back.final_position[1] == -0.5);
  CHECK(back.reached_goal == 1);
  CHECK(std::isnan(back.height_max_m));
}

TEST_CASE("metrics_from_json names a missing field") {
  nlohmann::json j = to_json(RolloutMetrics{});
  j.erase("slip");
  CHECK_THROWS_WITH(metrics_from_json(j), Catch::Contains("slip"));
}
