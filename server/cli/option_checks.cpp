#include "server/cli/option_checks.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <stdexcept>

#include "core/text_number.h"

namespace locomod::cli {

namespace {

std::string g(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

CLI::Validator range_check(double lo, bool open_lo, double hi) {
  const std::string range = std::string(open_lo ? "(" : "[") + g(lo) + ", " + g(hi) + "]";
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        const std::optional<double> x = text_number(text);
        const bool ok = x && (open_lo ? *x > lo : *x >= lo) && *x <= hi;
        return ok ? "" : "'" + text + "' is not a number in " + range;
      },
      "NUMBER in " + range);
}

}  // namespace

CLI::Validator finite_in(double lo, double hi) { return range_check(lo, false, hi); }

CLI::Validator positive_up_to(double hi) { return range_check(0.0, true, hi); }

CLI::Validator seed_value() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const bool digits = !text.empty() && text.size() <= 20 && text.find_first_not_of("0123456789") == std::string::npos;
        errno = 0;
        if (digits) (void)std::strtoull(text.c_str(), nullptr, 10);
        return digits && errno != ERANGE ? "" : "'" + text + "' is not a seed: expected an integer in [0, 2^64 - 1]";
      },
      "SEED");
}

double parse_finite(const std::string& text, double lo, double hi, const std::string& what) {
  const std::optional<double> x = text_number(text);
  if (!x || *x < lo || *x > hi)
    throw std::runtime_error(what + ": '" + text + "' is not a number in [" + g(lo) + ", " + g(hi) + "]");
  return *x;
}

}  // namespace locomod::cli
