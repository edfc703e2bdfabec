#include "core/expression.h"

#include <cmath>

#include <catch2/catch.hpp>

using locomod::evaluate_expression;
using locomod::ExpressionError;
using locomod::evaluate_formula;

TEST_CASE("expressions follow ordinary precedence") {
  const std::map<std::string, double> vars{{"gap_width", 0.42}, {"h", 0.04}};
  CHECK(evaluate_expression("-0.3 - gap_width/2", vars) == Approx(-0.51));
  CHECK(evaluate_expression("h / 2", vars) == Approx(0.02));
  CHECK(evaluate_expression("1 + 2 * 3", {}) == 7.0);
  CHECK(evaluate_expression("(1 + 2) * 3", {}) == 9.0);
  CHECK(evaluate_expression("-2^2", {}) == -4.0);
  CHECK(evaluate_expression("2^-1", {}) == 0.5);
  CHECK(evaluate_expression("2^3^2", {}) == 512.0);
  CHECK(evaluate_expression("8 / 4 / 2", {}) == 1.0);
  CHECK(evaluate_expression("1.5e-2", {}) == 0.015);
  CHECK(evaluate_expression(" 3 ", {}) == 3.0);
}

TEST_CASE("expressions know pi and a few functions") {
  CHECK(evaluate_expression("cos(60 * pi / 180)", {}) == Approx(0.5));
  CHECK(evaluate_expression("-sin(pi / 2)", {}) == Approx(-1.0));
  CHECK(evaluate_expression("sqrt(16) + abs(-1)", {}) == 5.0);
  CHECK(evaluate_expression("max(1, 2) - min(1, 2)", {}) == 1.0);
  CHECK(evaluate_expression("atan2(1, 1)", {}) == Approx(M_PI / 4));
  CHECK(evaluate_expression("tan(0)", {}) == 0.0);
}

TEST_CASE("rad() converts degrees exactly as x (pi / 180) does in C") {
  const double deg = 37.3;
  CHECK(evaluate_expression("rad(x)", {{"x", deg}}) == deg * (3.14159265358979323846 / 180.0));
}

TEST_CASE("a lookup supplies names, and a non-finite result is returned, not refused") {
  const double w = 2.0;
  const auto lookup = [&](const std::string& name) { return name == "w" ? &w : nullptr; };
  CHECK(evaluate_formula("-w * 3", lookup) == -6.0);
  CHECK(std::isinf(evaluate_formula("w / 0", lookup)));
  CHECK_THROWS_WITH(evaluate_formula("v", lookup), Catch::Contains("unknown name 'v'"));
}

TEST_CASE("a variable shadows the constant pi") {
  CHECK(evaluate_expression("pi", {{"pi", 3.0}}) == 3.0);
}

TEST_CASE("bad expressions throw and say why") {
  const std::map<std::string, double> vars{{"plate_height", 0.04}};
  const auto message = [&](const std::string& text) {
    try {
      evaluate_expression(text, vars);
    } catch (const ExpressionError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(message("plate_heigt / 2"), Catch::Contains("unknown name 'plate_heigt'"));
  CHECK_THAT(message("plate_height /"), Catch::Contains("unexpected end"));
  CHECK_THAT(message("(1 + 2"), Catch::Contains("expected ')'"));
  CHECK_THAT(message("1 2"), Catch::Contains("unexpected '2'"));
  CHECK_THAT(message("foo(1)"), Catch::Contains("unknown function 'foo'"));
  CHECK_THAT(message("min(1)"), Catch::Contains("min() takes 2 argument(s), got 1"));
  CHECK_THAT(message("1 / 0"), Catch::Contains("not a finite number"));
  CHECK_THAT(message("sqrt(-1)"), Catch::Contains("not a finite number"));
  CHECK_THAT(message(""), Catch::Contains("unexpected end"));
  CHECK_THAT(message("1 $ 2"), Catch::Contains("unexpected '$'"));
}
