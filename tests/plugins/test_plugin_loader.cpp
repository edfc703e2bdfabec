#include "core/plugin_loader.h"

#include <catch2/catch.hpp>

#include <string>

using locomod::descriptor_problem;
using locomod::PluginLibrary;
using locomod::PluginLoadError;

namespace {

const std::string kMixed = LOCOMOD_TEST_FIXTURE_DIR "/mixed";
const std::string kCompat = LOCOMOD_TEST_FIXTURE_DIR "/compat";

std::string load_error(const std::string& file) {
  try {
    PluginLibrary::open(file);
  } catch (const PluginLoadError& e) {
    return e.what();
  }
  return "";
}

void filter_stub(void*, const LocomodRobot*, const LocomodSensorFrame*, double, double*) {}

// A descriptor the loader accepts; each check below breaks one field of a copy.
LocomodPlugin valid_descriptor() {
  LocomodPlugin p{};
  p.abi_version = LOCOMOD_PLUGIN_ABI_VERSION;
  p.struct_size = sizeof(LocomodPlugin);
  p.name = "probe";
  p.filter_step = filter_stub;
  return p;
}

}  // namespace

TEST_CASE("a well-formed fixture library opens and exposes its code", "[plugin_loader]") {
  const PluginLibrary library = PluginLibrary::open(kMixed + "/fixture/libfixture.so");
  CHECK(std::string(library.code().abi().name) == "fixture");
  CHECK(library.code().abi_version() == LOCOMOD_PLUGIN_ABI_VERSION);
  CHECK(library.code().abi().filter_step != nullptr);
  CHECK(library.code().abi().reward_term != nullptr);
  CHECK(library.file() == kMixed + "/fixture/libfixture.so");
}

TEST_CASE("a wrong ABI version is rejected naming the file and both versions", "[plugin_loader]") {
  const std::string file = kMixed + "/fixture_wrong_abi/libfixture_wrong_abi.so";
  const std::string error = load_error(file);
  CHECK(error.find(file) == 0);
  CHECK(error.find("abi_version") != std::string::npos);
  CHECK(error.find("ABI 99") != std::string::npos);
  CHECK(error.find("ABI " + std::to_string(LOCOMOD_PLUGIN_ABI_VERSION)) != std::string::npos);
}

TEST_CASE("a library built against ABI 4 (no struct_size, a reset that cannot refuse) still opens",
          "[plugin_loader]") {
  const PluginLibrary library = PluginLibrary::open(kCompat + "/fixture_abi4/libfixture_abi4.so");
  CHECK(library.code().abi_version() == 4);
  CHECK(std::string(library.code().abi().name) == "fixture_abi4");
  CHECK(library.code().has_filter_reset());
  CHECK(library.code().abi().filter_reset == nullptr);  // its reset has another type: reset() calls it
  CHECK(library.code().abi().filter_step != nullptr);
  CHECK(library.code().abi().reward_term != nullptr);
}

TEST_CASE("an ABI 5 descriptor shorter than the host's reads the fields it lacks as NULL", "[plugin_loader]") {
  const PluginLibrary library = PluginLibrary::open(kCompat + "/fixture_short/libfixture_short.so");
  CHECK(std::string(library.code().abi().name) == "fixture_short");
  CHECK(library.code().abi().filter_step != nullptr);
  CHECK(library.code().abi().reward_term == nullptr);  // past its struct_size, whatever follows in memory
}

TEST_CASE("a library of ABI 3 is told what ABI 4 moved into the manifest", "[plugin_loader]") {
  const std::string error = load_error(kMixed + "/fixture_old_abi/libfixture_old_abi.so");
  CHECK(error.find("built for ABI 3, this locomod speaks ABI 5 (and 4)") != std::string::npos);
  CHECK(error.find("manifest.json") != std::string::npos);
  CHECK(error.find("locomod_param()") != std::string::npos);
}

TEST_CASE("a library without the entry point is rejected naming file and symbol", "[plugin_loader]") {
  const std::string file = kMixed + "/fixture_no_entry/libfixture_no_entry.so";
  const std::string error = load_error(file);
  CHECK(error.find(file) == 0);
  CHECK(error.find("no entry point 'locomod_plugin_entry'") != std::string::npos);
}

TEST_CASE("a file that is no shared library is rejected naming the file", "[plugin_loader]") {
  const std::string file = kMixed + "/fixture_not_elf/libfixture_not_elf.so";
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
  CHECK(problem([](LocomodPlugin& p) { p.abi_version = 2; }).rfind("abi_version:", 0) == 0);
  CHECK(problem([](LocomodPlugin& p) { p.struct_size = 0; }).rfind("struct_size:", 0) == 0);
  CHECK(problem([](LocomodPlugin& p) { p.struct_size = 1u << 20; }).rfind("struct_size:", 0) == 0);
  CHECK(problem([](LocomodPlugin& p) { p.struct_size = sizeof(LocomodPlugin) + 64; }).empty());  // a newer plugin
  CHECK(problem([](LocomodPlugin& p) {
          p.filter_step = nullptr;
          p.filter_state_size = 8;
        }).rfind("filter_state_size:", 0) == 0);
}
