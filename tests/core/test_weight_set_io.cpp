#include <catch2/catch.hpp>

#include <cmath>
#include <functional>

#include "core/weight_set_io.h"
#include "test_support.h"

using namespace locomod;
using locomod::test::require_error;

namespace {
WeightSet sample() {
  WeightSet w;
  w.behaviour = "obstacle";
  w.robot = "morf";
  w.joint_groups = {"BC", "CF", "FT"};
  for (int i = 0; i < 3 * kKernels; ++i) w.weights.push_back(std::sin(i + 0.1) / 3.0);
  w.params = {{"lpf_a3", 0.9}, {"w_slip", 0.25}};
  w.learned_on = "0123456789abcdef";
  w.provenance = {"job-17", 42, -3.25, 18446744073709551557ull, "0.1.0"};
  return w;
}

void check_equal(const WeightSet& a, const WeightSet& b) {
  CHECK(a.behaviour == b.behaviour);
  CHECK(a.robot == b.robot);
  CHECK(a.joint_groups == b.joint_groups);
  CHECK(a.kernels == b.kernels);
  CHECK(a.encoding == b.encoding);
  CHECK(a.weights == b.weights);
  CHECK(a.params == b.params);
  CHECK(a.learned_on == b.learned_on);
  CHECK(a.provenance.job == b.provenance.job);
  CHECK(a.provenance.iteration == b.provenance.iteration);
  CHECK(a.provenance.reward == b.provenance.reward);
  CHECK(a.provenance.seed == b.provenance.seed);
  CHECK(a.provenance.locomod_version == b.provenance.locomod_version);
}
}  // namespace

TEST_CASE("weight sets round-trip through JSON and files", "[weight_set_io]") {
  const WeightSet w = sample();
  const nlohmann::json j = to_json(w);
  CHECK(j["format"] == "locomod.weights");
  CHECK(j["version"] == 1);
  check_equal(weight_set_from_json(j, "memory"), w);
  WeightSet plain = sample();
  plain.params.clear();
  CHECK_FALSE(to_json(plain).contains("params"));  // hand-made and default-parameter sets stay short
  check_equal(weight_set_from_json(to_json(plain), "memory"), plain);

  const auto dir = test::scratch_dir("weight_set_io");
  const std::string path = (dir / "w.json").string();
  write_weight_set(path, w);
  write_weight_set(path, w);  // overwriting is fine
  check_equal(read_weight_set(path), w);
  CHECK(std::distance(std::filesystem::directory_iterator(dir), {}) == 1);  // no temp file left
}

TEST_CASE("the original's nine RL_job files import as 60 finite weights", "[weight_set_io]") {
  const std::filesystem::path dir = std::string(LOCOMOD_TEST_SHARED_DIR) + "/reference/weights";
  if (!std::filesystem::exists(dir)) {
    WARN("skipped: " << dir << " is absent");
    return;
  }
  const std::vector<std::pair<std::string, std::string>> files = {
      {"base", "base"},     {"direction", "direction"}, {"high", "high"}, {"low", "low"},   {"narrow", "narrow"},
      {"obstacle", "obstacle"}, {"pipe", "pipe"},       {"tilt", "tilt"}, {"wall", "wall"}};
  for (const auto& [file, behaviour] : files) {
    const std::string path = (dir / ("RL_job_" + file + ".json")).string();
    INFO(path);
    const WeightSet w = read_weight_set(path);
    CHECK(w.behaviour == behaviour);
    CHECK(w.encoding == "indirect");
    CHECK(w.provenance.iteration >= 0);
    double norm = 0;
    for (double x : w.weights) {
      CHECK(std::isfinite(x));
      norm += x * x;
    }
    CHECK(norm > 0);  // the base file's SensorParameterSet is all zero: the right set was taken
  }
  // Spot values of the base ParameterSet (first weight, reference/weights/RL_job_base.json).
  CHECK(read_weight_set((dir / "RL_job_base.json").string()).weights[0] == Approx(-0.006947361864590223));
}

