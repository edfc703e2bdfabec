#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <set>

#include "core/home.h"
#include "core/weight_set_io.h"
#include "sim/robot_model.h"
#include "sim/rollout.h"
#include "sim/rollout_randomisation.h"
#include "sim_test_support.h"

using namespace locomod;
using namespace locomod::sim;

namespace {

RolloutRandomisation all_of_it() {
  RolloutRandomisation r;
  r.start_xy_m = 0.05;
  r.start_yaw_deg = 10;
  r.friction_scale = {0.8, 1.2};
  r.mass_scale = {0.9, 1.1};
  r.com_offset_m = 0.01;
  r.servo_gain_scale = {0.8, 1.2};
  r.servo_latency_steps = {0, 2};
  return r;
}

std::vector<RandomisationProblem> problems_of(const nlohmann::json& j) {
  std::vector<RandomisationProblem> p;
  randomisation_from_json(j, "randomise", p);
  return p;
}

RolloutMetrics walk(const RolloutRandomisation& r, uint64_t seed) {
  Controller c(read_weight_set(locomod_home() + "/weights/morf/base.json"), test::morf().layout);
  RolloutOptions o;
  o.seconds = 2.5;
  o.seed = seed;
  o.randomise = r;
  return run_rollout(robot_model("morf"), test::flat_scene(), c, o).metrics;
}

bool same(const RolloutMetrics& a, const RolloutMetrics& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

TEST_CASE("no randomisation draws the identity", "[randomisation]") {
  CHECK_FALSE(RolloutRandomisation{}.any());
  const RolloutVariation v = draw_variation({}, 12345);
  CHECK(v.start_dx == 0);
  CHECK(v.start_dyaw_rad == 0);
  CHECK(v.friction_scale == 1);
  CHECK(v.robot.body_mass_scale == 1);
  CHECK(v.robot.com_offset == std::array<double, 3>{0, 0, 0});
  CHECK(v.robot.servo_gain_scale == 1);
  CHECK(v.robot.servo_latency_steps == 0);
  CHECK(to_json(RolloutRandomisation{}) == nlohmann::json::object());
}

TEST_CASE("draws stay within their bounds, depend only on the seed and cover the range", "[randomisation]") {
  const RolloutRandomisation r = all_of_it();
  double min_f = 9, max_f = 0;
  std::set<int> latencies;
  for (uint64_t seed = 0; seed < 400; ++seed) {
    const RolloutVariation v = draw_variation(r, seed);
    CHECK(std::abs(v.start_dx) <= 0.05);
    CHECK(std::abs(v.start_dy) <= 0.05);
    CHECK(std::abs(v.start_dyaw_rad) <= 10 * M_PI / 180);
    CHECK(v.robot.body_mass_scale >= 0.9);
    CHECK(v.robot.body_mass_scale <= 1.1);
    for (double c : v.robot.com_offset) CHECK(std::abs(c) <= 0.01);
    CHECK(v.robot.servo_gain_scale >= 0.8);
    CHECK(v.robot.servo_gain_scale <= 1.2);
    min_f = std::min(min_f, v.friction_scale);
    max_f = std::max(max_f, v.friction_scale);
    latencies.insert(v.robot.servo_latency_steps);
  }
  CHECK(min_f >= 0.8);
  CHECK(min_f < 0.81);
  CHECK(max_f <= 1.2);
  CHECK(max_f > 1.19);
  CHECK(latencies == std::set<int>{0, 1, 2});
  CHECK(draw_variation(r, 7).start_dx == draw_variation(r, 7).start_dx);
  CHECK(draw_variation(r, 7).start_dx != draw_variation(r, 8).start_dx);
  // Each quantity has a stream of its own: widening one bound leaves the others' draws.
  RolloutRandomisation wider = r;
  wider.friction_scale = {0.5, 1.5};
  CHECK(draw_variation(wider, 7).start_dx == draw_variation(r, 7).start_dx);
  CHECK(draw_variation(wider, 7).robot.servo_gain_scale == draw_variation(r, 7).robot.servo_gain_scale);
}

TEST_CASE("the varied scene moves the start and scales every surface's friction", "[randomisation]") {
  Scene s = test::flat_scene();
  s.boxes.push_back({});
  s.boxes.back().friction = 0.5;
  s.cylinders.push_back({});
  s.cylinders.back().friction = 0.4;
  RolloutVariation v;
  v.start_dx = 0.02;
  v.start_dyaw_rad = 0.1;
  v.friction_scale = 0.5;
  const Scene out = varied_scene(s, v);
  CHECK(out.start_position[0] == s.start_position[0] + 0.02);
  CHECK(out.start_yaw == s.start_yaw + 0.1);
  CHECK(out.ground_friction == s.ground_friction * 0.5);
  CHECK(out.boxes[0].friction == 0.25);
  CHECK(out.cylinders[0].friction == 0.2);
}

TEST_CASE("a randomisation reads back from its JSON, bad fields named with their bounds", "[randomisation]") {
  std::vector<RandomisationProblem> p;
  CHECK(randomisation_from_json(to_json(all_of_it()), "randomise", p) == all_of_it());
  CHECK(p.empty());

  p = problems_of({{"start_yaw_deg", 200}, {"com_offset_m", "a lot"}, {"servo_gain_scale", {0.1, 1}},
                   {"servo_latency_steps", {2, 1}}, {"payload", 1}});
  REQUIRE(p.size() == 5);
  std::map<std::string, std::string> by_field(p.begin(), p.end());
  CHECK(by_field.at("randomise.start_yaw_deg") == "expected a number in [0, 180]");
  CHECK(by_field.at("randomise.com_offset_m") == "expected a number in [0, 0.05]");
  CHECK(by_field.at("randomise.servo_gain_scale") == "expected [lo, hi] with 0.25 <= lo <= hi <= 4");
  CHECK(by_field.at("randomise.servo_latency_steps") == "expected [lo, hi], integers with 0 <= lo <= hi <= 10");
  CHECK_THAT(by_field.at("randomise.payload"), Catch::Contains("unknown key"));
  CHECK(problems_of(nlohmann::json::array()).size() == 1);
}

TEST_CASE("a randomised rollout repeats bit for bit from its seed and differs from the plain one", "[randomisation]") {
  const RolloutMetrics plain = walk({}, 5), a = walk(all_of_it(), 5);
  CHECK(same(a, walk(all_of_it(), 5)));
  CHECK_FALSE(same(a, plain));
  CHECK_FALSE(same(a, walk(all_of_it(), 6)));
  // Bounds that draw nothing are no randomisation at all.
  RolloutRandomisation neutral;
  neutral.friction_scale = {1, 1};
  CHECK(same(walk(neutral, 5), plain));
}

TEST_CASE("slower servos change the walk: latency and gains reach the physics", "[randomisation]") {
  const RolloutMetrics plain = walk({}, 5);
  RolloutRandomisation late;
  late.servo_latency_steps = {3, 3};
  RolloutRandomisation weak;
  weak.servo_gain_scale = {0.3, 0.3};
  RolloutRandomisation heavy;
  heavy.mass_scale = {2, 2};
  CHECK_FALSE(same(walk(late, 5), plain));
  CHECK_FALSE(same(walk(weak, 5), plain));
  CHECK_FALSE(same(walk(heavy, 5), plain));
}

namespace {

const Behaviour kHigh = [] {
  Behaviour b;
  b.name = "high";
  b.kind = "advanced";
  b.filter = FilterSource::Activation;
  return b;
}();

RolloutMetrics walk_with_high(const RolloutRandomisation& r, const std::vector<ModuleEvent>& events) {
  Controller c(read_weight_set(locomod_home() + "/weights/morf/base.json"), test::morf().layout);
  c.add_module("high", &kHigh, test::flat_set(test::morf(), "high", 0.1));
  RolloutOptions o;
  o.seconds = 2.5;
  o.seed = 5;
  o.randomise = r;
  o.events = events;
  return run_rollout(robot_model("morf"), test::flat_scene(), c, o).metrics;
}

}  // namespace

TEST_CASE("modules_off runs each named module's rollouts without it, with its probability", "[randomisation]") {
  RolloutRandomisation r = all_of_it();
  r.modules_off = {{"high", 0.5}, {"low", 1.0}, {"wall", 0.0}};
  int high_off = 0;
  for (uint64_t seed = 0; seed < 400; ++seed) {
    const RolloutVariation v = draw_variation(r, seed);
    const bool high = std::count(v.modules_off.begin(), v.modules_off.end(), "high") > 0;
    high_off += high;
    CHECK(v.modules_off.size() == 1u + high);
    CHECK(v.modules_off.back() == "low");
    // Modules draw from streams of their own: the robot's and world's draws stay as they were.
    CHECK(v.start_dx == draw_variation(all_of_it(), seed).start_dx);
  }
  CHECK(high_off > 160);
  CHECK(high_off < 240);

  std::vector<RandomisationProblem> p;
  CHECK(randomisation_from_json(to_json(r), "randomise", p) == r);
  CHECK(p.empty());
  p = problems_of({{"modules_off", {{"posture", 1.5}}}});
  REQUIRE(p.size() == 1);
  CHECK(p[0] == RandomisationProblem{"randomise.modules_off.posture", "expected a probability in [0, 1]"});
  CHECK(problems_of({{"modules_off", {"posture"}}}).size() == 1);
}

TEST_CASE("a module drawn off runs as if disabled at the start, and probability 0 leaves the rollout as it was",
          "[randomisation]") {
  RolloutRandomisation off, kept;
  off.modules_off = {{"high", 1.0}};
  kept.modules_off = {{"high", 0.0}};
  const RolloutMetrics disabled = walk_with_high({}, {{0.0, ModuleEvent::Action::Disable, "high"}});
  CHECK(same(walk_with_high(off, {}), disabled));
  CHECK(same(walk_with_high(kept, {}), walk_with_high({}, {})));
  CHECK_FALSE(same(disabled, walk_with_high({}, {})));
}
