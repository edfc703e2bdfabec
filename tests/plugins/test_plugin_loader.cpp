#include "core/plugin_loader.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

using locomod::descriptor_problem;
using locomod::PluginLibrary;
using locomod::PluginLoadError;

namespace {

const std::string kMixed = LOCOMOD_TEST_FIXTURE_DIR "/mixed";

std::string load_error(const std::string& file) {
  try {
    PluginLibrary::open(file);
  } catch (const PluginLoadError& e) {
    return e.what();
  }
  return "";
}

double reward_stub(const LocomodRolloutMetrics*, const double*, const LocomodRobot*, double*) { return 0.0; }
void filter_stub(void*, const double*, const LocomodRobot*, const LocomodSensorFrame*, double, double*) {}

const LocomodParam kParams[] = {{"a", 1.0, "doc"}, {"b", 2.0, "doc"}};
const char* const kTerms[] = {"distance"};

// A descriptor the loader accepts; each check below breaks one field of a copy.
LocomodPlugin valid_descriptor() {
  LocomodPlugin p{};
  p.abi_version = LOCOMOD_PLUGIN_ABI_VERSION;
  p.name = "probe";
  p.kind = "primitive";
  p.description = "probe";
  p.scene = "base.json";
  p.rollout_seconds = 6.0;
  p.noise_sigma = 0.02;
  p.inhibits = "";
  p.params = kParams;
  p.param_count = 2;
  p.reward_terms = kTerms;
  p.reward_term_count = 1;
  p.filter_step = filter_stub;
  p.reward = reward_stub;
  return p;
}

}  // namespace

TEST_CASE("a well-formed fixture plugin opens and exposes its descriptor", "[plugin_loader]") {
  const PluginLibrary library = PluginLibrary::open(kMixed + "/libfixture_good.so");
  CHECK(std::string(library.descriptor().name) == "fixture");
  CHECK(library.descriptor().param_count == 2);
  CHECK(library.file() == kMixed + "/libfixture_good.so");
}

TEST_CASE("a wrong ABI version is rejected naming the file and both versions", "[plugin_loader]") {
  const std::string file = kMixed + "/libfixture_wrong_abi.so";
  const std::string error = load_error(file);
  CHECK(error.find(file) == 0);
  CHECK(error.find("abi_version") != std::string::npos);
  CHECK(error.find("ABI 99") != std::string::npos);
  CHECK(error.find("ABI " + std::to_string(LOCOMOD_PLUGIN_ABI_VERSION)) != std::string::npos);
}

TEST_CASE("a library without the entry point is rejected naming file and symbol", "[plugin_loader]") {
  const std::string file = kMixed + "/libfixture_no_entry.so";
  const std::string error = load_error(file);
  CHECK(error.find(file) == 0);
  CHECK(error.find("no entry point 'locomod_plugin_entry'") != std::string::npos);
}

TEST_CASE("a file that is no shared library is rejected naming the file", "[plugin_loader]") {
  const std::string file = kMixed + "/libfixture_not_elf.so";
  const std::string error = load_error(file);
  CHECK(error.find(file + ": cannot load") == 0);
  CHECK(load_error(kMixed + "/libmissing.so").find("cannot load") != std::string::npos);
}

TEST_CASE("descriptor_problem accepts a valid descriptor and names each broken field",
          "[plugin_loader]") {
  CHECK(descriptor_problem(valid_descriptor()).empty());

  auto problem = [](void (*breaker)(LocomodPlugin&)) {
    LocomodPlugin p = valid_descriptor();
    breaker(p);
    return descriptor_problem(p);
  };
  CHECK(problem([](LocomodPlugin& p) { p.name = nullptr; }).rfind("name:", 0) == 0);
  CHECK(problem([](LocomodPlugin& p) { p.name = "has space"; }).rfind("name:", 0) == 0);
  CHECK(problem([](LocomodPlugin& p) { p.kind = "expert"; }).rfind("kind:", 0) == 0);
  CHECK(problem([](LocomodPlugin& p) { p.scene = ""; }).rfind("scene:", 0) == 0);
  CHECK(problem([](LocomodPlugin& p) { p.rollout_seconds = 0.0; }).rfind("rollout_seconds:", 0) == 0);
  CHECK(problem([](LocomodPlugin& p) { p.noise_sigma = NAN; }).rfind("noise_sigma:", 0) == 0);
  CHECK(problem([](LocomodPlugin& p) { p.inhibits = nullptr; }).rfind("inhibits:", 0) == 0);
  CHECK(problem([](LocomodPlugin& p) { p.inhibits = "posture,,obstacle"; }).rfind("inhibits:", 0) == 0);
  CHECK(problem([](LocomodPlugin& p) { p.inhibits = "posture,"; }).rfind("inhibits:", 0) == 0);
  CHECK(problem([](LocomodPlugin& p) { p.reward = nullptr; }).rfind("reward:", 0) == 0);
  CHECK(problem([](LocomodPlugin& p) { p.params = nullptr; }).rfind("params:", 0) == 0);
  CHECK(problem([](LocomodPlugin& p) { p.reward_terms = nullptr; }).rfind("reward_terms:", 0) == 0);
  CHECK(problem([](LocomodPlugin& p) { p.filter_step = nullptr; }).rfind("filter_step:", 0) == 0);
}

TEST_CASE("descriptor_problem rejects duplicate and non-finite parameters", "[plugin_loader]") {
  LocomodPlugin p = valid_descriptor();
  const LocomodParam twice[] = {{"a", 1.0, "doc"}, {"a", 2.0, "doc"}};
  p.params = twice;
  CHECK(descriptor_problem(p) == "params[1].name: duplicate 'a'");
  const LocomodParam infinite[] = {{"a", 1.0, "doc"}, {"b", INFINITY, "doc"}};
  p.params = infinite;
  CHECK(descriptor_problem(p) == "params[1] (b).value: not finite");
}

TEST_CASE("a base plugin needs no filter, but then declares no filter state", "[plugin_loader]") {
  LocomodPlugin p = valid_descriptor();
  p.kind = "base";
  p.filter_step = nullptr;
  CHECK(descriptor_problem(p).empty());
  p.filter_state_size = 8;
  CHECK(descriptor_problem(p).rfind("filter_state_size:", 0) == 0);
}
