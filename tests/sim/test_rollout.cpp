#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <thread>

#include "core/home.h"
#include "core/weight_set_io.h"
#include "sim/recorder.h"
#include "sim/robot_model.h"
#include "sim/rollout.h"
#include "sim_test_support.h"

using namespace locomod;
using namespace locomod::sim;

TEST_CASE("the published base weights walk MORF forward, upright and straight", "[rollout]") {
  if (!test::have_reference()) {
    WARN("skipped: " << test::reference_dir() << " is absent");
    return;
  }
  Controller c(test::published_base(), test::morf().layout);
  RolloutOptions o;
  o.seed = 1;
  const RolloutResult r = run_rollout(robot_model("morf"), test::flat_scene(), c, o);
  INFO("distance " << r.metrics.distance_m << " heading " << r.metrics.heading_change_deg << " tilt "
                   << r.metrics.tilt_abs_mean_deg << " height " << r.metrics.height_mean_m);
  REQUIRE(r.failure.empty());
  CHECK(r.metrics.distance_m >= 0.3);
  CHECK(std::abs(r.metrics.heading_change_deg) < 10);
  CHECK(r.metrics.tilt_abs_mean_deg < 10);
  CHECK(r.metrics.fell == 0);
  CHECK(r.metrics.height_mean_m > 0.06);
}

TEST_CASE("a constant stance stands still", "[rollout]") {
  if (!test::have_reference()) {
    WARN("skipped: " << test::reference_dir() << " is absent");
    return;
  }
  Controller c(test::constant_stance(test::published_base()), test::morf().layout);
  RolloutOptions o;
  o.seconds = 11.3;  // 10 s after settling
  const RolloutResult r = run_rollout(robot_model("morf"), test::flat_scene(), c, o);
  REQUIRE(r.failure.empty());
  INFO("height std " << r.metrics.height_std_m << " distance " << r.metrics.distance_m << " lateral "
                     << r.metrics.lateral_m << " mean height " << r.metrics.height_mean_m);
  CHECK(r.metrics.height_std_m * 2 < 0.005);
  CHECK(std::hypot(r.metrics.distance_m, r.metrics.lateral_m) < 0.01);
  CHECK(r.metrics.height_mean_m > 0.06);
}

