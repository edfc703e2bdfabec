#include <catch2/catch.hpp>
#include <algorithm>
#include <functional>

#include "evaluation_test_support.h"
#include "server/evaluation/evaluation_plan.h"
#include "sim/start_phases.h"

using namespace locomod;

namespace {

struct PlanFixture {
  test::TempDir dir{"plan"};
  PlanFixture() { test::write_weight_files(dir.path()); }
  EvalPlan parse(const nlohmann::json& j) { return parse_eval_plan(j, "plan.json", dir.path()); }
  /// The error of parsing the twelve-rollout plan with `edit` applied.
  template <typename Edit>
  std::string error(Edit edit) {
    nlohmann::json j = test::twelve_rollout_plan();
    edit(j);
    try {
      parse(j);
    } catch (const std::exception& e) {
      return e.what();
    }
    return "no error";
  }
};

/// The error of the edited plan names plan.json and contains every one of `parts`.
void check_error(PlanFixture& f, const std::function<void(nlohmann::json&)>& edit,
                 const std::vector<std::string>& parts) {
  const std::string error = f.error(edit);
  CHECK_THAT(error, Catch::Contains("plan.json"));
  for (const std::string& part : parts) CHECK_THAT(error, Catch::Contains(part));
}

}  // namespace

TEST_CASE("a plan resolves its paths, seeds and sweep grid") {
  PlanFixture f;
  nlohmann::json j = test::twelve_rollout_plan();
  j["baseline"] = {{"controller", "base.json"}, {"label", "base only"}};
  j["cases"][0]["stop_at_goal"] = true;
  const EvalPlan plan = f.parse(j);
  CHECK(plan.name == "twelve");
  CHECK(plan.controller.path == f.dir.path() + "/base.json");
  CHECK(plan.controller.modules == std::vector<std::string>{f.dir.path() + "/obstacle.json"});
  REQUIRE(plan.controllers().size() == 2);
  CHECK(plan.controllers()[1].label == "base only");
  REQUIRE(plan.cases.size() == 2);
  CHECK(plan.cases[0].seeds == std::vector<uint64_t>{101, 102, 103});
  CHECK(plan.cases[0].points() == std::vector<SweepPoint>{{{"plate_height", 0.04}}, {{"plate_height", 0.06}}});
  CHECK(plan.cases[1].without == std::vector<std::string>{"obstacle"});
  CHECK(plan.cases[0].stop_at_goal);
  CHECK_FALSE(plan.cases[1].stop_at_goal);
}

TEST_CASE("lists in set make a grid and a single value is one point") {
  EvalCase c;
  c.sweep = {{"a", {1, 2}}, {"b", {10, 20, 30}}, {"c", {5}}};
  const std::vector<SweepPoint> p = c.points();
  REQUIRE(p.size() == 6);
  CHECK(p[0] == SweepPoint{{"a", 1}, {"b", 10}, {"c", 5}});
  CHECK(p[1] == SweepPoint{{"a", 1}, {"b", 20}, {"c", 5}});
  CHECK(p[5] == SweepPoint{{"a", 2}, {"b", 30}, {"c", 5}});
  CHECK(EvalCase{}.points() == std::vector<SweepPoint>{SweepPoint{}});
}

TEST_CASE("a bad plan names the file and the field") {
  PlanFixture f;
  using J = nlohmann::json;
  check_error(f, [](J& j) { j["format"] = "locomod.job"; }, {"'format'"});
  check_error(f, [](J& j) { j["colour"] = 1; }, {"'colour'", "unknown"});
  check_error(f, [](J& j) { j["controller"] = "nope.json"; }, {"'controller'", "nope.json"});
  check_error(f, [](J& j) { j["cases"] = J::array(); }, {"'cases'"});
  check_error(f, [](J& j) { j["cases"][1]["seeds"] = {1, -2}; }, {"'cases[1].seeds[1]'"});
  check_error(f, [](J& j) { j["cases"][0]["seeds"] = {1, 1}; }, {"'cases[0].seeds'", "twice"});
  check_error(f, [](J& j) { j["cases"][0]["seeds"] = {{"from", 1}}; }, {"'cases[0].seeds.count'"});
  // 2^64 - 1 and 2^64 (which was 0): a range that wraps.
  check_error(f, [](J& j) { j["cases"][0]["seeds"] = {{"from", 18446744073709551615ULL}, {"count", 2}}; },
              {"'cases[0].seeds.from'", "wrap"});
  check_error(f, [](J& j) { j["cases"][0]["set"]["plate_height"][1] = "high"; }, {"'cases[0].set.plate_height[1]'"});
  check_error(f, [](J& j) { j["cases"][0]["set"] = {{"plate_colour", 1}}; }, {"'cases[0].set'", "plate_colour"});
  check_error(f, [](J& j) { j["cases"][1]["scene"] = "moon"; }, {"'cases[1].scene'", "moon"});
  check_error(f, [](J& j) { j["cases"][0]["seconds"] = 0; }, {"'cases[0].seconds'"});
  check_error(f, [](J& j) { j["cases"][0]["stop_at_goal"] = "yes"; }, {"'cases[0].stop_at_goal'", "true or false"});
  check_error(f, [](J& j) { j["cases"][0]["plot"] = {"speed"}; }, {"'cases[0].plot[0]'"});
  check_error(f, [](J& j) { j["cases"][0]["remove_at"] = {{"obstacle", -1}}; }, {"'cases[0].remove_at.obstacle'"});
  check_error(f, [](J& j) { j["cases"][1]["name"] = "obstacle"; }, {"'cases[1].name'"});
  check_error(f,
              [](J& j) {
                j["learning"] = {{{"label", "base"}, {"runs", {"."}}}};
              },
              {"'learning[0].runs[0]'", "log.csv"});
  check_error(f, [](J& j) { j["baseline"] = {{"controller", "base.json"}, {"label", "controller"}}; }, {"'baseline'"});
}

