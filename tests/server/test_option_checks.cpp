#include <catch2/catch.hpp>

#include "server/cli/option_checks.h"

using namespace locomod::cli;

namespace {

/// What `check` says of `text`: "" when it accepts it.
std::string verdict(const CLI::Validator& check, std::string text) { return check(text); }

}  // namespace

TEST_CASE("option checks: finite numbers in readable ranges", "[option_checks]") {
  const CLI::Validator seconds = positive_up_to(3600);
  CHECK(verdict(seconds, "6").empty());
  CHECK(verdict(seconds, "3600").empty());
  CHECK(verdict(seconds, "1e-3").empty());
  for (const char* bad : {"nan", "NaN", "inf", "-inf", "0", "-1", "3600.5", "1e400", "", "6s", "1,5"}) {
    INFO(bad);
    CHECK(verdict(seconds, bad) == std::string("'") + bad + "' is not a number in (0, 3600]");
  }
  const CLI::Validator claim = finite_in(0.1, 86400);
  CHECK(verdict(claim, "0.1").empty());
  CHECK(verdict(claim, "0.05") == "'0.05' is not a number in [0.1, 86400]");
  CHECK(parse_finite("2.5", 0, 10, "--remove-module 'x@2.5'") == 2.5);
  CHECK_THROWS_WITH(parse_finite("nan", 0, 10, "--remove-module 'x@nan'"),
                    "--remove-module 'x@nan': 'nan' is not a number in [0, 10]");
}

TEST_CASE("option checks: seeds are plain non-negative 64-bit integers", "[option_checks]") {
  const CLI::Validator seed = seed_value();
  CHECK(verdict(seed, "0").empty());
  CHECK(verdict(seed, "18446744073709551615").empty());
  for (const char* bad : {"-1", "+1", "18446744073709551616", "1e3", "1.0", "", " 1", "99999999999999999999999"}) {
    INFO(bad);
    CHECK(verdict(seed, bad) == std::string("'") + bad + "' is not a seed: expected an integer in [0, 2^64 - 1]");
  }
}
