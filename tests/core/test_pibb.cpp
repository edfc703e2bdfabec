#include <catch2/catch.hpp>

#include <cmath>

#include "core/pibb.h"

using namespace locomod;

namespace {
// Reward of the 60-dimensional quadratic test problem, optimum at distance 1 from the origin.
double quadratic(const std::vector<double>& theta) {
  const double target = 1.0 / std::sqrt(static_cast<double>(theta.size()));
  double d = 0;
  for (double x : theta) d += (x - target) * (x - target);
  return -d;
}

void iterate(Pibb& p) {
  std::vector<double> rewards;
  for (const auto& candidate : p.ask()) rewards.push_back(quadratic(candidate));
  p.tell(rewards);
}
}  // namespace

TEST_CASE("a hand-computed 3-rollout update", "[pibb]") {
  PibbConfig cfg;
  cfg.rollouts = 3;
  cfg.sigma = 0.1;
  cfg.seed = 5;
  const std::vector<double> theta0 = {1.0, -2.0};
  Pibb p(theta0, cfg);
  const auto asked = p.ask();
  REQUIRE(asked.size() == 3);
  CHECK(p.ask() == asked);  // repeated ask() before tell() hands out the same roll-outs

  // The noise is sigma times the seeded normal sequence, roll-out by roll-out.
  NormalSampler normal(5);
  std::vector<std::vector<double>> eps(3, std::vector<double>(2));
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 2; ++i) {
      eps[k][i] = 0.1 * normal();
      CHECK(asked[k][i] == theta0[i] + eps[k][i]);
    }
  // R = {1, 3, 2}: S = {e^0, e^10, e^5}, P = S / (1 + e^10 + e^5).
  p.tell({1.0, 3.0, 2.0});
  const double P[3] = {4.509404123635488e-05, 0.9932623568421743, 0.006692549116589287};
  for (int i = 0; i < 2; ++i)
    CHECK(p.theta()[i] == Approx(theta0[i] + P[0] * eps[0][i] + P[1] * eps[1][i] + P[2] * eps[2][i]).margin(1e-12));
  CHECK(p.sigma() == 0.1 * 0.995);
  CHECK(p.iteration() == 1);
}

TEST_CASE("equal rewards average the noise without dividing by zero", "[pibb]") {
  PibbConfig cfg;
  cfg.rollouts = 4;
  Pibb p({0.0, 0.0, 0.0}, cfg);
  const auto asked = p.ask();
  p.tell({2.0, 2.0, 2.0, 2.0});
  for (int i = 0; i < 3; ++i) {
    const double mean = (asked[0][i] + asked[1][i] + asked[2][i] + asked[3][i]) / 4;
    CHECK(std::isfinite(p.theta()[i]));
    CHECK(p.theta()[i] == Approx(mean).margin(1e-15));
  }
}

TEST_CASE("PI^BB solves a 60-dimensional quadratic", "[pibb]") {
  PibbConfig cfg;
  cfg.seed = 2024;
  Pibb p(std::vector<double>(60, 0.0), cfg);
  for (int it = 0; it < 300; ++it) iterate(p);
  const double distance = std::sqrt(-quadratic(p.theta()));
  INFO("distance after 300 iterations: " << distance);
  CHECK(distance < 0.15);
  CHECK(p.sigma() == Approx(0.02 * std::pow(0.995, 300)).epsilon(1e-12));
}

TEST_CASE("a resumed run continues bit-identically", "[pibb]") {
  PibbConfig cfg;
  cfg.seed = 77;
  Pibb straight(std::vector<double>(60, 0.0), cfg);
  for (int it = 0; it < 100; ++it) iterate(straight);

  Pibb first(std::vector<double>(60, 0.0), cfg);
  for (int it = 0; it < 37; ++it) iterate(first);
  Pibb resumed = Pibb::from_state(nlohmann::json::parse(first.state().dump()));
  CHECK(resumed.iteration() == 37);
  for (int it = 37; it < 100; ++it) iterate(resumed);
  CHECK(resumed.theta() == straight.theta());
  CHECK(resumed.sigma() == straight.sigma());

  // Also between ask() and tell(): the pending roll-outs survive the round trip.
  Pibb asked(std::vector<double>(60, 0.0), cfg);
  const auto candidates = asked.ask();
  CHECK(Pibb::from_state(nlohmann::json::parse(asked.state().dump())).ask() == candidates);
}

TEST_CASE("a parameter with noise scale 0 stays where it starts, the others draw as without scales", "[pibb]") {
  PibbConfig plain;
  plain.seed = 9;
  PibbConfig scaled = plain;
  scaled.noise_scale = {1.0, 0.0, 1.0};
  Pibb a(std::vector<double>(3, 0.0), plain), b(std::vector<double>(3, 0.0), scaled);
  const auto ca = a.ask(), cb = b.ask();
  for (size_t k = 0; k < ca.size(); ++k) {
    CHECK(cb[k][0] == ca[k][0]);
    CHECK(cb[k][1] == 0.0);
    CHECK(cb[k][2] == ca[k][2]);
  }
  for (int it = 0; it < 20; ++it) iterate(b);
  CHECK(b.theta()[1] == 0.0);
  CHECK(b.theta()[0] != 0.0);
  Pibb resumed = Pibb::from_state(nlohmann::json::parse(b.state().dump()));
  iterate(resumed);
  CHECK(resumed.theta()[1] == 0.0);
  scaled.noise_scale = {1.0, 0.0};
  CHECK_THROWS_WITH(Pibb(std::vector<double>(3, 0.0), scaled), Catch::Contains("2 noise scales for 3"));
}

TEST_CASE("PI^BB rejects misuse", "[pibb]") {
  Pibb p({0.0}, PibbConfig{});
  CHECK_THROWS_AS(p.tell(std::vector<double>(8, 0.0)), std::logic_error);
  p.ask();
  CHECK_THROWS_AS(p.tell({1.0, 2.0}), std::invalid_argument);
  std::vector<double> rewards(8, 0.0);
  rewards[3] = NAN;
  CHECK_THROWS_AS(p.tell(rewards), std::invalid_argument);
  CHECK_THROWS_AS(Pibb({}, PibbConfig{}), std::invalid_argument);
  CHECK_THROWS_AS(Pibb::from_state(nlohmann::json{{"format", "locomod.pibb"}}), std::runtime_error);
}
