#include "core/json_fields.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace locomod {

JsonFields::JsonFields(const nlohmann::json& j, std::string origin, std::string prefix)
    : j_(j), origin_(std::move(origin)), prefix_(std::move(prefix)) {
  if (!j_.is_object())
    throw std::runtime_error(origin_ + ": " + (prefix_.empty() ? std::string("top level") : "field '" + prefix_ + "'") +
                             ": expected a JSON object");
}

std::string JsonFields::path(const std::string& field) const {
  return prefix_.empty() ? field : prefix_ + "." + field;
}

void JsonFields::fail(const std::string& field, const std::string& what) const {
  throw std::runtime_error(origin_ + ": field '" + path(field) + "': " + what);
}

bool JsonFields::has(const std::string& field) const { return j_.contains(field); }

const nlohmann::json& JsonFields::at(const std::string& field) const {
  const auto it = j_.find(field);
  if (it == j_.end()) fail(field, "missing");
  return *it;
}

std::string JsonFields::string(const std::string& field) const {
  const nlohmann::json& v = at(field);
  if (!v.is_string()) fail(field, "expected a string");
  return v.get<std::string>();
}

int JsonFields::integer(const std::string& field) const {
  const nlohmann::json& v = at(field);
  if (!v.is_number_integer()) fail(field, "expected an integer");
  return v.get<int>();
}

uint64_t JsonFields::unsigned64(const std::string& field) const {
  const nlohmann::json& v = at(field);
  if (!v.is_number_unsigned()) fail(field, "expected an unsigned integer");
  return v.get<uint64_t>();
}

double JsonFields::number(const std::string& field) const {
  const nlohmann::json& v = at(field);
  if (!v.is_number() || !std::isfinite(v.get<double>())) fail(field, "expected a finite number");
  return v.get<double>();
}

bool JsonFields::boolean(const std::string& field) const {
  const nlohmann::json& v = at(field);
  if (!v.is_boolean()) fail(field, "expected true or false");
  return v.get<bool>();
}

std::vector<double> JsonFields::numbers(const std::string& field, size_t n) const {
  const nlohmann::json& v = at(field);
  if (!v.is_array() || v.size() != n)
    fail(field, "expected an array of " + std::to_string(n) + " numbers, got " +
                    (v.is_array() ? std::to_string(v.size()) + " elements" : std::string(v.type_name())));
  std::vector<double> out(n);
  for (size_t i = 0; i < n; ++i) {
    if (!v[i].is_number() || !std::isfinite(v[i].get<double>()))
      fail(field + "[" + std::to_string(i) + "]", "expected a finite number, got " + v[i].dump());
    out[i] = v[i].get<double>();
  }
  return out;
}

std::vector<double> JsonFields::numbers(const std::string& field) const {
  const nlohmann::json& v = at(field);
  if (!v.is_array() || v.empty()) fail(field, "expected a non-empty array of numbers");
  return numbers(field, v.size());
}

std::vector<std::string> JsonFields::strings(const std::string& field) const {
  const nlohmann::json& v = at(field);
  if (!v.is_array() || v.empty()) fail(field, "expected a non-empty array of strings");
  std::vector<std::string> out;
  for (size_t i = 0; i < v.size(); ++i) {
    if (!v[i].is_string() || v[i].get<std::string>().empty())
      fail(field + "[" + std::to_string(i) + "]", "expected a non-empty string");
    out.push_back(v[i].get<std::string>());
  }
  return out;
}

namespace {

// Edits (insertions, deletions, substitutions) between two keys.
size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// The known key nearest a typo ("zero" -> "zero_deg"): within two edits, or one that the typo
// begins (a unit suffix left off). Empty when none is near.
std::string nearest_key(const std::string& key, std::initializer_list<const char*> allowed) {
  std::string best;
  size_t best_distance = 3;
  for (const char* candidate : allowed) {
    const std::string c = candidate;
    size_t d = edit_distance(key, c);
    if (key.size() >= 3 && c.rfind(key + "_", 0) == 0) d = std::min<size_t>(d, 1);
    if (d < best_distance) best_distance = d, best = c;
  }
  return best;
}

}  // namespace

void JsonFields::check_keys(std::initializer_list<const char*> allowed) const {
  for (const auto& item : j_.items()) {
    bool known = false;
    for (const char* key : allowed) known = known || item.key() == key;
    if (known) continue;
    const std::string near = item.key().size() > 64 ? "" : nearest_key(item.key(), allowed);
    fail(printable(item.key(), 64), "unknown key" + (near.empty() ? "" : " (did you mean '" + near + "'?)"));
  }
}

void JsonFields::check_format(const std::string& tag, int version) const {
  if (string("format") != tag) fail("format", "expected \"" + tag + "\", got \"" + string("format") + "\"");
  if (integer("version") != version)
    fail("version", "unsupported version " + std::to_string(integer("version")) + " (this build reads " +
                        std::to_string(version) + ")");
}

JsonFields JsonFields::element(const std::string& field, size_t i) const {
  const nlohmann::json& v = at(field);
  if (!v.is_array() || i >= v.size()) fail(field, "expected an array of at least " + std::to_string(i + 1) + " elements");
  return JsonFields(v[i], origin_, path(field) + "[" + std::to_string(i) + "]");
}

JsonFields JsonFields::object(const std::string& field) const {
  const nlohmann::json& v = at(field);
  if (!v.is_object()) fail(field, "expected a JSON object");
  return JsonFields(v, origin_, path(field));
}

}  // namespace locomod
