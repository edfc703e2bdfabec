#include <catch2/catch.hpp>

#include "server/jobs/eval_store.h"
#include "server_test_support.h"

using namespace locomod;

namespace {

StoredEval stored() {
  return {"plan.json", {{"format", "locomod.eval"}}, {{"format", "locomod.eval-work"}},
          nlohmann::json::array({{{"label", "l"}, {"runs", {"job:x"}}, {"curves", {{1.0, 2.0}}}}}), {}};
}

RolloutOutcome outcome(int k, double distance) {
  RolloutOutcome o;
  o.iteration = k / 2;
  o.k = k;
  o.metrics.distance_m = distance;
  o.rewards = {{"base", {{"total", distance}, {"terms", nlohmann::json::object()}}}};
  return o;
}

}  // namespace

TEST_CASE("eval store: an evaluation and its committed rollouts come back as stored", "[eval_store]") {
  test::TempDir dir("eval-store");
  EvalStore store(dir.path() + "/locomod.db");
  store.create("aaaa000000000001", "first", stored(), 4);
  store.create("aaaa000000000002", "second", stored(), 2);
  CHECK(store.unfinished() == std::vector<std::string>{"aaaa000000000001", "aaaa000000000002"});

  store.commit_rollouts("aaaa000000000001", {outcome(0, 0.5), outcome(1, 0.25)});
  // A batch run again after a crash: the first outcome stays, the count is not doubled.
  store.commit_rollouts("aaaa000000000001", {outcome(1, 9.0), outcome(2, 0.125)});
  const auto e = store.get("aaaa000000000001");
  REQUIRE(e);
  CHECK(e->done == 3);
  CHECK(e->total == 4);
  CHECK(e->status == JobStatus::queued);
  const StoredEval back = store.load("aaaa000000000001");
  CHECK(back.origin == "plan.json");
  CHECK(back.learning == stored().learning);
  REQUIRE(back.outcomes.size() == 3);
  CHECK(back.outcomes.at(1).metrics.distance_m == 0.25);
  CHECK(back.outcomes.at(2).rewards == outcome(2, 0.125).rewards);

  store.set_status("aaaa000000000001", JobStatus::done);
  CHECK(store.unfinished() == std::vector<std::string>{"aaaa000000000002"});
  const nlohmann::json j = to_json(*store.get("aaaa000000000001"));
  CHECK(j["state"] == "done");
  CHECK(j["report"]["html"] == "/evals/aaaa000000000001/report.html");
  CHECK_FALSE(to_json(*store.get("aaaa000000000002")).contains("report"));  // not before it is done
  REQUIRE(store.list().size() == 2);
  CHECK(store.list()[0].name == "first");

  CHECK(store.remove("aaaa000000000001"));
  CHECK_FALSE(store.remove("aaaa000000000001"));
  CHECK_FALSE(store.get("aaaa000000000001"));
  CHECK_THROWS(store.commit_rollouts("aaaa000000000001", {outcome(3, 1.0)}));
}

TEST_CASE("eval store: survives reopening beside a job store on the same file", "[eval_store]") {
  test::TempDir dir("eval-store");
  const std::string db = dir.path() + "/locomod.db";
  {
    JobStore jobs(db);
    EvalStore evals(db);
    evals.create("bbbb000000000001", "e", stored(), 1);
    evals.commit_rollouts("bbbb000000000001", {outcome(0, 1.5)});
  }
  EvalStore again(db);
  CHECK(again.get("bbbb000000000001")->done == 1);
  CHECK(again.load("bbbb000000000001").outcomes.at(0).metrics.distance_m == 1.5);
}
