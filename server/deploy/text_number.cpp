#include "server/deploy/text_number.h"

#include <cmath>
#include <stdexcept>

namespace locomod::deploy {

std::optional<double> text_number(const std::string& text) {
  size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (used != text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace locomod::deploy
