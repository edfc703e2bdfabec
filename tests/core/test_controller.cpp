#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <random>

#include "core/controller.h"
#include "layout_support.h"

using namespace locomod;

// Counts every allocation of this test program, to show that Controller::step makes none.
static std::atomic<long> g_allocations{0};
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
// Out of line, so that GCC does not pair an inlined new with free() (-Wmismatched-new-delete).
[[gnu::noinline]] static void release(void* p) noexcept { std::free(p); }
void operator delete(void* p) noexcept { release(p); }
void operator delete(void* p, std::size_t) noexcept { release(p); }

namespace {
const RobotLayout kHexapod = test::hexapod();
constexpr int kLegs = 6, kJointGroups = 3, kJoints = 18;

WeightSet random_weights(std::mt19937_64& rng, const std::string& behaviour, const RobotLayout& l = kHexapod) {
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  WeightSet w = test::weights_for(l, behaviour);
  for (double& x : w.weights) x = u(rng);
  return w;
}

LegSignals random_signals(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  LegSignals s(kLegs);
  for (double& x : s) x = u(rng);
  return s;
}

double sum_of(const std::vector<Controller::Contribution>& cs, int j) {
  double s = 0;
  for (const auto& c : cs) s += c.value[j];
  return s;
}

const Controller::Contribution& contribution(const Controller& c, const std::string& name) {
  for (const auto& x : c.contributions())
    if (x.name == name) return x;
  FAIL("no contribution named " << name);
  throw;
}

// A test plugin: signal = activation * frame.roll on every leg; counts steps in its state.
struct CounterState {
  int steps;
  double gain;
};
int counter_reset(void* state, const LocomodParams* params, const LocomodRobot*, LocomodMessage*) {
  auto* s = static_cast<CounterState*>(state);
  s->steps = 0;
  s->gain = locomod_param(params, "gain");
  return 0;
}
void counter_step(void* state, const LocomodRobot* robot, const LocomodSensorFrame* frame, double activation,
                  double* signal) {
  auto* s = static_cast<CounterState*>(state);
  ++s->steps;
  for (uint32_t l = 0; l < robot->leg_count; ++l) signal[l] = s->gain * activation * frame->roll + 0.001 * s->steps;
}
const PluginCode kCounterCode = PluginCode::from_descriptor({LOCOMOD_PLUGIN_ABI_VERSION, sizeof(LocomodPlugin), "counter",
                                                             sizeof(CounterState), counter_reset, counter_step, nullptr});

Behaviour test_plugin(const char* name, const char* kind, std::vector<std::string> inhibits) {
  Behaviour b;
  b.name = name;
  b.kind = kind;
  b.inhibits = std::move(inhibits);
  b.params = {{"gain", 2.0, "signal per radian of roll"}};
  b.filter = FilterSource::Code;
  b.code = &kCounterCode;
  return b;
}

// Angle of a CPG output; the oscillator turns clockwise, so time runs with decreasing angle.
double angle(const CpgOutput& o) { return std::atan2(o[1], o[0]); }
}  // namespace

TEST_CASE("RBF centres lie on the orbit, uniformly spaced in phase", "[controller]") {
  Controller c(test::weights_for(kHexapod, "base"), kHexapod);
  const auto& mu = c.centres();
  const double period = measure_cycle(CpgConfig{}).period;
  // A long record of the limit cycle: (unwrapped clockwise angle, radius, step).
  const So2Oscillator osc(CpgConfig{});
  CpgOutput o = kCpgInitial;
  for (int t = 0; t < 3000; ++t) o = osc.next(o);
  std::vector<CpgOutput> orbit;
  for (int t = 0; t < 2 * static_cast<int>(period) + 4; ++t) orbit.push_back(o = osc.next(o));

  // Where centre h sits on the recorded orbit: fractional step by angle interpolation.
  auto time_of = [&](const CpgOutput& m, double* radius_error) {
    for (size_t t = 0; t + 1 < orbit.size(); ++t) {
      const double a0 = angle(orbit[t]), step = std::remainder(angle(orbit[t + 1]) - a0, 2 * M_PI);
      const double f = std::remainder(angle(m) - a0, 2 * M_PI) / step;
      if (f >= 0 && f < 1) {
        const double r = (1 - f) * std::hypot(orbit[t][0], orbit[t][1]) + f * std::hypot(orbit[t + 1][0], orbit[t + 1][1]);
        *radius_error = std::abs(std::hypot(m[0], m[1]) - r);
        return t + f;
      }
    }
    FAIL("centre not found on the orbit");
    return 0.0;
  };
  double previous = 0;
  for (int h = 0; h < kKernels; ++h) {
    double radius_error = 1;
    double t = time_of(mu[h], &radius_error);
    INFO("centre " << h);
    CHECK(radius_error < 1e-4);
    if (h > 0) {
      while (t < previous) t += period;
      CHECK(std::abs((t - previous) - period / kKernels) <= 1.0);
    }
    previous = t;
  }
}

