#include <catch2/catch.hpp>

#include <filesystem>

#include "evaluation_test_support.h"
#include "server/evaluation/plan_evaluation.h"
#include "server/execution/local_pool.h"

using namespace locomod;

TEST_CASE("a plan file is read as found and as written, then run and reported", "[plan_evaluation]") {
  test::TempDir dir("plan-evaluation");
  test::write_weight_files(dir.path());
  const std::string path = test::write_json(dir.path() + "/plan.json", test::twelve_rollout_plan());
  const PlanFile file = read_plan_file(path, "", {});
  CHECK(file.written.controllers()[0].path == "base.json");  // as the file writes it
  CHECK(file.plan.controllers()[0].path == dir.path() + "/base.json");  // as found, beside the plan
  CHECK(read_plan_file(path, "quad", {}).written.robot == "quad");

  LocalPool pool(test::plugins(), 2);
  size_t told = 0;
  const EvalReport report = evaluate_plan(
      file, dir.path() + "/out", pool, [&](size_t, size_t, const EvalRollout&) { ++told; }, [](const std::string&) {},
      1e9);
  CHECK(told == 12);
  CHECK(report.json["controllers"][0]["path"] == "base.json");  // the report names files as written
  CHECK(report.json["rollouts"].size() == 12);
  CHECK(std::filesystem::exists(dir.path() + "/out/report.json"));
  CHECK(std::filesystem::exists(dir.path() + "/out/report.csv"));
}
