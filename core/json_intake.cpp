#include "core/json_intake.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace locomod {

namespace {

/// nlohmann's parse errors end in "; last read: '<raw input>'", which may be any bytes.
std::string parse_error_message(const nlohmann::json::exception& e) {
  std::string what = e.what();
  const size_t raw = what.find("; last read:");
  if (raw != std::string::npos) what.resize(raw);
  const size_t tag = what.find("] ");
  if (tag != std::string::npos) what.erase(0, tag + 2);
  return printable(what, 160);
}

}  // namespace

std::string printable(std::string_view text, size_t max) {
  std::string out;
  for (const unsigned char c : text.substr(0, max)) {
    if (c >= 0x20 && c < 0x7f) {
      out += char(c);
    } else {
      char hex[5];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    }
  }
  if (text.size() > max) out += "...";
  return out;
}

namespace {

/// nlohmann's DOM builder behind two checks, in one pass: nesting depth, before a deep value
/// exists, and NUL bytes. Not the DOM parser's callback, which at the end of every object scans
/// the enclosing array for discarded values: quadratic in the array's length (a robot file of
/// 10^6 empty legs took minutes).
class CheckedDomBuilder {
 public:
  using json = nlohmann::json;
  CheckedDomBuilder(json& result, const std::string& origin, int max_depth)
      : dom_(result), origin_(origin), max_depth_(max_depth) {}

  bool null() { return scalar() && dom_.null(); }
  bool boolean(bool v) { return scalar() && dom_.boolean(v); }
  bool number_integer(json::number_integer_t v) { return scalar() && dom_.number_integer(v); }
  bool number_unsigned(json::number_unsigned_t v) { return scalar() && dom_.number_unsigned(v); }
  bool number_float(json::number_float_t v, const json::string_t& text) { return scalar() && dom_.number_float(v, text); }
  bool binary(json::binary_t& v) { return scalar() && dom_.binary(v); }
  bool string(json::string_t& text) {
    no_nul(text, "field '" + printable(key_, 64) + "'");
    return scalar() && dom_.string(text);
  }
  bool key(json::string_t& text) {
    no_nul(text, "a key");
    key_ = text;
    return scalar() && dom_.key(text);
  }
  bool start_object(std::size_t n) { return open() && dom_.start_object(n); }
  bool start_array(std::size_t n) { return open() && dom_.start_array(n); }
  bool end_object() { return close() && dom_.end_object(); }
  bool end_array() { return close() && dom_.end_array(); }
  template <typename Exception>
  bool parse_error(std::size_t at, const std::string& token, const Exception& e) {
    return dom_.parse_error(at, token, e);  // throws e: its message has the line and column
  }

 private:
  // The depth of an event is the number of containers open around it.
  bool scalar() const {
    if (depth_ > max_depth_)
      throw std::runtime_error(origin_ + ": nested deeper than " + std::to_string(max_depth_) + " levels");
    return true;
  }
  bool open() {
    scalar();
    ++depth_;
    return true;
  }
  bool close() {
    --depth_;
    return true;
  }
  // A NUL byte inside a name or path would be cut there by every file API.
  void no_nul(const std::string& text, const std::string& where) const {
    if (text.find('\0') != std::string::npos) throw std::runtime_error(origin_ + ": " + where + " holds a NUL byte (\\u0000)");
  }

  nlohmann::detail::json_sax_dom_parser<json> dom_;
  const std::string& origin_;
  const int max_depth_;
  int depth_ = 0;
  std::string key_;
};

}  // namespace

nlohmann::json parse_json_text(std::string_view text, const std::string& origin, JsonLimits limits) {
  if (text.size() > limits.max_bytes)
    throw std::runtime_error(origin + ": larger than " + std::to_string(limits.max_bytes) + " bytes");
  // The parser itself is iterative, but copying or comparing a parsed value recurses once per
  // level: a deep document must be refused before it exists.
  nlohmann::json result;
  CheckedDomBuilder builder(result, origin, limits.max_depth);
  try {
    nlohmann::json::sax_parse(text.begin(), text.end(), &builder);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(origin + ": not valid JSON (" + parse_error_message(e) + ")");
  }
  return result;
}

nlohmann::json read_json_file(const std::string& path, JsonLimits limits) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw std::runtime_error(path + ": cannot open file");
  if (size > limits.max_bytes)
    throw std::runtime_error(path + ": larger than " + std::to_string(limits.max_bytes) + " bytes");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open file");
  const std::string text(std::istreambuf_iterator<char>(in), {});
  return parse_json_text(text, path, limits);
}

}  // namespace locomod