TEST_CASE("the kernel sum along the orbit never drops to zero", "[controller]") {
  Controller c(test::weights_for(kHexapod, "base"), kHexapod);
  c.reset(500);
  double lowest = 1e9, highest = 0;
  for (int t = 0; t < 2 * c.period_steps(); ++t) {
    c.step(SensorFrame{});
    double sum = 0;
    for (double p : c.kernels()) sum += p;
    lowest = std::min(lowest, sum);
    highest = std::max(highest, sum);
  }
  INFO("kernel sum in [" << lowest << ", " << highest << "]");
  CHECK(lowest > 1.0);
}

TEST_CASE("legs 1, 3, 5 lag legs 0, 2, 4 by half a period in every joint group", "[controller]") {
  std::mt19937_64 rng(7);
  Controller c(random_weights(rng, "base"), kHexapod);
  const double period = measure_cycle(CpgConfig{}).period;
  CHECK(c.period_steps() == static_cast<int>(std::lround(period)));
  c.reset(400);
  std::vector<JointTargets> run;
  for (int t = 0; t < 3 * c.period_steps(); ++t) run.push_back(c.step(SensorFrame{}));
  const int start = c.period_steps();
  for (int leg = 1; leg < kLegs; leg += 2)
    for (int g = 0; g < kJointGroups; ++g) {
      const int odd = leg * kJointGroups + g, even = (leg - 1) * kJointGroups + g;
      int best_lag = -1;
      double best = 1e9;
      for (int lag = 0; lag < c.period_steps(); ++lag) {
        double worst = 0;
        for (size_t t = start; t < run.size(); ++t) worst = std::max(worst, std::abs(run[t][odd] - run[t - lag][even]));
        if (worst < best) best = worst, best_lag = lag;
      }
      INFO("leg " << leg << " group " << g << ": lag " << best_lag << ", residual " << best);
      CHECK(std::abs(best_lag - period / 2) <= 1.0);
      CHECK(best < 1e-12);
    }
}

TEST_CASE("motor outputs equal a direct evaluation of the formula", "[controller]") {
  std::mt19937_64 rng(11);
  const WeightSet w0 = random_weights(rng, "base");
  const WeightSet w1 = random_weights(rng, "obstacle"), w2 = random_weights(rng, "direction");
  Controller c(w0, kHexapod);
  c.add_module("obstacle", nullptr, w1);
  c.add_module("direction", nullptr, w2);
  c.reset(0);
  std::vector<CpgOutput> cpg;
  for (int t = 0; t < 300; ++t) {
    const LegSignals s1 = random_signals(rng), s2 = random_signals(rng);
    c.set_signals("obstacle", s1);
    c.set_signals("direction", s2);
    const JointTargets out = c.step(SensorFrame{});
    cpg.push_back(c.cpg_output());
    // Before the delay line fills, legs 1, 3, 5 read the initial state.
    const CpgOutput late = t >= c.delay_steps(1) ? cpg[t - c.delay_steps(1)] : kCpgInitial;
    for (int leg = 0; leg < kLegs; ++leg) {
      const CpgOutput& o = leg % 2 ? late : cpg[t];
      for (int g = 0; g < kJointGroups; ++g) {
        double m = 0;
        for (int h = 0; h < kKernels; ++h) {
          const double d0 = o[0] - c.centres()[h][0], d1 = o[1] - c.centres()[h][1];
          const double p = std::exp(-(d0 * d0 + d1 * d1) / 0.04);
          const int i = h + kKernels * g;
          m += p * (w0.weights[i] + s1[leg] * w1.weights[i] + s2[leg] * w2.weights[i]);
        }
        const int j = leg * kJointGroups + g;
        REQUIRE(out[j] == Approx(m).margin(1e-12));
        REQUIRE(out[j] == sum_of(c.contributions(), j));
      }
    }
  }
}

