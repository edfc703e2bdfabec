#include "core/plugin_code.h"

#include <catch2/catch.hpp>

#include <cstddef>
#include <string>

using locomod::PluginCode;

namespace {

struct State {
  int resets;
};

int accept(void* state, const LocomodParams*, const LocomodRobot*, LocomodMessage*) {
  ++static_cast<State*>(state)->resets;
  return 0;
}
int refuse(void*, const LocomodParams*, const LocomodRobot* robot, LocomodMessage* why) {
  return robot->leg_count == 6 ? 0 : locomod_refuse(why, "needs six legs");
}
int refuse_silently(void*, const LocomodParams*, const LocomodRobot*, LocomodMessage*) { return 7; }
void abi4_reset(void* state, const LocomodParams*, const LocomodRobot*) { ++static_cast<State*>(state)->resets; }
double term(const char*, const LocomodRolloutMetrics*, const LocomodParams*, const LocomodRobot*) { return 1.0; }

LocomodPlugin descriptor(decltype(LocomodPlugin::filter_reset) reset) {
  LocomodPlugin p{};
  p.abi_version = LOCOMOD_PLUGIN_ABI_VERSION;
  p.struct_size = sizeof(LocomodPlugin);
  p.name = "code";
  p.filter_reset = reset;
  p.reward_term = term;
  return p;
}

}  // namespace

TEST_CASE("a descriptor's fields past its struct_size read as NULL", "[plugin_code]") {
  LocomodPlugin short_one = descriptor(accept);
  short_one.struct_size = offsetof(LocomodPlugin, reward_term);
  CHECK(PluginCode::from_descriptor(short_one).abi().reward_term == nullptr);
  CHECK(PluginCode::from_descriptor(short_one).abi().filter_reset == accept);
  CHECK(PluginCode::from_descriptor(descriptor(accept)).abi().reward_term == term);
}

TEST_CASE("reset returns nothing for an accepted robot and the reason for a refused one", "[plugin_code]") {
  LocomodLeg legs[6] = {};
  LocomodRobot six{6, legs, 0, 0, 0, 0};
  LocomodRobot four{4, legs, 0, 0, 0, 0};
  State state{0};
  CHECK(PluginCode::from_descriptor(descriptor(accept)).reset(&state, nullptr, &four).empty());
  CHECK(state.resets == 1);
  const PluginCode picky = PluginCode::from_descriptor(descriptor(refuse));
  CHECK(picky.reset(&state, nullptr, &six).empty());
  CHECK(picky.reset(&state, nullptr, &four) == "needs six legs");
  CHECK(PluginCode::from_descriptor(descriptor(refuse_silently)).reset(&state, nullptr, &four) ==
        "refused without a reason");
  CHECK(PluginCode::from_descriptor(descriptor(nullptr)).reset(&state, nullptr, &four).empty());
}

TEST_CASE("an ABI 4 reset is called through its own type and never refuses", "[plugin_code]") {
  const PluginCode code = PluginCode::from_abi4("old", sizeof(State), abi4_reset, nullptr, term);
  CHECK(code.abi_version() == 4);
  CHECK(code.has_filter_reset());
  LocomodRobot none{};
  State state{0};
  CHECK(code.reset(&state, nullptr, &none).empty());
  CHECK(state.resets == 1);
  CHECK(code.abi().reward_term == term);
}

TEST_CASE("locomod_refuse cuts a long reason to the buffer and terminates it", "[plugin_code]") {
  char text[5] = {'x', 'x', 'x', 'x', 'x'};
  LocomodMessage message{text, sizeof text};
  CHECK(locomod_refuse(&message, "needs six legs") == 1);
  CHECK(std::string(text) == "need");
}
