#include "server/jobs/list_query.h"

#include <algorithm>
#include <cstdlib>

namespace locomod {

namespace {

/// Past any table this server keeps; a bound that strtoll's clamping cannot reach.
constexpr int64_t kMaxOffset = 1'000'000'000'000;

std::string known(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

template <class Map>
std::vector<std::string> keys(const Map& m) {
  std::vector<std::string> out;
  for (const auto& [k, v] : m) out.push_back(k);
  return out;
}

int64_t whole_number(const std::string& name, const std::string& text, int64_t low, int64_t high) {
  char* end = nullptr;
  const long long x = text.empty() ? 0 : std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || x < low || x > high)
    throw BadListParameter("parameter '" + name + "': a whole number from " + std::to_string(low) + " to " +
                           std::to_string(high) + ", not '" + text + "'");
  return x;
}

std::vector<std::string> split_commas(const std::string& text) {
  std::vector<std::string> out;
  size_t from = 0;
  for (size_t at; (at = text.find(',', from)) != std::string::npos; from = at + 1) out.push_back(text.substr(from, at - from));
  out.push_back(text.substr(from));
  return out;
}

/// `text` for LIKE '%...%' ESCAPE '\': its own % and _ match only themselves.
std::string like_pattern(const std::string& text) {
  std::string out = "%";
  for (const char c : text) {
    if (c == '%' || c == '_' || c == '\\') out += '\\';
    out += c;
  }
  return out + "%";
}

void add_filter(ListQuery& q, const std::string& name, const ListFilter& filter, const std::vector<std::string>& values) {
  std::string any;
  for (const std::string& v : values) {
    if (v.empty()) throw BadListParameter("parameter '" + name + "': an empty value");
    if (!filter.allowed.empty() && std::find(filter.allowed.begin(), filter.allowed.end(), v) == filter.allowed.end())
      throw BadListParameter("parameter '" + name + "': unknown value '" + v + "' (known: " + known(filter.allowed) + ")");
    any += (any.empty() ? "" : " OR ") + filter.condition;
    q.values.push_back(v);
  }
  q.where += " AND (" + any + ")";
}

void add_search(ListQuery& q, const std::string& text, const ListSchema& schema) {
  if (text.empty()) return;
  std::string any;
  for (const std::string& e : schema.searched) {
    any += (any.empty() ? "" : " OR ") + e + " LIKE ? ESCAPE '\\'";
    q.values.push_back(like_pattern(text));
  }
  q.where += " AND (" + any + ")";
}

void set_sort(ListQuery& q, const std::string& text, const ListSchema& schema) {
  const bool descending = !text.empty() && text[0] == '-';
  const std::string key = descending ? text.substr(1) : text;
  const auto it = schema.sorts.find(key);
  if (it == schema.sorts.end())
    throw BadListParameter("parameter 'sort': unknown key '" + key + "' (known: " + known(keys(schema.sorts)) +
                           "; a leading '-' sorts descending)");
  const char* direction = descending ? " DESC" : " ASC";
  q.order_by = it->second + direction + ", seq" + direction;
}

}  // namespace

ListQuery parse_list_query(const std::multimap<std::string, std::string>& params, const ListSchema& schema) {
  ListQuery q;
  std::map<std::string, std::vector<std::string>> filters;
  std::string text;
  for (const auto& [name, value] : params) {
    if (name == "limit") q.limit = whole_number(name, value, 1, kMaxListLimit);
    else if (name == "offset") q.offset = whole_number(name, value, 0, kMaxOffset);
    else if (name == "sort") set_sort(q, value, schema);
    else if (name == "q") text = value;
    else if (schema.filters.count(name)) {
      const auto more = split_commas(value);
      filters[name].insert(filters[name].end(), more.begin(), more.end());
    } else {
      std::vector<std::string> all = keys(schema.filters);
      all.insert(all.end(), {"limit", "offset", "q", "sort"});
      std::sort(all.begin(), all.end());
      throw BadListParameter("unknown parameter '" + name + "' (known: " + known(all) + ")");
    }
  }
  for (const auto& [name, values] : filters) add_filter(q, name, schema.filters.at(name), values);
  add_search(q, text, schema);
  return q;
}

}  // namespace locomod
