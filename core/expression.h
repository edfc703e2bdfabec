// Arithmetic over named numbers: scene parameters, so that one scene file can be swept
// ("plate_height / 2", "-0.3 - gap_width/2"), and a behaviour's reward terms, written as
// formulas over its parameters and the rollout's metrics ("-w_slip * slip").
#pragma once

#include <functional>
#include <map>
#include <stdexcept>
#include <string>

namespace locomod {

/// Thrown for a malformed expression or an unknown name; the message says what and where.
class ExpressionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The value of a name, or nullptr when the name is unknown.
using ExpressionLookup = std::function<const double*(const std::string& name)>;

/// Evaluates `text` with + - * / ^, parentheses, unary minus, decimal numbers, the constant pi,
/// the functions sin cos tan sqrt abs rad (one argument; rad(x) = x (pi / 180)) and min max
/// atan2 (two), and the names `lookup` knows, left to right as C would, so that a formula gives
/// the bits a C expression of the same shape gives. Throws ExpressionError on bad syntax or an
/// unknown name; the result may be infinite or NaN.
double evaluate_formula(const std::string& text, const ExpressionLookup& lookup);

/// The same over a table of variables, and a result that is not finite is an error too.
double evaluate_expression(const std::string& text, const std::map<std::string, double>& variables);

}  // namespace locomod
