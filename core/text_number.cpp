#include "core/text_number.h"

#include <cctype>
#include <cmath>
#include <cstdlib>

namespace locomod {

std::optional<double> text_number(const std::string& text) {
  // strtod skips leading white space; a number with some is not all of the text.
  if (text.empty() || std::isspace(static_cast<unsigned char>(text.front()))) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace locomod
