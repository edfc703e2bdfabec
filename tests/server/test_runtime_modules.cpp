#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "core/home.h"
#include "server/deploy/runtime_modules.h"
#include "sim/robot_model.h"

using namespace locomod;
using namespace locomod::deploy;
using K = RuntimeCommand::Kind;

namespace {

const PluginRegistry& plugins() {
  static const PluginRegistry p = PluginRegistry::load_default();
  return p;
}

/// MORF's primitive controller (base + obstacle, posture, direction) and its modules' state.
struct Modules {
  ControllerSpec spec = read_controller_spec(locomod_home() + "/weights/morf/primitive.json");
  AssembledController assembled = make_controller(spec, plugins(), sim::robot_model("morf").layout);
  std::vector<std::string> notes;
  RuntimeModules modules{spec, plugins(), assembled, [this](const std::string& n) { notes.push_back(n); }};
  ModuleStatus status(const std::string& name) const {
    std::vector<ModuleStatus> all;
    modules.fill(all);
    for (const ModuleStatus& m : all)
      if (m.name == name) return m;
    FAIL("no module " << name);
    return {};
  }
  void apply(K kind, const std::string& module, double value = 0) {
    RuntimeCommand c;
    c.kind = kind;
    c.module = module;
    c.value = value;
    modules.apply(c, assembled.controller);
  }
};

}  // namespace

TEST_CASE("module commands switch the controller and the state the status reports", "[runtime_modules]") {
  Modules m;
  CHECK(m.modules.names() == std::vector<std::string>{"obstacle", "posture", "direction"});
  m.apply(K::Disable, "obstacle");
  CHECK_FALSE(m.status("obstacle").enabled);
  CHECK(m.status("obstacle").off_because == "command");
  m.apply(K::Toggle, "obstacle");
  CHECK(m.status("obstacle").enabled);
  m.apply(K::Remove, "posture");
  CHECK_FALSE(m.status("posture").present);
  CHECK_FALSE(m.assembled.controller.has_module("posture"));
  CHECK_THROWS_WITH(m.apply(K::Enable, "posture"), Catch::Contains("'add posture' puts it back"));
  CHECK_THROWS_WITH(m.apply(K::Remove, "posture"), Catch::Contains("already removed"));
  m.apply(K::Add, "posture");
  CHECK(m.assembled.controller.has_module("posture"));
  CHECK_THROWS_WITH(m.apply(K::Add, "posture"), Catch::Contains("already in"));
  m.apply(K::Activate, "direction", 0.5);
  CHECK(m.status("direction").activation == 0.5);
  CHECK_THROWS_WITH(m.apply(K::Enable, "wall"), Catch::Contains("modules: obstacle, posture, direction"));
  CHECK(m.notes == std::vector<std::string>{"module obstacle disabled", "module obstacle enabled",
                                             "module posture removed", "module posture added back",
                                             "module direction activation 0.500000"});
}

TEST_CASE("a module whose own sensor is silent is disabled, saying which and how to bring it back",
          "[runtime_modules]") {
  Modules m;
  SensorSnapshot s;
  CHECK_FALSE(m.modules.sensors_heard(s));
  s.imu.count = s.range.count = 1;
  s.imu.received_s = s.range.received_s = 1.0;
  CHECK(m.modules.sensors_heard(s));
  const std::map<std::string, std::string> labels = {{"imu", "imu on /imu"}, {"range", "range on /range"}};
  const SensorWatchdog w(0.5);
  m.modules.disable_without_sensors(w, labels, s, 1.1, m.assembled.controller);
  CHECK(m.notes.empty());
  s.imu.received_s = 2.0;  // the range sensor alone falls silent
  m.modules.disable_without_sensors(w, labels, s, 2.1, m.assembled.controller);
  CHECK_FALSE(m.status("obstacle").enabled);
  CHECK(m.status("obstacle").off_because.find("range on /range") != std::string::npos);
  CHECK(m.status("posture").enabled);
  REQUIRE(m.notes.size() == 1);
  CHECK(m.notes[0].find("'enable obstacle' when it is back") != std::string::npos);
}

TEST_CASE("the controller file's activation events are applied when due, in time order", "[runtime_modules]") {
  ControllerSpec spec = read_controller_spec(locomod_home() + "/weights/morf/primitive.json");
  AssembledController assembled = make_controller(spec, plugins(), sim::robot_model("morf").layout);
  // direction off at 0 s, on from 2 s (as an activation interval [2, inf) gives them)
  assembled.events = {{2.0, sim::ModuleEvent::Action::Activate, "direction"},
                      {0.0, sim::ModuleEvent::Action::Deactivate, "direction"}};
  RuntimeModules modules(spec, plugins(), assembled, [](const std::string&) {});
  std::vector<ModuleStatus> st;
  modules.run_schedule(0.0, assembled.controller);
  modules.fill(st);
  CHECK(st[2].activation == 0.0);
  modules.run_schedule(1.0, assembled.controller);
  modules.fill(st);
  CHECK(st[2].activation == 0.0);
  modules.run_schedule(2.0, assembled.controller);
  modules.fill(st);
  CHECK(st[2].activation == 1.0);
}
