// Seeded mutations of JSON documents for the fuzz tests: byte-level damage to the text and
// structural changes to the parsed value (wrong types, extreme numbers, deep nesting, unknown
// keys), the kinds of input a careless or hostile user sends.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace locomod::fuzz {

class JsonMutator {
 public:
  explicit JsonMutator(uint64_t seed) : rng_(seed) {}

  /// A mutant of `text`: one to three changes, text-level or (when it parses) structural.
  std::string mutate(const std::string& text) {
    std::string out = text;
    const int changes = 1 + pick(3);
    for (int i = 0; i < changes; ++i) out = pick(2) ? structural(out) : bytes(out);
    return out;
  }

  size_t pick(size_t n) { return std::uniform_int_distribution<size_t>(0, n - 1)(rng_); }

  /// A value of any JSON type, biased toward what breaks validation.
  nlohmann::json hostile_value() {
    static const std::vector<nlohmann::json> values = {
        nullptr, true, -1, 0, 1, 2147483648LL, -9223372036854775807LL - 1, 18446744073709551615ULL, 1e308, -1e308,
        5e-324, -0.0, 0.5, "", "x", std::string(300, 'a'), "../../etc/passwd", "/etc/passwd", "weights/morf/base.json",
        "base", "\u00e9\u4e2d", nlohmann::json::array(), nlohmann::json::object(), {1, 2, 3}, {{"k", 1}}};
    nlohmann::json v = values[pick(values.size())];
    if (pick(8) == 0) v = nested(2 + pick(80));
    return v;
  }

 private:
  static nlohmann::json nested(size_t depth) {
    nlohmann::json v = 1;
    for (size_t i = 0; i < depth; ++i) v = nlohmann::json::array({v});
    return v;
  }

  std::string bytes(std::string s) {
    static const std::vector<std::string> tokens = {"\xff", "\xc0\xaf", "\xed\xa0\x80", "\x80", "1e999", "-1e999",
                                                    "NaN", "Infinity", "\"", "\\", "{", "}", "[", "]", ",", ":",
                                                    "null", std::string(1, '\0'), std::string(2000, '['), "\"\\ud800\""};
    const size_t at = s.empty() ? 0 : pick(s.size() + 1);
    switch (pick(6)) {
      case 0: if (!s.empty()) s[pick(s.size())] ^= char(1 << pick(8)); break;
      case 1: s.insert(at, tokens[pick(tokens.size())]); break;
      case 2: s.erase(at, pick(32)); break;
      case 3: s.resize(at); break;
      case 4: if (!s.empty()) s.insert(at, s.substr(pick(s.size()), pick(64))); break;
      default: s.insert(at, std::string(1, char(pick(256)))); break;
    }
    return s;
  }

  std::string structural(const std::string& text) {
    nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
    if (j.is_discarded()) return bytes(text);
    std::vector<nlohmann::json*> nodes;
    collect(j, nodes);
    nlohmann::json& node = *nodes[pick(nodes.size())];
    switch (pick(5)) {
      case 0: node = hostile_value(); break;
      case 1:
        if (node.is_object() && !node.empty()) node.erase(std::next(node.begin(), long(pick(node.size()))).key());
        else node = hostile_value();
        break;
      case 2:
        if (node.is_object()) node[pick(2) ? "unknown_key" : std::string(1, char('a' + pick(26)))] = hostile_value();
        else node = hostile_value();
        break;
      case 3:
        if (node.is_array() && !node.empty()) node.push_back(node[pick(node.size())]);
        else node = nlohmann::json::array({node, node});
        break;
      default: if (node.is_number()) node = node.get<double>() * (pick(2) ? 1e300 : -1.0); else node = hostile_value(); break;
    }
    return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  }

  static void collect(nlohmann::json& j, std::vector<nlohmann::json*>& out) {
    out.push_back(&j);
    if (j.is_structured())
      for (auto& child : j) collect(child, out);
  }

  std::mt19937_64 rng_;
};

}  // namespace locomod::fuzz