TEST_CASE("disabling a module removes exactly its reported contribution", "[controller]") {
  std::mt19937_64 rng(3);
  Controller a(random_weights(rng, "base"), kHexapod);
  a.add_module("obstacle", nullptr, random_weights(rng, "obstacle"));
  a.add_module("posture", nullptr, random_weights(rng, "posture"));
  a.set_signals("obstacle", random_signals(rng));
  a.set_signals("posture", random_signals(rng));
  a.reset(250);
  for (int t = 0; t < 40; ++t) a.step(SensorFrame{});
  Controller b = a;
  b.set_enabled("obstacle", false);
  const JointTargets with = a.step(SensorFrame{}), without = b.step(SensorFrame{});
  const JointTargets& added = contribution(a, "obstacle").value;
  double largest = 0;
  for (int j = 0; j < kJoints; ++j) {
    CHECK(with[j] - without[j] == Approx(added[j]).margin(1e-12));
    CHECK(contribution(b, "obstacle").value[j] == 0.0);
    CHECK(contribution(b, "posture").value[j] == contribution(a, "posture").value[j]);
    largest = std::max(largest, std::abs(added[j]));
  }
  CHECK(largest > 1e-3);  // the module did contribute something
  b.set_enabled("obstacle", true);
  CHECK(a.step(SensorFrame{}) == b.step(SensorFrame{}));
}

TEST_CASE("plugin filters drive their module and are reset with the controller", "[controller]") {
  std::mt19937_64 rng(5);
  const Behaviour posture = test_plugin("posture", "primitive", {});
  Controller c(random_weights(rng, "base"), kHexapod);
  c.add_module("posture", &posture, random_weights(rng, "posture"));
  SensorFrame frame{};
  frame.roll = 0.1;
  c.reset(300);
  const JointTargets first = c.step(frame);
  for (int t = 0; t < 20; ++t) c.step(frame);
  c.reset(300);
  CHECK(c.step(frame) == first);  // step counter back at 0, CPG back at the same phase

  // Explicit parameters replace the plugin's defaults: gain 0 leaves only the step count.
  Controller zero_gain(random_weights(rng, "base"), kHexapod);
  zero_gain.add_module("posture", &posture, random_weights(rng, "posture"), {0.0});
  CHECK(zero_gain.step(frame) != c.step(frame));
  CHECK_THROWS_AS(zero_gain.add_module("other", &posture, random_weights(rng, "x"), {1.0, 2.0}), std::invalid_argument);
  CHECK_THROWS_AS(zero_gain.add_module("x", nullptr, random_weights(rng, "x"), {1.0}), std::invalid_argument);
}

TEST_CASE("an active advanced module silences the modules it inhibits", "[controller]") {
  std::mt19937_64 rng(9);
  const Behaviour high = test_plugin("high", "advanced", {"obstacle", "absent"});
  const Behaviour obstacle = test_plugin("obstacle", "primitive", {});
  Controller c(random_weights(rng, "base"), kHexapod);
  c.add_module("obstacle", &obstacle, random_weights(rng, "obstacle"));
  c.add_module("high", &high, random_weights(rng, "high"));
  SensorFrame frame{};
  frame.roll = 0.2;
  c.reset(200);
  c.set_activation("high", 0.0);
  c.step(frame);
  CHECK(std::abs(contribution(c, "obstacle").value[4]) > 0);
  c.set_activation("high", 1.0);
  const JointTargets out = c.step(frame);
  for (int j = 0; j < kJoints; ++j) {
    CHECK(contribution(c, "obstacle").value[j] == 0.0);
    CHECK(out[j] == sum_of(c.contributions(), j));
  }
  c.set_enabled("high", false);  // a disabled module inhibits nothing
  c.step(frame);
  CHECK(std::abs(contribution(c, "obstacle").value[4]) > 0);
  c.remove_module("obstacle");   // inhibition indices follow the removal
  c.set_enabled("high", true);
  c.step(frame);
  CHECK(std::abs(contribution(c, "high").value[4]) > 0);
}

