#include <catch2/catch.hpp>

#include <cmath>

#include "core/normal_sampler.h"

using namespace locomod;

TEST_CASE("samples are standard normal", "[normal_sampler]") {
  NormalSampler n(123);
  const int count = 200000;
  double sum = 0, sq = 0, tail = 0;
  for (int i = 0; i < count; ++i) {
    const double x = n();
    sum += x;
    sq += x * x;
    tail += std::abs(x) > 1.96;
  }
  CHECK(std::abs(sum / count) < 0.01);
  CHECK(sq / count == Approx(1.0).margin(0.01));
  CHECK(tail / count == Approx(0.05).margin(0.003));
}

TEST_CASE("a restored sampler continues bit-identically, also mid-pair", "[normal_sampler]") {
  for (int drawn : {10, 11}) {  // even: no cached value; odd: the Box-Muller spare is pending
    NormalSampler a(99);
    for (int i = 0; i < drawn; ++i) a();
    NormalSampler b = NormalSampler::from_state(nlohmann::json::parse(a.state().dump()));
    for (int i = 0; i < 5; ++i) CHECK(a() == b());
  }
  CHECK_THROWS_AS(NormalSampler::from_state(nlohmann::json{{"mt19937_64", "x"}}), std::runtime_error);
}
