#include <catch2/catch.hpp>
#include <sstream>

#include "server/evaluation/evaluation_csv.h"

using namespace locomod;

namespace {

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

}  // namespace

TEST_CASE("one CSV row per rollout with a column per swept parameter, empty where not swept") {
  EvalPlan plan;
  plan.controller = {"ctl", "c.json", {}, {}};
  EvalCase swept, flat;
  swept.name = "swept";
  swept.scene = "obstacle";
  swept.sweep = {{"plate_height", {0.04, 0.05}}};
  flat.name = "flat, \"quoted\"";
  flat.scene = "base";
  plan.cases = {swept, flat};
  std::vector<EvalRollout> r(3);
  r[0].point = 1;
  r[0].seed = 5;
  r[0].metrics.distance_m = 0.25;
  r[0].metrics.distance_before_drop_m = 0.3;
  r[0].metrics.reached_goal = 1;
  r[0].metrics.final_position[1] = -0.5;
  r[1].seed = 6;
  r[2].case_index = 1;
  r[2].failure = "physics blew up, twice";
  r[2].metrics.failed = 1;

  const std::vector<std::string> l = lines(report_csv(plan, r));
  REQUIRE(l.size() == 4);
  CHECK(l[0].rfind("controller,case,scene,plate_height,seed,success,failure,", 0) == 0);
  CHECK(l[0].find(",final_x,final_y,final_z,") != std::string::npos);
  CHECK(l[0].find(",failure,distance_before_drop_m,distance_m,") != std::string::npos);
  CHECK(l[1].rfind("ctl,swept,obstacle,0.05,5,1,,0.3,0.25,", 0) == 0);
  CHECK(l[1].find(",0,-0.5,0,") != std::string::npos);  // final_x, final_y, final_z
  CHECK(l[2].rfind("ctl,swept,obstacle,0.04,6,0,,", 0) == 0);
  CHECK(l[3].rfind("ctl,\"flat, \"\"quoted\"\"\",base,,0,0,\"physics blew up, twice\",", 0) == 0);
  const auto columns = [](const std::string& s) { return std::count(s.begin(), s.end(), ','); };
  CHECK(columns(l[1]) == columns(l[0]));
}
