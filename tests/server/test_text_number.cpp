#include <catch2/catch.hpp>

#include "server/deploy/text_number.h"

using locomod::deploy::text_number;

TEST_CASE("a typed number is all of the text and finite", "[text_number]") {
  CHECK(*text_number("5") == 5);
  CHECK(*text_number("-0.25") == -0.25);
  CHECK(*text_number("1e2") == 100);
  CHECK_FALSE(text_number("5x"));
  CHECK_FALSE(text_number(""));
  CHECK_FALSE(text_number("nan"));
  CHECK_FALSE(text_number("inf"));
}
