#include <catch2/catch.hpp>

#include <vector>

#include "deploy_test_support.h"
#include "server/deploy/control_loop.h"

using namespace locomod;
using namespace locomod::deploy;

namespace {

/// Prepares for `preparing_steps`, then runs until `stop_after` paced steps; each step may
/// advance the link's clock by `work_s` (its compute, as the link's clock sees it).
struct CountingSystem : SteppedSystem {
  test::FakeRobotLink& link;
  int preparing_steps, stop_after;
  double work_s = 0;
  int steps = 0, stop_requests = 0;
  std::vector<double> stepped_at;
  CountingSystem(test::FakeRobotLink& l, int prep, int stop) : link(l), preparing_steps(prep), stop_after(stop) {}
  void step(double now_s) override {
    ++steps;
    stepped_at.push_back(now_s);
    link.now += work_s;
  }
  bool preparing() const override { return steps < preparing_steps; }
  bool stopped() const override { return steps >= preparing_steps + stop_after; }
  void request_stop() override { ++stop_requests; }
};

}  // namespace

TEST_CASE("a control loop hands over, then steps at its period on the link's clock", "[control_loop]") {
  test::FakeRobotLink link;
  CountingSystem system(link, 3, 10);
  LoopTiming timing;
  ControlLoop loop(link, 0.1, timing);
  int ticks = 0;
  CHECK(loop.run(system, [] { return true; }, [&] { ++ticks; }));
  CHECK(system.steps == 13);
  REQUIRE(system.stepped_at.size() == 13);
  for (int k = 3; k < 13; ++k) CHECK(system.stepped_at[k] == Approx((k - 2) * 0.1));
  CHECK(timing.lateness.count() == 10);
  CHECK(timing.misses == 0);
  CHECK(system.stop_requests == 0);
}

TEST_CASE("periods slept through in a stall are misses, skipped rather than raced through", "[control_loop]") {
  test::FakeRobotLink link;
  CountingSystem system(link, 0, 4);
  system.work_s = 0.625;  // each step stalls the link's clock 2.5 periods
  LoopTiming timing;
  ControlLoop loop(link, 0.25, timing);
  CHECK(loop.run(system, [] { return true; }, [] {}));
  CHECK(system.steps == 4);
  CHECK(timing.misses == 1 + 2 + 1 + 2);  // the whole periods behind after each step
  for (size_t k = 1; k < system.stepped_at.size(); ++k)
    CHECK(system.stepped_at[k] - system.stepped_at[k - 1] == Approx(0.625));  // no catch-up steps
}

TEST_CASE("a control loop asks the system to stop once when keep_going turns false", "[control_loop]") {
  test::FakeRobotLink link;
  CountingSystem system(link, 2, 6);
  LoopTiming timing;
  ControlLoop loop(link, 0.1, timing);
  loop.run(system, [&] { return system.steps < 3; }, [] {});
  CHECK(system.stop_requests == 1);
}
