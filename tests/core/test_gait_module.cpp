#include <catch2/catch.hpp>

#include <cmath>

#include "core/gait_module.h"

using namespace locomod;

namespace {
WeightSet gait() {
  WeightSet w;
  w.behaviour = "base";
  w.robot = "morf";
  for (int i = 0; i < 3 * kKernels; ++i) w.weights.push_back(std::sin(0.3 * i) + 0.1 * (i / kKernels));
  return w;
}
double mean_of_joint(const std::vector<double>& w, int joint) {
  double s = 0;
  for (int i = 0; i < kKernels; ++i) s += w[joint * kKernels + i];
  return s / kKernels;
}
}  // namespace

TEST_CASE("base plus the damped gait module is the gait scaled around each joint's mean") {
  const WeightSet base = gait();
  const WeightSet module = damped_gait_module(base, 0.7, "wall");
  CHECK(module.behaviour == "wall");
  CHECK(module.robot == "morf");
  for (int joint = 0; joint < 3; ++joint) {
    const double mean = mean_of_joint(base.weights, joint);
    for (int i = 0; i < kKernels; ++i) {
      const size_t k = joint * kKernels + i;
      CHECK(base.weights[k] + module.weights[k] == Approx(mean + 0.3 * (base.weights[k] - mean)));
    }
  }
}

TEST_CASE("damping 1 holds the base's stance, 0 leaves the gait unchanged") {
  const WeightSet base = gait();
  const WeightSet stance = damped_gait_module(base, 1.0, "wall");
  for (size_t k = 0; k < base.weights.size(); ++k) {
    CHECK(base.weights[k] + stance.weights[k] == Approx(mean_of_joint(base.weights, int(k) / kKernels)));
    CHECK(damped_gait_module(base, 0.0, "wall").weights[k] == 0.0);
  }
}

TEST_CASE("an offset moves the pose the gait is held around, joint group by joint group") {
  WeightSet base = gait();
  base.joint_groups = {"BC", "CF", "FT"};
  const WeightSet plain = damped_gait_module(base, 0.7, "wall");
  const WeightSet wide = damped_gait_module(base, 0.7, "wall", {{"CF", 0.02}, {"FT", -0.02}});
  for (size_t k = 0; k < base.weights.size(); ++k) {
    const double shift = k / kKernels == 1 ? 0.02 : k / kKernels == 2 ? -0.02 : 0.0;
    CHECK(wide.weights[k] == plain.weights[k] + shift);
  }
  CHECK_THAT(wide.provenance.job, Catch::Contains("offset CF 0.02"));
  CHECK_THROWS_WITH(damped_gait_module(base, 0.7, "wall", {{"TC", 0.1}}), Catch::Contains("'TC' is not a joint group"));
  base.joint_groups.clear();
  CHECK_THROWS_WITH(damped_gait_module(base, 0.7, "wall", {{"CF", 0.1}}), Catch::Contains("it names none"));
}

TEST_CASE("a damping outside 0 to 1 or a base of partial joints is refused") {
  CHECK_THROWS_WITH(damped_gait_module(gait(), 1.5, "wall"), Catch::Contains("damping"));
  WeightSet partial = gait();
  partial.weights.pop_back();
  CHECK_THROWS_WITH(damped_gait_module(partial, 0.5, "wall"), Catch::Contains("whole joints"));
}

TEST_CASE("a shifted gait is the base's gait moved by the offset, other joints byte for byte") {
  WeightSet base = gait();
  base.joint_groups = {"BC", "CF", "FT"};
  base.weights[3] = -0.0;
  const WeightSet wide = shifted_gait(base, {{"BC", 0.03}, {"FT", -0.02}});
  CHECK(wide.behaviour == "base");
  CHECK(wide.robot == "morf");
  for (size_t k = 0; k < base.weights.size(); ++k) {
    const double shift = k / kKernels == 0 ? 0.03 : k / kKernels == 2 ? -0.02 : 0.0;
    CHECK(wide.weights[k] == base.weights[k] + shift);
    if (k / kKernels == 1) CHECK(std::signbit(wide.weights[k]) == std::signbit(base.weights[k]));
  }
  CHECK_THAT(wide.provenance.job, Catch::Contains("shifted gait") && Catch::Contains("offset BC 0.03"));
  CHECK_THROWS_WITH(shifted_gait(base, {}), Catch::Contains("at least one joint group"));
  CHECK_THROWS_WITH(shifted_gait(base, {{"TC", 0.1}}), Catch::Contains("'TC' is not a joint group"));
  WeightSet partial = base;
  partial.weights.pop_back();
  CHECK_THROWS_WITH(shifted_gait(partial, {{"CF", 0.1}}), Catch::Contains("whole joints"));
  WeightSet module = base;
  module.behaviour = "wall";
  CHECK_THROWS_WITH(shifted_gait(module, {{"CF", 0.1}}), Catch::Contains("expected a base weight set, found one for 'wall'"));
}
