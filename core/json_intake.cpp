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

/// A first, DOM-free pass over a text: nesting depth and NUL bytes. Not the DOM parser's callback,
/// which at the end of every object scans the enclosing array for discarded values: quadratic in
/// the array's length (a robot file of 10^6 empty legs took minutes).
class IntakeCheck : public nlohmann::json_sax<nlohmann::json> {
 public:
  IntakeCheck(const std::string& origin, int max_depth) : origin_(origin), max_depth_(max_depth) {}

  bool null() override { return scalar(); }
  bool boolean(bool) override { return scalar(); }
  bool number_integer(number_integer_t) override { return scalar(); }
  bool number_unsigned(number_unsigned_t) override { return scalar(); }
  bool number_float(number_float_t, const string_t&) override { return scalar(); }
  bool binary(binary_t&) override { return scalar(); }
  bool string(string_t& text) override {
    no_nul(text, "field '" + printable(key_, 64) + "'");
    return scalar();
  }
  bool key(string_t& text) override {
    no_nul(text, "a key");
    key_ = text;
    return scalar();
  }
  bool start_object(std::size_t) override { return open(); }
  bool start_array(std::size_t) override { return open(); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }
  // The DOM parse that follows reports the error with its line and column.
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override { return false; }

 private:
  // The depth of an event is the number of containers open around it, as the DOM parser counts.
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
  IntakeCheck check(origin, limits.max_depth);
  try {
    nlohmann::json::sax_parse(text.begin(), text.end(), &check);
    return nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(origin + ": not valid JSON (" + parse_error_message(e) + ")");
  }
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
