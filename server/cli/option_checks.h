// Validators for the command line's numbers: finite values in readable ranges, and seeds that
// are what they look like (CLI11's own accept "nan", wrap "-1" to 2^64 - 1 and print their
// bounds as 309-digit numbers).
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace locomod::cli {

/// A finite number in [lo, hi]; the message shows the bounds as %g.
CLI::Validator finite_in(double lo, double hi);

/// A finite number in (0, hi]: durations and rates.
CLI::Validator positive_up_to(double hi);

/// A seed: a non-negative decimal integer that fits 64 bits, digits only (no sign, no exponent).
CLI::Validator seed_value();

/// `text` as a finite number in [lo, hi], or std::runtime_error naming `what` and the bounds.
double parse_finite(const std::string& text, double lo, double hi, const std::string& what);

}  // namespace locomod::cli
