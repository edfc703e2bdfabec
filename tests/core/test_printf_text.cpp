#include "core/printf_text.h"

#include <catch2/catch.hpp>

using namespace locomod;

TEST_CASE("printf_text writes a format's text, however long", "[printf_text]") {
  CHECK(printf_text("hip x %+.3f m, %d legs", 0.12, 6) == "hip x +0.120 m, 6 legs");
  CHECK(printf_text("%.*f", 2, 1.005) == "1.00");
  const std::string long_name(1000, 'a');
  CHECK(printf_text("link '%s' is low", long_name.c_str()).size() == long_name.size() + 14);
  CHECK(printf_text("%s", "").empty());
}
