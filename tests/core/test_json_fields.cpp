#include <catch2/catch.hpp>

#include <cmath>

#include "core/json_fields.h"
#include "test_support.h"

using namespace locomod;
using locomod::test::require_error;

TEST_CASE("typed fields and their errors", "[json_fields]") {
  const nlohmann::json j = {{"name", "x"}, {"n", 3},          {"u", 5u},
                            {"v", 1.5},     {"xs", {1, 2.5}}, {"sub", {{"k", "v"}}},
                            {"b", true}};
  const JsonFields f(j, "file.json");
  CHECK(f.string("name") == "x");
  CHECK(f.integer("n") == 3);
  CHECK(f.unsigned64("u") == 5u);
  CHECK(f.number("v") == 1.5);
  CHECK(f.numbers("xs", 2) == std::vector<double>{1, 2.5});
  CHECK(f.object("sub").string("k") == "v");
  CHECK(f.boolean("b"));
  CHECK(f.has("n"));
  CHECK_FALSE(f.has("m"));
  require_error([&] { f.string("n"); }, {"file.json", "'n'", "string"});
  require_error([&] { f.integer("v"); }, {"file.json", "'v'", "integer"});
  require_error([&] { f.boolean("n"); }, {"file.json", "'n'", "true or false"});
  require_error([&] { f.numbers("xs", 3); }, {"file.json", "'xs'", "3"});
  require_error([&] { f.object("sub").string("missing"); }, {"file.json", "'sub.missing'", "missing"});
  require_error([&] { f.object("name"); }, {"file.json", "'name'", "object"});
  require_error([&] { f.check_format("tag", 1); }, {"file.json", "'format'", "missing"});
  const nlohmann::json array = nlohmann::json::array();
  require_error([&] { JsonFields(array, "a.json"); }, {"a.json", "object"});
}