TEST_CASE("module bookkeeping", "[controller]") {
  Controller c(test::weights_for(kHexapod, "base"), kHexapod);
  const WeightSet w = test::weights_for(kHexapod, "obstacle");
  c.add_module("obstacle", nullptr, w);
  CHECK(c.has_module("obstacle"));
  CHECK_THROWS_AS(c.add_module("obstacle", nullptr, w), std::invalid_argument);
  CHECK_THROWS_AS(c.add_module("base", nullptr, w), std::invalid_argument);
  CHECK_THROWS_AS(c.set_enabled("nothing", false), std::invalid_argument);
  c.remove_module("obstacle");
  CHECK_FALSE(c.has_module("obstacle"));
  CHECK(c.contributions().size() == 1);
  CHECK_THROWS_AS(c.remove_module("obstacle"), std::invalid_argument);
  WeightSet direct = test::weights_for(kHexapod, "base");
  direct.encoding = "direct";
  CHECK_THROWS_AS(Controller(direct, kHexapod), std::invalid_argument);
  // A set for legs of two joints cannot drive legs of three.
  WeightSet short_legs = test::weights_for(kHexapod, "base");
  short_legs.weights.resize(2 * kKernels);
  CHECK_THROWS_WITH(Controller(short_legs, kHexapod), Catch::Contains("40 weights") && Catch::Contains("legs of 3 joints"));
  CHECK_THROWS_AS(c.set_signals("nothing", LegSignals(kLegs)), std::invalid_argument);
}

TEST_CASE("a control step allocates nothing", "[controller]") {
  std::mt19937_64 rng(13);
  const Behaviour high = test_plugin("high", "advanced", {"obstacle"});
  Controller c(random_weights(rng, "base"), kHexapod);
  c.add_module("obstacle", nullptr, random_weights(rng, "obstacle"));
  c.add_module("high", &high, random_weights(rng, "high"));
  c.set_signals("obstacle", random_signals(rng));
  c.reset(300);
  SensorFrame frame{};
  frame.roll = 0.3;
  const long before = g_allocations;
  double sink = 0;
  for (int t = 0; t < 1000; ++t) {
    c.set_activation("high", t % 200 < 100 ? 1.0 : 0.0);
    sink += c.step(frame)[t % kJoints];
  }
  const long during = g_allocations - before;
  CHECK(during == 0);
  { const std::vector<int> v(100); }
  CHECK(g_allocations > before);  // the counter does see allocations
  CHECK(std::isfinite(sink));
}

TEST_CASE("every leg lags by its gait phase: a trot and a wave gait are data", "[controller]") {
  const RobotLayout trot = test::quadruped();
  const RobotLayout wave = test::layout("wave", {0, 1.0 / 6, 2.0 / 6, 3.0 / 6, 4.0 / 6, 5.0 / 6}, {1, 1, 1, -1, -1, -1},
                                        std::vector<LocomodLegPosition>(6, LOCOMOD_LEG_MIDDLE));
  for (const RobotLayout* l : {&trot, &wave}) {
    std::mt19937_64 rng(17);
    Controller c(random_weights(rng, "base", *l), *l);
    c.reset(400);
    std::vector<JointTargets> run;
    for (int t = 0; t < 3 * c.period_steps(); ++t) run.push_back(c.step(SensorFrame{}));
    CHECK(run.back().size() == static_cast<size_t>(l->joint_count()));
    for (int leg = 1; leg < l->leg_count(); ++leg) {
      const int want = static_cast<int>(std::lround(l->legs[leg].tags.phase * measure_cycle(CpgConfig{}).period));
      INFO(l->robot << " leg " << leg);
      CHECK(c.delay_steps(leg) == want);
      // Leg `leg` now shows what leg 0 showed `want` steps ago.
      for (size_t t = c.period_steps(); t < run.size(); ++t)
        REQUIRE(run[t][leg * 3 + 1] == run[t - want][1]);
    }
  }
}

TEST_CASE("a layout the controller cannot drive is refused", "[controller]") {
  RobotLayout none = test::hexapod();
  none.legs.clear();
  CHECK_THROWS_WITH(Controller(test::weights_for(kHexapod, "base"), none), Catch::Contains("0 legs"));
  RobotLayout bad_phase = test::hexapod();
  bad_phase.legs[2].tags.phase = 1.0;
  CHECK_THROWS_WITH(Controller(test::weights_for(kHexapod, "base"), bad_phase), Catch::Contains("phase"));
}

TEST_CASE("the kernels of the default CPG sum to about 6.24 on average", "[controller]") {
  CHECK(mean_kernel_sum() == Approx(6.24).margin(0.02));
}