TEST_CASE("read_eval_plan names the plan after its file") {
  PlanFixture f;
  nlohmann::json j = test::twelve_rollout_plan();
  j.erase("name");
  const EvalPlan plan = read_eval_plan(test::write_json(f.dir.path() + "/sweep-1.json", j));
  CHECK(plan.name == "sweep-1");
  CHECK(plan.path == f.dir.path() + "/sweep-1.json");
}

TEST_CASE("report metrics are the summary metrics and success_rate") {
  CHECK(is_report_metric("success_rate"));
  CHECK(is_report_metric("tilt_abs_mean_deg"));
  CHECK_FALSE(is_report_metric("reached_goal"));
  CHECK_FALSE(is_report_metric("speed"));
}

TEST_CASE("a case may record some of its seeds, and only those") {
  PlanFixture f;
  nlohmann::json j = test::twelve_rollout_plan();
  j["cases"][1]["record"] = {102};
  const EvalPlan plan = f.parse(j);
  CHECK(plan.cases[0].record.empty());
  CHECK(plan.cases[1].record == std::vector<uint64_t>{102});
  CHECK(plan.cases[1].records(102));
  CHECK_FALSE(plan.cases[1].records(101));
  check_error(f, [](nlohmann::json& p) { p["cases"][1]["record"] = {101, 999}; },
              {"cases[1].record[1]", "seed 999 is not one of the case's seeds"});
  check_error(f, [](nlohmann::json& p) { p["cases"][0]["record"] = {101, 101}; }, {"cases[0].record[1]", "twice"});
  check_error(f, [](nlohmann::json& p) { p["cases"][0]["record"] = {-3}; }, {"cases[0].record[0]", "integer >= 0"});
  check_error(f, [](nlohmann::json& p) { p["cases"][0]["record"] = 101; }, {"cases[0].record", "array of seeds"});
}

TEST_CASE("recordings whose file names would collide are refused") {
  PlanFixture f;
  // "posture?" and "posture!" differ only in a character the file name replaces.
  check_error(f,
              [](nlohmann::json& p) {
                p["cases"][1]["record"] = {101};
                p["cases"][1]["name"] = "posture?";
                p["cases"].push_back(p["cases"][1]);
                p["cases"][2]["name"] = "posture!";
              },
              {"cases[2].record", "posture_-plate_height_0.02-controller-101.json", "cases[1].record"});
}

TEST_CASE("point labels list the swept values") {
  CHECK(point_label({}) == "-");
  CHECK(point_label({{"a", 0.05}, {"b", 2}}) == "a=0.05, b=2");
}

TEST_CASE("summary metrics are numbers only") {
  const std::vector<std::string>& m = summary_metrics();
  CHECK(std::count(m.begin(), m.end(), "distance_m") == 1);
  CHECK(std::count(m.begin(), m.end(), "reached_goal") == 0);
  CHECK(std::count(m.begin(), m.end(), "final_position") == 0);
}

TEST_CASE("a plan's names go through its PlanNames: as written, or refused naming the field") {
  PlanFixture f;
  nlohmann::json j = test::twelve_rollout_plan();
  j["controller"] = {{"controller", "base.json"}, {"replace", {"posture.json"}}};
  const EvalPlan written = parse_eval_plan(j, "plan.json", names_as_written());
  CHECK(written.controller.path == "base.json");
  CHECK(written.controller.modules == std::vector<std::string>{"obstacle.json"});
  CHECK(written.controller.replace == std::vector<std::string>{"posture.json"});
  CHECK(f.parse(j).controller.replace == std::vector<std::string>{f.dir.path() + "/posture.json"});

  PlanNames refusing = names_as_written();
  refusing.file = [](const std::string& name) -> std::string {
    if (name == "posture.json") throw std::runtime_error("not this one");
    return name;
  };
  CHECK_THROWS_WITH(parse_eval_plan(j, "plan.json", refusing),
                    Catch::Contains("plan.json: field 'controller.replace': not this one"));
  refusing = names_as_written();
  refusing.scene = [](const std::string& scene) {
    if (scene == "posture") throw std::runtime_error("no posture here");
  };
  CHECK_THROWS_WITH(parse_eval_plan(j, "plan.json", refusing), Catch::Contains("cases[1].scene': no posture here"));
}

