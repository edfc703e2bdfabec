#include "server/jobs/work_ids.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <random>

namespace locomod {

namespace {

constexpr size_t kDigits = 16;

/// By IdKind, in its order.
constexpr struct {
  const char* prefix;
  const char* name;
} kKinds[] = {{"job-", "job"}, {"eval-", "evaluation"}, {"campaign-", "campaign"}};

bool bare(const std::string& s) {
  const auto hex = [](char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'); };
  return s.size() == kDigits && std::all_of(s.begin(), s.end(), hex);
}

std::string digits(uint64_t x) {
  char buf[kDigits + 1];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(x));
  return buf;
}

}  // namespace

const char* id_prefix(IdKind kind) { return kKinds[static_cast<int>(kind)].prefix; }

const char* id_kind_name(IdKind kind) { return kKinds[static_cast<int>(kind)].name; }

std::string new_id(IdKind kind) {
  static thread_local std::mt19937_64 rng(std::random_device{}());
  return id_prefix(kind) + digits(rng());
}

std::string derived_id(IdKind kind, const std::string& text, const std::string& like) {
  // FNV-1a, 64 bits: stable across builds and machines, unlike std::hash.
  uint64_t h = 14695981039346656037ull;
  for (const char c : text) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  return (bare(like) ? "" : id_prefix(kind)) + digits(h);
}

bool is_id(IdKind kind, const std::string& s) {
  const std::string p = id_prefix(kind);
  return bare(s) || (s.size() == p.size() + kDigits && s.compare(0, p.size(), p) == 0 && bare(s.substr(p.size())));
}

}  // namespace locomod
