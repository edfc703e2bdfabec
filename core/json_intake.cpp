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

nlohmann::json parse_json_text(std::string_view text, const std::string& origin, JsonLimits limits) {
  if (text.size() > limits.max_bytes)
    throw std::runtime_error(origin + ": larger than " + std::to_string(limits.max_bytes) + " bytes");
  // The parser itself is iterative, but copying or comparing a parsed value recurses once per
  // level: a deep document must be refused before it exists.
  const auto depth_guard = [&](int depth, nlohmann::json::parse_event_t, nlohmann::json&) {
    if (depth > limits.max_depth)
      throw std::runtime_error(origin + ": nested deeper than " + std::to_string(limits.max_depth) + " levels");
    return true;
  };
  try {
    return nlohmann::json::parse(text.begin(), text.end(), depth_guard);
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
