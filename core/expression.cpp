#include "core/expression.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <vector>

namespace locomod {
namespace {

// Recursive descent over the grammar
//   expr  := term (('+' | '-') term)*        term := unary (('*' | '/') unary)*
//   unary := ('+' | '-') unary | power       power := primary ('^' unary)?
//   primary := number | name | name '(' expr (',' expr)* ')' | '(' expr ')'
// so that -2^2 = -4 and 2^-1 = 0.5, as in ordinary notation.
class Parser {
 public:
  Parser(const std::string& text, const ExpressionLookup& lookup) : text_(text), lookup_(lookup) {}

  double parse() {
    const double value = expr();
    skip_space();
    if (pos_ != text_.size()) fail("unexpected '" + std::string(1, text_[pos_]) + "'");
    return value;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw ExpressionError("bad expression '" + text_ + "': " + what + " at column " +
                          std::to_string(pos_ + 1));
  }

  void skip_space() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }

  bool accept(char c) {
    skip_space();
    if (pos_ < text_.size() && text_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }

  void expect(char c) {
    if (!accept(c)) fail(std::string("expected '") + c + "'");
  }

  double expr() {
    double value = term();
    for (;;) {
      if (accept('+')) value += term();
      else if (accept('-')) value -= term();
      else return value;
    }
  }

  double term() {
    double value = unary();
    for (;;) {
      if (accept('*')) value *= unary();
      else if (accept('/')) value /= unary();
      else return value;
    }
  }

  double unary() {
    if (accept('-')) return -unary();
    if (accept('+')) return unary();
    return power();
  }

  double power() {
    const double base = primary();
    if (accept('^')) return std::pow(base, unary());
    return base;
  }

  double primary() {
    skip_space();
    if (accept('(')) {
      const double value = expr();
      expect(')');
      return value;
    }
    if (pos_ < text_.size() && (std::isdigit(static_cast<unsigned char>(text_[pos_])) ||
                                text_[pos_] == '.'))
      return number();
    if (pos_ < text_.size() && (std::isalpha(static_cast<unsigned char>(text_[pos_])) ||
                                text_[pos_] == '_'))
      return name();
    fail(pos_ < text_.size() ? "unexpected '" + std::string(1, text_[pos_]) + "'"
                             : "unexpected end");
  }

  double number() {
    const char* begin = text_.c_str() + pos_;
    char* end = nullptr;
    const double value = std::strtod(begin, &end);
    if (end == begin) fail("bad number");
    pos_ += static_cast<std::size_t>(end - begin);
    return value;
  }

  double name() {
    const std::size_t start = pos_;
    while (pos_ < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[pos_])) ||
                                   text_[pos_] == '_'))
      ++pos_;
    const std::string id = text_.substr(start, pos_ - start);
    if (accept('(')) return call(id, start);
    if (const double* value = lookup_(id)) return *value;
    if (id == "pi") return M_PI;
    pos_ = start;
    fail("unknown name '" + id + "'");
  }

  double call(const std::string& id, std::size_t start) {
    std::vector<double> args{expr()};
    while (accept(',')) args.push_back(expr());
    expect(')');
    using One = double (*)(double);
    using Two = double (*)(double, double);
    static const std::map<std::string, One> one = {
        {"sin", [](double x) { return std::sin(x); }},   {"cos", [](double x) { return std::cos(x); }},
        {"tan", [](double x) { return std::tan(x); }},   {"sqrt", [](double x) { return std::sqrt(x); }},
        {"abs", [](double x) { return std::fabs(x); }},  {"rad", [](double x) { return x * (M_PI / 180.0); }}};
    static const std::map<std::string, Two> two = {
        {"min", [](double a, double b) { return std::fmin(a, b); }},
        {"max", [](double a, double b) { return std::fmax(a, b); }},
        {"atan2", [](double a, double b) { return std::atan2(a, b); }}};
    const std::size_t arity = one.count(id) ? 1 : two.count(id) ? 2 : 0;
    if (arity == 0 || args.size() != arity) pos_ = start;  // point the message at the name
    if (arity == 0) fail("unknown function '" + id + "'");
    if (args.size() != arity)
      fail(id + "() takes " + std::to_string(arity) + " argument(s), got " +
           std::to_string(args.size()));
    return arity == 1 ? one.at(id)(args[0]) : two.at(id)(args[0], args[1]);
  }

  const std::string& text_;
  const ExpressionLookup& lookup_;
  std::size_t pos_ = 0;
};

}  // namespace

double evaluate_formula(const std::string& text, const ExpressionLookup& lookup) {
  return Parser(text, lookup).parse();
}

double evaluate_expression(const std::string& text, const std::map<std::string, double>& variables) {
  const double value = evaluate_formula(text, [&](const std::string& name) -> const double* {
    const auto it = variables.find(name);
    return it == variables.end() ? nullptr : &it->second;
  });
  if (!std::isfinite(value))
    throw ExpressionError("bad expression '" + text + "': result is not a finite number");
  return value;
}

}  // namespace locomod
