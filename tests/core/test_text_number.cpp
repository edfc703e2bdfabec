#include <catch2/catch.hpp>

#include "core/text_number.h"

using locomod::text_number;

TEST_CASE("a number is all of the text and finite", "[text_number]") {
  CHECK(*text_number("5") == 5);
  CHECK(*text_number("-0.25") == -0.25);
  CHECK(*text_number("1e2") == 100);
  CHECK(*text_number(".5") == 0.5);
  CHECK_FALSE(text_number("5x"));
  CHECK_FALSE(text_number("5 "));
  CHECK_FALSE(text_number(" 5"));
  CHECK_FALSE(text_number(""));
  CHECK_FALSE(text_number("-"));
  CHECK_FALSE(text_number("nan"));
  CHECK_FALSE(text_number("inf"));
  CHECK_FALSE(text_number("1e999"));
  CHECK_FALSE(text_number(std::string("5\0" "1", 3)));
}
