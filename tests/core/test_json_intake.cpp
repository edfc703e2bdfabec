#include <catch2/catch.hpp>

#include <string>

#include "core/json_intake.h"
#include "test_support.h"

using namespace locomod;
using locomod::test::require_error;

namespace {

std::string nested(int depth) { return std::string(depth, '[') + std::string(depth, ']'); }

/// Runs f and returns the runtime_error's message ("" when none was thrown).
template <typename F>
std::string message_of(F f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

bool all_printable_ascii(const std::string& s) {
  for (const char c : s)
    if (c < 0x20 || c >= 0x7f) return false;
  return true;
}

}  // namespace

TEST_CASE("json intake: parses documents within the limits", "[json_intake]") {
  CHECK(parse_json_text(R"({"a": [1, {"b": 2}]})", "body")["a"][1]["b"] == 2);
  CHECK(parse_json_text(nested(64), "body").is_array());
  CHECK(parse_json_text(nested(10), "body", {1 << 10, 10}).is_array());
}

TEST_CASE("json intake: refuses deep, large and overflowing documents by name", "[json_intake]") {
  // 100,000 levels crashed the job server through a recursive copy of the parsed value.
  require_error([] { parse_json_text(nested(100000), "job.json"); }, {"job.json", "nested deeper than 64"});
  require_error([] { parse_json_text(R"({"params": )" + nested(65) + "}", "body"); }, {"body", "deeper than 64"});
  require_error([] { parse_json_text(std::string(100, ' ') + "1", "body", {64, 8}); }, {"body", "larger than 64 bytes"});
  require_error([] { parse_json_text(R"({"w": 1e400})", "job.json"); }, {"job.json", "not valid JSON", "overflow"});
  require_error([] { parse_json_text(R"({"a": NaN})", "bad.json"); }, {"bad.json", "not valid JSON", "line 1"});
  require_error([] { parse_json_text("", "empty.json"); }, {"empty.json", "not valid JSON"});
}

TEST_CASE("json intake: a NUL byte in a string or key is refused, naming the field", "[json_intake]") {
  // "weights/morf/base.json\u0000junk" was read as the path cut at the NUL.
  require_error([] { parse_json_text(R"({"base": "weights/morf/base.json\u0000junk"})", "controller.json"); },
                {"controller.json", "field 'base'", "NUL byte"});
  require_error([] { parse_json_text(R"({"modules": [{"name": "obs\u0000tacle"}]})", "c.json"); }, {"field 'name'", "NUL"});
  require_error([] { parse_json_text(R"({"a\u0000b": 1})", "c.json"); }, {"a key", "NUL"});
  CHECK(parse_json_text(R"({"path": "weights/morf/base.json", "n": "\u0001"})", "c.json")["n"] == "\x01");
}

TEST_CASE("json intake: an array of a million objects parses (the callback parser took minutes)", "[.][json_intake_scale]") {
  // A robot file of 10^6 empty legs: nlohmann's callback parser scanned the array at every
  // object's end. ctest runs this case alone with a timeout (tests/core/CMakeLists.txt).
  std::string text = "{\"legs\": [";
  for (int i = 0; i < 1000000; ++i) text += i ? ",{}" : "{}";
  text += "]}";
  CHECK(parse_json_text(text, "robot.json")["legs"].size() == 1000000);
}

TEST_CASE("json intake: messages never echo raw bytes", "[json_intake]") {
  for (const std::string bad : {"{\"a\": \"\xff\"}", "\xc0\xaf", "[\"\xed\xa0\x80\"]", "{\x01}", "[1,\x80"}) {
    const std::string msg = message_of([&] { parse_json_text(bad, "body"); });
    INFO(printable(msg));
    CHECK(msg.find("not valid JSON") != std::string::npos);
    CHECK(all_printable_ascii(msg));
  }
  CHECK(printable("a\xff\nb") == "a\\xff\\x0ab");
  CHECK(printable(std::string(100, 'x'), 10) == "xxxxxxxxxx...");
}

TEST_CASE("json intake: files", "[json_intake]") {
  const auto dir = test::scratch_dir("json_intake");
  test::write_text(dir / "ok.json", R"({"a": 1})");
  CHECK(read_json_file((dir / "ok.json").string())["a"] == 1);
  test::write_text(dir / "bad.json", R"({"a": NaN})");
  require_error([&] { read_json_file((dir / "bad.json").string()); }, {"bad.json", "not valid JSON"});
  test::write_text(dir / "big.json", "[" + std::string(200, ' ') + "]");
  require_error([&] { read_json_file((dir / "big.json").string(), {100, 8}); }, {"big.json", "larger than 100 bytes"});
  require_error([&] { read_json_file((dir / "missing.json").string()); }, {"missing.json", "cannot open"});
}
