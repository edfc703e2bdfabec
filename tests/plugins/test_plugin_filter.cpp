#include "core/plugin_filter.h"

#include <catch2/catch.hpp>

#include <stdexcept>

#include "tests/plugins/shipped_plugins.h"

using locomod::Behaviour;
using locomod::FilterSource;
using locomod::LegSignals;
using locomod::SignalFilter;
using locomod::test::hexapod_view;

namespace {

// A counter filter: state counts steps from the parameter "start"; the signal is count * activation.
struct Counter {
  double count;
  double garbage_check;
};

int counter_reset(void* state, const LocomodParams* p, const LocomodRobot*, LocomodMessage*) {
  static_cast<Counter*>(state)->count = locomod_param(p, "start");
  return 0;
}

void counter_step(void* state, const LocomodRobot* robot, const LocomodSensorFrame* frame, double activation,
                  double* signal) {
  auto* s = static_cast<Counter*>(state);
  s->count += 1.0;
  for (uint32_t leg = 0; leg < robot->leg_count; ++leg) signal[leg] = s->count * activation + s->garbage_check;
  signal[robot->leg_count - 1] = frame->roll;
}

const locomod::PluginCode kCounterCode = locomod::PluginCode::from_descriptor(
    {LOCOMOD_PLUGIN_ABI_VERSION, sizeof(LocomodPlugin), "counter", sizeof(Counter), counter_reset, counter_step, nullptr});

Behaviour behaviour(FilterSource filter, const locomod::PluginCode* code = nullptr) {
  Behaviour b;
  b.name = "counter";
  b.kind = filter == FilterSource::None ? "base" : "primitive";
  b.filter = filter;
  b.code = code;
  b.params = {{"start", 10.0, "doc"}};
  return b;
}

}  // namespace

TEST_CASE("the filter state is zeroed, reset with the params read by name, and stepped", "[plugin_filter]") {
  const Behaviour b = behaviour(FilterSource::Code, &kCounterCode);
  SignalFilter filter(b, {10.0}, hexapod_view());
  LocomodSensorFrame frame{};
  frame.roll = 0.25;
  CHECK(filter.step(frame, 1.0) == LegSignals{11, 11, 11, 11, 11, 0.25});
  CHECK(filter.step(frame, 0.5) == LegSignals{6, 6, 6, 6, 6, 0.25});
  filter.reset();
  CHECK(filter.step(frame, 1.0)[0] == 11.0);
}

TEST_CASE("a copied filter carries on from the same state independently", "[plugin_filter]") {
  const Behaviour b = behaviour(FilterSource::Code, &kCounterCode);
  SignalFilter filter(b, {0.0}, hexapod_view());
  filter.step(LocomodSensorFrame{});
  SignalFilter fork = filter;
  CHECK(fork.step(LocomodSensorFrame{})[0] == 2.0);
  CHECK(fork.step(LocomodSensorFrame{})[0] == 3.0);
  CHECK(filter.step(LocomodSensorFrame{})[0] == 2.0);
}

TEST_CASE("a filter writes one signal per leg of its robot", "[plugin_filter]") {
  const Behaviour b = behaviour(FilterSource::Code, &kCounterCode);
  SignalFilter filter(b, {0.0}, locomod::test::view_of(locomod::test::quadruped()));
  LocomodSensorFrame frame{};
  frame.roll = 0.5;
  CHECK(filter.step(frame, 1.0) == LegSignals{1, 1, 1, 0.5});
}

TEST_CASE("the host's filters: none yields zeros, activation the command on every leg", "[plugin_filter]") {
  SignalFilter none(behaviour(FilterSource::None), {1.0}, hexapod_view());
  CHECK(none.step(LocomodSensorFrame{}, 1.0) == LegSignals(6, 0.0));
  const Behaviour advanced = behaviour(FilterSource::Activation);
  SignalFilter activation(advanced, {1.0}, hexapod_view());
  CHECK(activation.step(LocomodSensorFrame{}, 1.0) == LegSignals(6, 1.0));
  CHECK(activation.step(LocomodSensorFrame{}, 0.0) == LegSignals(6, 0.0));
}

TEST_CASE("a filter rejects a parameter count that does not match, and code it lacks", "[plugin_filter]") {
  const Behaviour b = behaviour(FilterSource::Code, &kCounterCode);
  CHECK_THROWS_AS(SignalFilter(b, {}, hexapod_view()), std::invalid_argument);
  CHECK_THROWS_AS(SignalFilter(b, {1.0}, nullptr), std::invalid_argument);
  CHECK_THROWS_AS(SignalFilter(behaviour(FilterSource::Code), {1.0}, hexapod_view()), std::invalid_argument);
}

TEST_CASE("undeclared_filter_params names what filter_reset reads beyond the manifest", "[plugin_filter]") {
  Behaviour b = behaviour(FilterSource::Code, &kCounterCode);
  CHECK(undeclared_filter_params(b, *hexapod_view()).empty());
  b.params = {{"begin", 1.0, "doc"}};
  CHECK(undeclared_filter_params(b, *hexapod_view()) == std::vector<std::string>{"start"});
}

TEST_CASE("a filter that refuses a robot fails naming the behaviour, its library, the robot and why",
          "[plugin_filter]") {
  const locomod::PluginRegistry compat = locomod::PluginRegistry::load_from({LOCOMOD_TEST_FIXTURE_DIR "/compat"});
  const Behaviour& picky = compat.get("fixture_six_legs");  // the 4-leg probe robot's refusal is no load error
  CHECK(SignalFilter(picky, {2.0, 1.0}, hexapod_view()).step(LocomodSensorFrame{}, 1.0) == LegSignals(6, 2.0));
  CHECK_THROWS_WITH(SignalFilter(picky, {2.0, 1.0}, locomod::test::view_of(locomod::test::quadruped())),
                    "behaviour 'fixture_six_legs' (" + picky.library_file +
                        ") refuses robot 'quadruped': needs six legs");
}

TEST_CASE("an ABI 4 library's filter is reset and stepped like a current one", "[plugin_filter]") {
  const locomod::PluginRegistry compat = locomod::PluginRegistry::load_from({LOCOMOD_TEST_FIXTURE_DIR "/compat"});
  CHECK(compat.diagnostics().empty());
  const Behaviour& old = compat.get("fixture_abi4");
  REQUIRE(old.code->abi_version() == 4);
  SignalFilter filter(old, {3.0, 1.0}, hexapod_view());
  CHECK(filter.step(LocomodSensorFrame{}, 0.5) == LegSignals(6, 1.5));
}