TEST_CASE("broken weight files fail naming the file and the field", "[weight_set_io]") {
  const auto dir = test::scratch_dir("weight_set_io_broken");
  const nlohmann::json good = to_json(sample());
  auto write = [&](const std::string& name, const std::string& text) {
    const std::string p = (dir / name).string();
    test::write_text(p, text);
    return p;
  };
  auto with = [&](const std::function<void(nlohmann::json&)>& change) {
    nlohmann::json j = good;
    change(j);
    return j.dump();
  };
  const std::string bad_json = write("bad.json", "{\"format\": \"locomod.weights\", ");
  require_error([&] { read_weight_set(bad_json); }, {bad_json, "not valid JSON"});
  const std::string short_w = write("short.json", with([](auto& j) { j["weights"].erase(0); }));
  require_error([&] { read_weight_set(short_w); }, {short_w, "'weights'", "60", "59"});
  const std::string nan = write("nan.json", with([](auto& j) { j["weights"][7] = NAN; }));  // dumps as null
  require_error([&] { read_weight_set(nan); }, {nan, "'weights[7]'"});
  const std::string text = write("text.json", with([](auto& j) { j["weights"][3] = "x"; }));
  require_error([&] { read_weight_set(text); }, {text, "'weights[3]'"});
  const std::string missing = write("missing.json", with([](auto& j) { j.erase("behaviour"); }));
  require_error([&] { read_weight_set(missing); }, {missing, "'behaviour'", "missing"});
  const std::string version = write("version.json", with([](auto& j) { j["version"] = 2; }));
  require_error([&] { read_weight_set(version); }, {version, "'version'", "2"});
  const std::string format = write("format.json", with([](auto& j) { j["format"] = "other"; }));
  require_error([&] { read_weight_set(format); }, {format, "'format'"});
  const std::string odd = write("odd.json", with([](auto& j) { j.erase("joint_groups"); j["weights"].erase(0); }));
  require_error([&] { read_weight_set(odd); }, {odd, "'weights'", "59 weights", "20 per joint"});
  const std::string groups = write("groups.json", with([](auto& j) { j["joint_groups"] = {"BC", ""}; }));
  require_error([&] { read_weight_set(groups); }, {groups, "'joint_groups[1]'"});
  const std::string kernels = write("kernels.json", with([](auto& j) { j["kernels"] = 10; }));
  require_error([&] { read_weight_set(kernels); }, {kernels, "'kernels'"});
  const std::string params = write("params.json", with([](auto& j) { j["params"]["w_slip"] = "low"; }));
  require_error([&] { read_weight_set(params); }, {params, "'params.w_slip'"});
  const std::string huge = write("huge.json", with([](auto& j) { j["weights"][9] = 1e300; }));
  require_error([&] { read_weight_set(huge); }, {huge, "'weights[9]'", "[-1000, 1000]"});
  const std::string on = write("on.json", with([](auto& j) { j["learned_on"] = 3; }));
  require_error([&] { read_weight_set(on); }, {on, "'learned_on'"});
  const std::string prov = write("prov.json", with([](auto& j) { j["provenance"]["seed"] = -1; }));
  require_error([&] { read_weight_set(prov); }, {prov, "'provenance.seed'"});
  const std::string original = write("RL_job_pipe.json", R"({"ParameterSet": [], "checked": "indirect", "iteration": 3})");
  require_error([&] { read_weight_set(original); }, {original, "'SensorParameterSet'", "missing"});
  const std::string unknown = write("notes.json", R"({"ParameterSet": []})");
  require_error([&] { read_weight_set(unknown); }, {unknown, "'format'"});
  require_error([&] { read_weight_set((dir / "absent.json").string()); }, {"absent.json", "cannot open"});

  WeightSet w = sample();
  w.weights[5] = INFINITY;
  const std::string out = (dir / "inf.json").string();
  require_error([&] { write_weight_set(out, w); }, {out, "'weights[5]'"});
  CHECK_FALSE(std::filesystem::exists(out));
}

TEST_CASE("a set made before joint groups were recorded is read by its weight count", "[weight_set_io]") {
  nlohmann::json j = to_json(sample());
  j.erase("joint_groups");
  for (int i = 0; i < kKernels; ++i) j["weights"].push_back(0.0);  // legs of four joints
  const WeightSet w = weight_set_from_json(j, "memory");
  CHECK(w.joint_groups.empty());
  CHECK(w.weights.size() == 80);
}

TEST_CASE("stance_set puts every kernel of a joint group at its stance weight", "[weight_set_io]") {
  RobotLayout l;
  l.robot = "biped";
  l.joint_groups = {"hip", "knee"};
  l.stance = {0.1, -0.2};
  const WeightSet w = stance_set(l);
  CHECK(w.behaviour == "base");
  CHECK(w.robot == "biped");
  CHECK(w.joint_groups == l.joint_groups);
  REQUIRE(w.weights.size() == 2 * kKernels);
  CHECK(w.weights[kKernels - 1] == 0.1);
  CHECK(w.weights[kKernels] == -0.2);
  CHECK(layout_mismatch(w, l).empty());
}

TEST_CASE("layout_mismatch says why a set cannot drive a robot's legs", "[weight_set_io]") {
  RobotLayout morf_like;
  morf_like.robot = "hexapod";
  morf_like.joint_groups = {"BC", "CF", "FT"};
  CHECK(layout_mismatch(sample(), morf_like).empty());
  RobotLayout renamed = morf_like;
  renamed.joint_groups = {"hip", "knee", "ankle"};
  CHECK_THAT(layout_mismatch(sample(), renamed), Catch::Contains("[BC, CF, FT]") && Catch::Contains("[hip, knee, ankle]"));
  RobotLayout two = morf_like;
  two.joint_groups = {"BC", "CF"};
  WeightSet unnamed = sample();
  unnamed.joint_groups.clear();
  CHECK_THAT(layout_mismatch(unnamed, two), Catch::Contains("60 weights") && Catch::Contains("legs of 2 joints"));
  CHECK(layout_mismatch(unnamed, morf_like).empty());
}

TEST_CASE("a weight set's fingerprint names its weights, and only them", "[weight_set_io]") {
  const WeightSet a = sample();
  WeightSet b = a;
  b.behaviour = "posture";
  b.provenance = {};
  CHECK(weight_fingerprint(a) == weight_fingerprint(b));
  CHECK(weight_fingerprint(a).size() == 16);
  b.weights[59] = std::nextafter(b.weights[59], 1.0);
  CHECK(weight_fingerprint(a) != weight_fingerprint(b));
  WeightSet zeros;
  zeros.weights.assign(60, 0.0);
  CHECK(weight_fingerprint(zeros) == weight_fingerprint(zeros));
  // FNV-1a of the 60 zeros as nlohmann dumps them ("[0.0,0.0,...]"), computed independently: stable
  // across builds and machines, since module files record it and jobs check it later.
  CHECK(weight_fingerprint(zeros) == "64f3c8b12a2738fd");
}