namespace {

RolloutMetrics walk(uint64_t seed) {
  WeightSet w = test::flat_set(test::morf());
  for (int i = 0; i < kKernels; ++i) {
    const double phase = 2 * M_PI * i / kKernels;
    w.weights[i] = 0.35 * std::cos(phase);
    w.weights[kKernels + i] = 1.9 + 0.25 * std::sin(phase);
    w.weights[2 * kKernels + i] = -0.5;
  }
  Controller c(w, test::morf().layout);
  RolloutOptions o;
  o.seconds = 3;
  o.seed = seed;
  return run_rollout(robot_model("morf"), test::flat_scene(), c, o).metrics;
}

bool same(const RolloutMetrics& a, const RolloutMetrics& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

TEST_CASE("rollouts are deterministic: same seed twice and on two threads at once", "[rollout]") {
  const RolloutMetrics first = walk(7);
  CHECK(same(first, walk(7)));
  CHECK_FALSE(same(first, walk(8)));  // the seed does matter (start phase)
  RolloutMetrics a{}, b{};
  std::thread ta([&] { a = walk(7); });
  std::thread tb([&] { b = walk(7); });
  ta.join();
  tb.join();
  CHECK(same(first, a));
  CHECK(same(first, b));
}

TEST_CASE("an event naming a missing module is refused", "[rollout]") {
  Controller c = test::idle_controller();
  RolloutOptions o;
  o.events.push_back({1.0, ModuleEvent::Action::Remove, "obstacle"});
  CHECK_THROWS_WITH(run_rollout(robot_model("morf"), test::flat_scene(), c, o), Catch::Contains("obstacle"));
}

TEST_CASE("module events take effect during the rollout", "[rollout]") {
  const WeightSet module = test::flat_set(test::morf(), "module", 0.05);
  Controller c = test::idle_controller();
  c.add_module("posture", nullptr, module);
  c.add_module("obstacle", nullptr, module);
  RolloutOptions o;
  o.seconds = 1.0;
  o.events.push_back({0.5, ModuleEvent::Action::Remove, "obstacle"});
  o.events.push_back({0.2, ModuleEvent::Action::Disable, "posture"});
  run_rollout(robot_model("morf"), test::flat_scene(), c, o);
  CHECK_FALSE(c.has_module("obstacle"));
  REQUIRE(c.has_module("posture"));
  c.set_signals("posture", {1, 1, 1, 1, 1, 1});
  c.step(SensorFrame{});
  CHECK(c.contributions().back().value[1] == 0);  // still disabled
}

TEST_CASE("a physics blow-up ends the rollout as failed, with a message", "[rollout]") {
  // Absurd servo gains and torque make the joints explode within a few steps.
  RobotModel wild = robot_model("morf");
  wild.config.servo.max_torque = 1e9;
  wild.config.servo.kp = 1e9;
  wild.config.servo.kd = 1e6;
  Controller c = test::idle_controller();
  RolloutOptions o;
  o.seconds = 2;
  const RolloutResult r = run_rollout(wild, test::flat_scene(), c, o);
  CHECK(r.metrics.failed == 1);
  CHECK_THAT(r.failure, Catch::Contains("physics blew up"));
  CHECK(r.metrics.steps < 120);
}

TEST_CASE("falling off a scene without a ground plane ends the rollout as failed, saying where", "[rollout]") {
  Scene ledge;
  ledge.name = "ledge";
  ledge.ground = false;
  ledge.boxes.push_back({"far_block", {1, 1, 0.2}, {5, 0, -0.1}, {0, 0, 0}, 1.0, false});
  Controller c = test::idle_controller();
  RolloutOptions o;
  o.seconds = 6;
  const RolloutResult r = run_rollout(robot_model("morf"), ledge, c, o);
  CHECK(r.metrics.failed == 1);
  CHECK_THAT(r.failure, Catch::StartsWith("fell off the scene at x 0.00, y 0.00"));
  // Released after the hold, the body falls the 1.2 m below the block's bottom in about 0.5 s.
  CHECK(r.metrics.duration_s < o.hold_s + 1.0);
}

TEST_CASE("centre-of-mass noise is drawn from the seed", "[rollout]") {
  Scene noisy = test::flat_scene();
  noisy.com_noise_std = 0.01;
  auto run = [](const Scene& s, uint64_t seed) {
    Controller c = test::idle_controller();
    RolloutOptions o;
    o.seconds = 2;
    o.seed = seed;
    return run_rollout(robot_model("morf"), s, c, o).metrics;
  };
  CHECK(same(run(noisy, 3), run(noisy, 3)));
  CHECK_FALSE(same(run(noisy, 3), run(test::flat_scene(), 3)));
}

TEST_CASE("stop_at_goal ends the rollout when the body enters the goal region", "[rollout]") {
  Scene s = test::flat_scene();
  s.goal.defined = true;
  s.goal.min = {0.2, -1, 0};
  s.goal.max = {5, 1, 1};
  const WeightSet base = read_weight_set(locomod_home() + "/weights/morf/base.json");
  auto run = [&](bool stop) {
    Controller c(base, test::morf().layout);
    RolloutOptions o;
    o.seed = 3;
    o.stop_at_goal = stop;
    return run_rollout(robot_model("morf"), s, c, o).metrics;
  };
  const RolloutMetrics full = run(false), stopped = run(true);
  REQUIRE(full.reached_goal == 1);
  CHECK(full.duration_s == Approx(6.0));
  CHECK(stopped.reached_goal == 1);
  CHECK(stopped.fell == 0);
  CHECK(stopped.duration_s < 5.0);  // 0.2 m in: the walk covers 0.69 m in 6 s
  CHECK(stopped.distance_m == Approx(0.2).margin(0.02));
  CHECK(stopped.steps == static_cast<int>(std::lround(stopped.duration_s * 60)));
}

TEST_CASE("a robot holding its legs above its body starts on its lowest shape, not inside the ground", "[rollout]") {
  WeightSet legs_up = test::flat_set(test::morf());
  for (int i = 0; i < kKernels; ++i) {  // the stance of walk() above: the feet end up above the body
    legs_up.weights[kKernels + i] = 1.9;
    legs_up.weights[2 * kKernels + i] = -0.5;
  }
  Controller c(legs_up, test::morf().layout);
  Recorder recorder;
  RolloutOptions o;
  o.seconds = 0.1;
  o.recorder = &recorder;
  run_rollout(robot_model("morf"), test::flat_scene(), c, o);
  const nlohmann::json poses = recorder.to_json()["frames"][0]["poses"];  // per link: x y z, qw qx qy qz
  const RobotModel& morf = robot_model("morf");
  double lowest = 1e9, lowest_foot = 1e9;
  for (size_t link = 0; link < morf.urdf.links.size(); ++link) {
    const auto& q = poses[link];
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translate(Eigen::Vector3d(q[0], q[1], q[2]));
    pose.rotate(Eigen::Quaterniond(q[3], q[4], q[5], q[6]));
    const auto& shapes = morf.urdf.links[link].shapes;
    for (size_t k = 0; k < shapes.size(); ++k) {
      const double z = lowest_point(shapes[k], pose * shapes[k].origin).z();
      lowest = std::min(lowest, z);
      for (int leg = 0; leg < morf.leg_count(); ++leg)
        if (int(link) == morf.foot_link[leg] && int(k) == morf.foot_shape[leg]) lowest_foot = std::min(lowest_foot, z);
    }
  }
  CHECK(lowest_foot > 0.1);                     // the stance this test is about: the feet are up
  CHECK(lowest == Approx(0.002).margin(0.001));  // the drop clearance (recorded poses have 5 decimals)
}

TEST_CASE("a seed's start draws: the warm-up in 301..600, then the centre-of-mass noise", "[rollout]") {
  const StartDraws a = start_draws(7, 0.01), b = start_draws(7, 0.01), other = start_draws(8, 0.01);
  CHECK(a.warmup_steps == b.warmup_steps);
  CHECK(a.com_offset == b.com_offset);
  CHECK(a.warmup_steps >= 301);
  CHECK(a.warmup_steps <= 600);
  CHECK(a.com_offset.norm() > 0);
  CHECK((a.com_offset != other.com_offset));
  // Without noise the warm-up is the same draw: a session without noise starts as the rollout.
  const StartDraws quiet = start_draws(7, 0);
  CHECK(quiet.warmup_steps == a.warmup_steps);
  CHECK(quiet.com_offset.isZero());
}
