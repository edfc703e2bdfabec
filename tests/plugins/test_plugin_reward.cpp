#include "core/plugin_reward.h"

#include <catch2/catch.hpp>

#include <stdexcept>

#include "tests/plugins/shipped_plugins.h"

using locomod::evaluate_reward;

namespace {

const LocomodParam kParams[] = {{"w_distance", 2.0, "doc"}, {"w_slip", 0.5, "doc"}};
const char* const kTerms[] = {"distance", "slip", "unwritten"};

double reward(const LocomodRolloutMetrics* m, const double* p, const LocomodRobot* robot, double* t) {
  (void)robot;
  t[0] = p[0] * m->distance_m;
  t[1] = -p[1] * m->slip;
  return t[0] + t[1];
}

LocomodPlugin probe() {
  LocomodPlugin p{};
  p.name = "probe";
  p.params = kParams;
  p.param_count = 2;
  p.reward_terms = kTerms;
  p.reward_term_count = 3;
  p.reward = reward;
  return p;
}

}  // namespace

TEST_CASE("evaluate_reward returns the total and every named term in order", "[plugin_reward]") {
  LocomodRolloutMetrics m{};
  m.distance_m = 0.5;
  m.slip = 0.4;
  const locomod::RewardBreakdown r = evaluate_reward(probe(), m, {3.0, 1.0}, *locomod::test::hexapod_view());
  CHECK(r.total == Approx(1.5 - 0.4));
  REQUIRE(r.terms.size() == 3);
  CHECK(r.terms[0] == std::make_pair(std::string("distance"), 1.5));
  CHECK(r.terms[1].first == "slip");
  CHECK(r.terms[1].second == Approx(-0.4));
  CHECK(r.terms[2] == std::make_pair(std::string("unwritten"), 0.0));
}

TEST_CASE("evaluate_reward rejects a parameter count that does not match", "[plugin_reward]") {
  CHECK_THROWS_AS(evaluate_reward(probe(), LocomodRolloutMetrics{}, {1.0}, *locomod::test::hexapod_view()), std::invalid_argument);
}
