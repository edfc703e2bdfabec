#include "core/plugin_params.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using locomod::param_defaults;
using locomod::resolve_params;
using nlohmann::json;

namespace {

locomod::Behaviour plugin_with_params() {
  locomod::Behaviour p;
  p.name = "probe";
  p.params = {{"w_distance", 3.0, "doc"}, {"w_slip", 0.75, "doc"}};
  return p;
}

}  // namespace

TEST_CASE("a ParamView reads values by name and remembers undeclared names", "[plugin_params]") {
  const locomod::Behaviour p = plugin_with_params();
  const std::vector<double> values{1.0, 2.0};
  const locomod::ParamView view(p, values);
  CHECK(locomod_param(view.get(), "w_slip") == 2.0);
  CHECK(std::isnan(locomod_param(view.get(), "w_slipp")));
  CHECK(std::isnan(locomod_param(view.get(), "w_slipp")));
  CHECK(view.unknown() == std::vector<std::string>{"w_slipp"});
  CHECK_THROWS_AS(locomod::ParamView(p, {1.0}), std::invalid_argument);
}

TEST_CASE("resolve_params gives the defaults in declaration order", "[plugin_params]") {
  const locomod::Behaviour p = plugin_with_params();
  CHECK(resolve_params(p, nullptr, "job.json: params") == std::vector<double>{3.0, 0.75});
  CHECK(resolve_params(p, json::object(), "job.json: params") == std::vector<double>{3.0, 0.75});
  CHECK(param_defaults(p) == json{{"w_distance", 3.0}, {"w_slip", 0.75}});
}

TEST_CASE("resolve_params applies overrides by name", "[plugin_params]") {
  const locomod::Behaviour p = plugin_with_params();
  CHECK(resolve_params(p, json{{"w_slip", 2}}, "job.json: params") == std::vector<double>{3.0, 2.0});
}

TEST_CASE("resolve_params rejects an unknown name, naming origin, field and the known names",
          "[plugin_params]") {
  CHECK_THROWS_WITH(resolve_params(plugin_with_params(), json{{"w_slpi", 1.0}}, "job.json: params"),
                    "job.json: params.w_slpi: unknown parameter of behaviour 'probe' "
                    "(known: w_distance, w_slip)");
}

TEST_CASE("resolve_params rejects values that are not finite numbers of a sane size", "[plugin_params]") {
  const locomod::Behaviour p = plugin_with_params();
  CHECK_THROWS_WITH(resolve_params(p, json{{"w_slip", "1"}}, "j"), "j.w_slip: must be a number");
  CHECK_THROWS_WITH(resolve_params(p, json{{"w_slip", true}}, "j"), "j.w_slip: must be a number");
  const std::string range = "j.w_slip: must be a number in [-1e6, 1e6]";
  CHECK_THROWS_WITH(resolve_params(p, json{{"w_slip", NAN}}, "j"), range);
  CHECK_THROWS_WITH(resolve_params(p, json{{"w_slip", INFINITY}}, "j"), range);
  // Finite, but the reward overflows and every rollout of the job then fails.
  CHECK_THROWS_WITH(resolve_params(p, json{{"w_slip", 1e308}}, "j"), range);
  CHECK_THROWS_WITH(resolve_params(p, json{{"w_slip", -2e6}}, "j"), range);
  CHECK(resolve_params(p, json{{"w_slip", -1e6}}, "j")[1] == -1e6);
  CHECK_THROWS_WITH(resolve_params(p, json::array({1.0}), "j"),
                    "j: must be an object of parameter values for behaviour 'probe'");
}
