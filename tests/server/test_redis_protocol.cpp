#include <catch2/catch.hpp>

#include "server/cluster/redis_protocol.h"

using namespace locomod;
namespace rp = locomod::redis_protocol;

TEST_CASE("redis protocol: results round-trip exactly - keys are per job and iteration", "[redis_protocol]") {
  rp::Result r;
  r.outcome.iteration = 4;
  r.outcome.k = 2;
  r.outcome.reward.total = 0.1 + 0.2;
  r.outcome.reward.terms = {{"distance", 1.0 / 3.0}};
  r.outcome.metrics.distance_m = 0.7;
  r.worker = "w1";
  r.seconds = 0.25;
  const rp::Result back = rp::decode_result(rp::encode(r), "test");
  CHECK(back.outcome.reward.total == r.outcome.reward.total);
  CHECK(back.outcome.reward.terms == r.outcome.reward.terms);
  CHECK(back.outcome.metrics.distance_m == 0.7);
  CHECK(back.outcome.k == 2);
  CHECK(back.worker == "w1");
  CHECK(rp::results_key("j", 4) != rp::results_key("j", 5));
  CHECK(rp::results_key("j", 4) != rp::done_key("j", 4));
  CHECK_THROWS_WITH(rp::decode_result("{\"outcome\": 3}", "locomod:results:j:4"),
                    Catch::Contains("locomod:results:j:4"));
}