TEST_CASE("a plan over the limits is refused by its cost before a scene or a seed list is made") {
  PlanFixture f;
  using J = nlohmann::json;
  // 4 x 56 swept values of parameters no scene has, in a scene that does not exist: building
  // anything first would fail on the scene (or take gigabytes); the cost is what is refused.
  const auto huge = [](J& j) {
    J set = J::object();
    for (const char* p : {"a", "b", "c", "d"}) {
      set[p] = J::array();
      for (int i = 0; i < 56; ++i) set[p].push_back(i);
    }
    j["cases"][0] = {{"scene", "moon"}, {"seeds", {{"from", 0}, {"count", 100000}}}, {"set", set}};
  };
  check_error(f, huge, {"'cases[0]'", "rollouts, at most 100000"});
  // The limits are the caller's: the same plan within raised ones fails on what it names.
  nlohmann::json j = test::twelve_rollout_plan();
  j["cases"][0]["seeds"] = {{"from", 0}, {"count", 3000}};  // 2 x 3000 + 6 rollouts
  CHECK_THROWS_WITH(parse_eval_plan(j, "plan.json", f.dir.path(), EvalLimits{6005, 1e9, 1e9}),
                    Catch::Contains("6006 rollouts in all, at most 6005"));
  CHECK(parse_eval_plan(j, "plan.json", f.dir.path(), EvalLimits{6006, 1e9, 1e9}).cases[0].seeds.size() == 3000);
  check_error(f, [](J& j) { j["cases"][0]["record"] = {101, 102, 103}; j["cases"][0]["seconds"] = 3600; },
              {"'cases[0]'", "bytes of recordings"});
}

TEST_CASE("a case may randomise its rollouts as a training job does, bad bounds named") {
  PlanFixture f;
  nlohmann::json j = test::twelve_rollout_plan();
  j["cases"][1]["randomise"] = {{"start_yaw_deg", 10}, {"friction_scale", {0.8, 1.2}}};
  const EvalPlan plan = f.parse(j);
  CHECK_FALSE(plan.cases[0].randomise.any());
  CHECK(plan.cases[1].randomise.start_yaw_deg == 10);
  CHECK(plan.cases[1].randomise.friction_scale == std::array<double, 2>{0.8, 1.2});
  check_error(f, [](nlohmann::json& p) { p["cases"][0]["randomise"] = {{"friction_scale", {0.8, 9}}}; },
              {"cases[0].randomise.friction_scale", "0.1 <= lo <= hi <= 3"});
}

TEST_CASE("seeds may be one per start phase, and a case then has exact rates unless it draws anything else") {
  PlanFixture f;
  nlohmann::json j = test::twelve_rollout_plan();
  j["cases"][0]["seeds"] = {{"every_start_phase", true}};
  j["cases"][1]["seeds"] = {{"every_start_phase", true}, {"from", 5000}};
  EvalPlan plan = f.parse(j);
  CHECK(plan.cases[0].seeds == sim::every_start_phase_seeds(0));
  CHECK(plan.cases[1].seeds == sim::every_start_phase_seeds(5000));
  CHECK(plan.cases[0].exact);  // a sweep of two plate heights: each point runs every phase
  CHECK(plan.cases[1].exact);

  j["cases"][1]["randomise"] = {{"start_yaw_deg", 5}};
  CHECK_FALSE(f.parse(j).cases[1].exact);  // 300 samples of a randomised case: an interval again
  j["cases"][1]["seeds"] = {{"from", 83001}, {"count", 40}};
  j["cases"][1].erase("randomise");
  CHECK_FALSE(f.parse(j).cases[1].exact);  // 40 seeds draw fewer than 40 of the 300 phases
  CHECK(f.parse(j).cases[0].exact);

  using J = nlohmann::json;
  check_error(f, [](J& p) { p["cases"][0]["seeds"] = {{"every_start_phase", false}}; },
              {"'cases[0].seeds.every_start_phase'", "expected true"});
  check_error(f, [](J& p) { p["cases"][0]["seeds"] = {{"every_start_phase", true}, {"count", 40}}; },
              {"'cases[0].seeds.count'"});
  check_error(f, [](J& p) { p["cases"][0]["seeds"] = {{"every_start_phase", true}, {"from", -1}}; },
              {"'cases[0].seeds.from'"});
  check_error(f, [](J& p) { p["cases"][0]["seeds"] = {{"every_start_phase", true}, {"from", 18446744073709551615ULL}}; },
              {"'cases[0].seeds.from'", "2^64 - 1"});
}
