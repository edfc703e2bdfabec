// Arithmetic over named scene parameters, so that one scene file can be swept
// ("plate_height / 2", "-0.3 - gap_width/2") without writing a new file per value.
#pragma once

#include <map>
#include <stdexcept>
#include <string>

namespace locomod::sim {

/// Thrown for a malformed expression or an unknown name; the message says what and where.
class ExpressionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Evaluates `text` with + - * / ^, parentheses, unary minus, decimal numbers, the constant pi,
/// the functions sin cos tan sqrt abs (one argument) and min max atan2 (two), and the variables
/// in `variables`. Throws ExpressionError on bad syntax, an unknown name or a non-finite result.
double evaluate_expression(const std::string& text, const std::map<std::string, double>& variables);

}  // namespace locomod::sim
