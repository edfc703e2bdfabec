#include "core/plugin_filter.h"

#include <catch2/catch.hpp>

#include <cstring>
#include <stdexcept>

#include "tests/plugins/shipped_plugins.h"

using locomod::LegSignals;
using locomod::SignalFilter;
using locomod::test::hexapod_view;

namespace {

// A counter filter: state counts steps from params[0]; the signal is count * activation.
struct Counter {
  double count;
  double garbage_check;
};

void counter_reset(void* state, const double* p, const LocomodRobot*) {
  auto* s = static_cast<Counter*>(state);
  s->count = p[0];
}

void counter_step(void* state, const double*, const LocomodRobot* robot, const LocomodSensorFrame* frame,
                  double activation, double* signal) {
  auto* s = static_cast<Counter*>(state);
  s->count += 1.0;
  for (uint32_t leg = 0; leg < robot->leg_count; ++leg) signal[leg] = s->count * activation + s->garbage_check;
  signal[robot->leg_count - 1] = frame->roll;
}

const LocomodParam kParams[] = {{"start", 10.0, "doc"}};

LocomodPlugin counter() {
  LocomodPlugin p{};
  p.name = "counter";
  p.params = kParams;
  p.param_count = 1;
  p.filter_state_size = sizeof(Counter);
  p.filter_reset = counter_reset;
  p.filter_step = counter_step;
  return p;
}

}  // namespace

TEST_CASE("the filter state is zeroed, reset with the params, and stepped", "[plugin_filter]") {
  const LocomodPlugin plugin = counter();
  SignalFilter filter(plugin, {10.0}, hexapod_view());
  LocomodSensorFrame frame{};
  frame.roll = 0.25;
  CHECK(filter.step(frame, 1.0) == LegSignals{11, 11, 11, 11, 11, 0.25});
  CHECK(filter.step(frame, 0.5) == LegSignals{6, 6, 6, 6, 6, 0.25});
  filter.reset();
  CHECK(filter.step(frame, 1.0)[0] == 11.0);
}

TEST_CASE("a copied filter carries on from the same state independently", "[plugin_filter]") {
  const LocomodPlugin plugin = counter();
  SignalFilter filter(plugin, {0.0}, hexapod_view());
  filter.step(LocomodSensorFrame{});
  SignalFilter fork = filter;
  CHECK(fork.step(LocomodSensorFrame{})[0] == 2.0);
  CHECK(fork.step(LocomodSensorFrame{})[0] == 3.0);
  CHECK(filter.step(LocomodSensorFrame{})[0] == 2.0);
}

TEST_CASE("a filter writes one signal per leg of its robot", "[plugin_filter]") {
  const LocomodPlugin plugin = counter();
  SignalFilter filter(plugin, {0.0}, locomod::test::view_of(locomod::test::quadruped()));
  LocomodSensorFrame frame{};
  frame.roll = 0.5;
  CHECK(filter.step(frame, 1.0) == LegSignals{1, 1, 1, 0.5});
}

TEST_CASE("a plugin without a filter yields zero signals", "[plugin_filter]") {
  LocomodPlugin plugin{};
  plugin.name = "none";
  SignalFilter filter(plugin, {}, hexapod_view());
  CHECK(filter.step(LocomodSensorFrame{}, 1.0) == LegSignals(6, 0.0));
}

TEST_CASE("a filter rejects a parameter count that does not match", "[plugin_filter]") {
  const LocomodPlugin plugin = counter();
  CHECK_THROWS_AS(SignalFilter(plugin, {}, hexapod_view()), std::invalid_argument);
  CHECK_THROWS_AS(SignalFilter(plugin, {1.0}, nullptr), std::invalid_argument);
}
