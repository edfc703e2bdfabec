#include <catch2/catch.hpp>

#include <filesystem>

#include "core/home.h"
#include "evaluation_test_support.h"
#include "server/evaluation/evaluation_output.h"
#include "server/evaluation/evaluation_report.h"
#include "server/execution/local_pool.h"
// Last: httplib brings glibc's <resolv.h>, whose macros break the Eigen headers above.
#include "process_support.h"

using namespace locomod;

TEST_CASE("an evaluation's files: report.json as report_json makes it, report.csv, report.html, recordings",
          "[evaluation_output]") {
  test::TempDir dir("output");
  const EvalPlan plan = parse_eval_plan(test::tree_plan(), "plan.json", locomod_home());
  LocalPool pool(test::plugins(), 2);
  const std::vector<EvalRollout> rollouts = run_evaluation(plan, pool);
  std::vector<std::string> warnings;
  const EvalReport report =
      write_evaluation_report(dir.path() + "/out", plan, rollouts, {}, [&](const std::string& w) { warnings.push_back(w); });
  CHECK(report.groups.size() == 6);  // 2 controllers x (2 points + 1)
  CHECK(report.json == report_json(plan, rollouts, report.groups, {}));
  CHECK(test::read_text(dir.path() + "/out/report.json") == report.json.dump(2) + "\n");
  CHECK(std::filesystem::is_regular_file(dir.path() + "/out/report.csv"));
  REQUIRE(report.json["recordings"].size() == 2);  // seed 101 of the fault case, both controllers
  for (const nlohmann::json& r : report.json["recordings"])
    CHECK(std::filesystem::is_regular_file(dir.path() + "/out/" + r["file"].get<std::string>()));
  // The page exists unless the template is missing, which is then told, not thrown.
  CHECK((std::filesystem::is_regular_file(dir.path() + "/out/report.html") || !warnings.empty()));
}
