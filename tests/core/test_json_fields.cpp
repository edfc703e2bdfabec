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

TEST_CASE("an unknown key suggests the nearest known one, and only a near one", "[json_fields]") {
  const auto error_of = [](const nlohmann::json& j) {
    try {
      JsonFields(j, "robot.json").check_keys({"urdf", "sign", "zero_deg", "clamp_deg"});
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK(error_of({{"zero", 1}}) == "robot.json: field 'zero': unknown key (did you mean 'zero_deg'?)");
  CHECK(error_of({{"clamp_dg", 1}}) == "robot.json: field 'clamp_dg': unknown key (did you mean 'clamp_deg'?)");
  CHECK(error_of({{"sing", 1}}) == "robot.json: field 'sing': unknown key (did you mean 'sign'?)");
  CHECK(error_of({{"colour", 1}}) == "robot.json: field 'colour': unknown key");
  CHECK(error_of({{"urdf", 1}}) == "no error");
}
