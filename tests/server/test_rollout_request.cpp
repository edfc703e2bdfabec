#include <catch2/catch.hpp>

#include "evaluation_test_support.h"
#include "server/execution/rollout_request.h"
#include "sim/recorder.h"

using namespace locomod;

TEST_CASE("a rollout request runs what it names and reports it as rollout --json does", "[rollout_request]") {
  test::TempDir dir("rollout-request");
  test::write_weight_files(dir.path());
  RolloutRequest r;
  r.scene = "obstacle";
  r.controller = dir.path() + "/base.json";
  r.modules = {dir.path() + "/obstacle.json"};
  r.overrides = {{"plate_height", 0.03}};
  r.removals = {{0.5, sim::ModuleEvent::Action::Remove, "obstacle"}};
  r.seconds = 1;
  r.seed = 9;
  sim::Recorder recorder;
  const RequestedRollout done = run_rollout_request(r, *test::plugins(), &recorder);
  const nlohmann::json j = done.to_json();
  CHECK(j["scene"] == "obstacle");
  CHECK(j["seed"] == 9);
  CHECK(j["failure"] == "");
  CHECK(j["rewards"].contains("base"));
  CHECK(j["rewards"].contains("obstacle"));
  CHECK(j["duration_s"].get<double>() == Approx(1.0).margin(0.02));
  CHECK(recorder.to_json()["frames"].size() == static_cast<size_t>(j["steps"].get<int>()));
  // The same request again: the same numbers.
  CHECK(run_rollout_request(r, *test::plugins()).to_json() == j);
}

TEST_CASE("a rollout request names a missing file", "[rollout_request]") {
  RolloutRequest r;
  r.scene = "base";
  r.controller = "no/such/weights.json";
  CHECK_THROWS_WITH(run_rollout_request(r, *test::plugins()), Catch::Contains("no/such/weights.json"));
}
