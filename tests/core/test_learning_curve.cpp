#include <catch2/catch.hpp>

#include "core/learning_curve.h"

using namespace locomod;

TEST_CASE("iterations_to_fraction finds the first iteration at 90 % of the final improvement") {
  // 0 -> 1 in ten equal steps, then flat: 90 % (0.9) is first reached at iteration 9.
  std::vector<double> curve;
  for (int i = 0; i <= 10; ++i) curve.push_back(i / 10.0);
  for (int i = 0; i < 10; ++i) curve.push_back(1.0);
  CHECK(iterations_to_fraction(curve) == 9);
  CHECK(iterations_to_fraction(curve, 0.5) == 5);
}

TEST_CASE("iterations_to_fraction averages the tail and rejects curves that never improve") {
  std::vector<double> curve = {0, 0.5, 1, 1, 1, 1, 1, 0.0};  // a bad last iteration
  CHECK(iterations_to_fraction(curve, 0.9, 1) == -1);          // final = 0: no improvement
  CHECK(iterations_to_fraction(curve, 0.9, 5) == 2);           // tail mean 0.8 -> threshold 0.72
  CHECK(iterations_to_fraction({}, 0.9) == -1);
  CHECK(iterations_to_fraction({3, 2, 1}, 0.9) == -1);
}

TEST_CASE("mean_and_sd over curves is the column mean and sample SD, cut to the shortest") {
  const CurveBand b = mean_and_sd({{1, 2, 3}, {3, 4}});
  REQUIRE(b.mean.size() == 2);
  CHECK(b.mean[0] == Approx(2));
  CHECK(b.mean[1] == Approx(3));
  CHECK(b.sd[0] == Approx(std::sqrt(2.0)));
  const CurveBand one = mean_and_sd({{5, 6}});
  CHECK(one.sd[1] == 0);
}
