#include <catch2/catch.hpp>

#include <cmath>

#include "core/cpg.h"

using namespace locomod;

namespace {
// The oscillator's own period, measured independently of measure_cycle(): total unwrapped
// rotation angle over many steps on the limit cycle.
double rotation_period(const CpgConfig& cfg) {
  const So2Oscillator osc(cfg);
  CpgOutput o = kCpgInitial;
  for (int t = 0; t < 3000; ++t) o = osc.next(o);
  double turned = 0;
  const int steps = 40000;
  for (int t = 0; t < steps; ++t) {
    const CpgOutput n = osc.next(o);
    turned += std::remainder(std::atan2(n[1], n[0]) - std::atan2(o[1], o[0]), 2 * M_PI);
    o = n;
  }
  return steps * 2 * M_PI / std::abs(turned);
}
}  // namespace

TEST_CASE("measured CPG period matches the oscillator's own period", "[cpg]") {
  for (double phi : {0.01 * M_PI, 0.015 * M_PI}) {
    CpgConfig cfg;
    cfg.phi = phi;
    const CpgCycle c = measure_cycle(cfg);
    INFO("phi/pi = " << phi / M_PI << ", measured " << c.period);
    CHECK(std::abs(c.period - rotation_period(cfg)) <= 1.0);
    CHECK(std::abs(static_cast<double>(c.samples.size()) - c.period) <= 1.0);
  }
}

TEST_CASE("phi = 0.01 pi oscillates at 0.30 Hz at 60 Hz control", "[cpg]") {
  CpgConfig cfg;
  cfg.phi = 0.01 * M_PI;
  const double hz = 60.0 / measure_cycle(cfg).period;
  INFO("frequency " << hz << " Hz");
  CHECK(std::abs(hz - 0.30) <= 0.01);
}

TEST_CASE("the default phi = 0.015 pi has the reference code's ~134-step period", "[cpg]") {
  const CpgCycle c = measure_cycle(CpgConfig{});
  CHECK(c.period == Approx(133.9).margin(0.5));
  // First recorded sample sits just past the o1 sign change on the o0 < 0 side.
  CHECK(c.samples.front()[0] < 0);
  CHECK(std::abs(c.samples.front()[1]) < 0.02);
}

TEST_CASE("configs that do not oscillate are rejected", "[cpg]") {
  CHECK_THROWS_AS(measure_cycle({0.9, 0.015 * M_PI}), std::invalid_argument);
  CHECK_THROWS_AS(measure_cycle({1.01, 0.0}), std::invalid_argument);
  CHECK_THROWS_AS(measure_cycle({1.01, M_PI}), std::invalid_argument);
}
