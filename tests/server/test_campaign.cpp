#include <catch2/catch.hpp>

#include "core/weight_set_io.h"
#include "server/campaigns/campaign.h"

using namespace locomod;

namespace {
const PluginRegistry& plugins() {
  static const PluginRegistry r = PluginRegistry::load_default();
  return r;
}
const JobPaths kHome{{LOCOMOD_TEST_SOURCE_DIR}, false, ""};

nlohmann::json campaign(nlohmann::json steps) {
  return {{"format", "locomod.campaign"}, {"version", 1}, {"name", "t"}, {"steps", std::move(steps)}};
}
nlohmann::json short_job(const std::string& behaviour) {
  return {{"behaviour", behaviour}, {"iterations", 2}, {"rollouts", 2}, {"rollout_seconds", 0.5}};
}
Campaign parse(const nlohmann::json& j) {
  const DefinitionReader no_files = [](const std::string& path, JobPaths&) -> nlohmann::json {
    throw std::runtime_error("no such file: " + path);
  };
  const EvalLimits limits;
  return parse_campaign(j, "c.json", plugins(), kHome, no_files, &limits);
}
std::string problems_of(const nlohmann::json& j) {
  try {
    parse(j);
  } catch (const JobError& e) {
    std::string all;
    for (const std::string& p : e.problems()) all += p + "\n";
    return all;
  }
  return "";
}
}  // namespace

TEST_CASE("campaign steps come in an order where each follows the steps it uses") {
  const Campaign c = parse(campaign({{{"id", "module"}, {"job", short_job("obstacle")}, {"with", {{"base", "@base"}}}},
                                     {{"id", "base"}, {"job", short_job("base")}}}));
  REQUIRE(c.steps.size() == 2);
  CHECK(c.steps[0].id == "base");
  CHECK(c.steps[1].id == "module");
  CHECK(c.steps[1].after == std::vector<std::string>{"base"});
  CHECK(c.find("module") == &c.steps[1]);
  CHECK(c.find("nothing") == nullptr);
}

TEST_CASE("a resolved step has its with-fields and its references replaced by outputs") {
  const Campaign c = parse(campaign({{{"id", "base"}, {"job", short_job("base")}},
                                     {{"id", "m"}, {"job", short_job("obstacle")},
                                      {"with", {{"base", "@base"}, {"seed", 7}}}}}));
  const nlohmann::json job = resolve_step(*c.find("m"), [](const std::string& id) { return "output of " + id; });
  CHECK(job["base"] == "output of base");
  CHECK(job["seed"] == 7);
  CHECK(job["behaviour"] == "obstacle");
}

TEST_CASE("a job step passes on best_holdout when its job, with its with-fields, has held-out seeds") {
  nlohmann::json held = short_job("base");
  held["holdout"] = {{"seeds", {9001}}};
  const Campaign c = parse(campaign({{{"id", "plain"}, {"job", short_job("base")}},
                                     {{"id", "held"}, {"job", held}},
                                     {{"id", "added"}, {"job", short_job("base")}, {"with", {{"holdout", {{"seeds", {9001}}}}}}}}));
  CHECK(step_weights_kind(*c.find("plain")) == "best_mean");
  CHECK(step_weights_kind(*c.find("held")) == "best_holdout");
  CHECK(step_weights_kind(*c.find("added")) == "best_holdout");
}

TEST_CASE("a shared_world job passes on its latest weights, unless it has held-out seeds") {
  nlohmann::json shared = short_job("base"), both = short_job("base");
  shared["shared_world"] = true;
  both["shared_world"] = true;
  both["holdout"] = {{"seeds", {9001}}};
  const Campaign c = parse(campaign({{{"id", "shared"}, {"job", shared}}, {{"id", "both"}, {"job", both}}}));
  CHECK(step_weights_kind(*c.find("shared")) == "latest");
  CHECK(step_weights_kind(*c.find("both")) == "best_holdout");
}

TEST_CASE("campaign problems are all reported, each naming its field") {
  const std::string p = problems_of({{"format", "locomod.campaign"}, {"version", 2}, {"colour", 1}, {"description", {}},
                                     {"steps", {{{"id", "a"}, {"job", short_job("base")}},
                                                {{"id", "a"}, {"job", short_job("base")}},
                                                {{"id", "Bad Id"}, {"job", short_job("base")}},
                                                {{"id", "m"}, {"job", short_job("obstacle")}, {"with", {{"base", "@ghost"}}}},
                                                {{"id", "two"}, {"job", short_job("base")}, {"eval", nlohmann::json::object()}}}}});
  CHECK_THAT(p, Catch::Contains("field 'version'"));
  CHECK_THAT(p, Catch::Contains("field 'colour': unknown key"));
  CHECK_THAT(p, Catch::Contains("field 'description': expected a string"));  // a 500 on the server before
  CHECK_THAT(p, Catch::Contains("field 'steps[1].id': 'a' is also steps[0]"));
  CHECK_THAT(p, Catch::Contains("field 'steps[2].id'"));
  CHECK_THAT(p, Catch::Contains("field 'steps[3]': names no step 'ghost'"));
  CHECK_THAT(p, Catch::Contains("field 'steps[4]': expected exactly one of"));
}

TEST_CASE("a dependency cycle is refused") {
  const std::string p = problems_of(campaign({{{"id", "a"}, {"job", short_job("obstacle")}, {"with", {{"base", "@b"}}}},
                                              {{"id", "b"}, {"job", short_job("posture")}, {"with", {{"base", "@a"}}}}}));
  CHECK_THAT(p, Catch::Contains("dependency cycle"));
}

TEST_CASE("a job that will not parse once its inputs exist is refused before anything runs") {
  // The module's base comes from a step that learns a posture module, not a base.
  const std::string p = problems_of(campaign({{{"id", "p"}, {"job", short_job("posture")}},
                                              {{"id", "m"}, {"job", short_job("obstacle")}, {"with", {{"base", "@p"}}}}}));
  CHECK_THAT(p, Catch::Contains("steps[1] (m): field 'base': is a 'posture' weight set, not a base"));
  // A typo in a job's field is found too.
  nlohmann::json typo = short_job("base");
  typo["iteration"] = 3;
  CHECK_THAT(problems_of(campaign({{{"id", "b"}, {"job", typo}}})), Catch::Contains("field 'iteration': unknown key"));
}

TEST_CASE("a job file path that does not exist is named") {
  CHECK_THAT(problems_of(campaign({{{"id", "b"}, {"job", "missing.json"}}})),
             Catch::Contains("field 'steps[0].job': no such file: missing.json"));
}

TEST_CASE("a damped_gait step makes the module that damps its base's gait") {
  const Campaign c = parse(campaign({{{"id", "g"},
                                      {"damped_gait", {{"base", "weights/morf/base.json"}, {"damping", 0.7},
                                                       {"behaviour", "wall"}}}}}));
  const WeightSet w = derive_weights(c.steps[0], resolve_step(c.steps[0], [](const std::string&) { return nullptr; }));
  CHECK(w.behaviour == "wall");
  CHECK(w.weights.size() == 60);
  CHECK_THAT(problems_of(campaign({{{"id", "g"}, {"damped_gait", {{"base", "weights/morf/base.json"}, {"damping", 2},
                                                                   {"behaviour", "wall"}}}}})),
             Catch::Contains("field 'steps[0].damped_gait.damping'"));
}

TEST_CASE("a damped_gait step's offset moves the joint groups it names, and must be numbers") {
  const auto step = [](const nlohmann::json& offset) {
    return campaign({{{"id", "g"},
                      {"damped_gait", {{"base", "weights/morf/base.json"}, {"damping", 0.7}, {"behaviour", "wall"},
                                       {"offset", offset}}}}});
  };
  const auto derived = [&](const nlohmann::json& offset) {
    const Campaign c = parse(step(offset));
    return derive_weights(c.steps[0], resolve_step(c.steps[0], [](const std::string&) { return nullptr; }));
  };
  const WeightSet plain = derived(nlohmann::json::object()), moved = derived({{"CF", 0.02}});
  for (size_t k = 0; k < plain.weights.size(); ++k)
    CHECK(moved.weights[k] == (k / 20 == 1 ? plain.weights[k] + 0.02 : plain.weights[k]));
  CHECK_THAT(problems_of(step({{"CF", "wide"}})), Catch::Contains("field 'steps[0].damped_gait.offset'"));
  CHECK_THROWS_WITH(derived({{"knee", 0.1}}), Catch::Contains("'knee' is not a joint group of the base (BC, CF, FT)"));
}

TEST_CASE("a shifted_gait step makes a base that later steps learn on") {
  const nlohmann::json wide = {{"id", "wide"},
                               {"shifted_gait", {{"base", "weights/morf/base-from-stance.json"},
                                                 {"offset", {{"BC", 0.03}, {"CF", 0.02}, {"FT", -0.02}}}}}};
  const Campaign c = parse(campaign({wide, {{"id", "m"}, {"job", short_job("obstacle")}, {"with", {{"base", "@wide"}}}}}));
  const WeightSet w = derive_weights(c.steps[0], resolve_step(c.steps[0], [](const std::string&) { return nullptr; }));
  const WeightSet stance = read_weight_set(std::string(LOCOMOD_TEST_SOURCE_DIR) + "/weights/morf/base-from-stance.json");
  CHECK(w.behaviour == "base");
  REQUIRE(w.weights.size() == stance.weights.size());
  CHECK(w.weights[0] == stance.weights[0] + 0.03);
  CHECK(w.weights[59] == stance.weights[59] - 0.02);
  nlohmann::json no_offset = wide;
  no_offset["shifted_gait"].erase("offset");
  CHECK_THAT(problems_of(campaign({no_offset})), Catch::Contains("field 'steps[0].shifted_gait.offset'"));
  nlohmann::json damped = wide;
  damped["shifted_gait"]["damping"] = 0.5;
  CHECK_THAT(problems_of(campaign({damped})), Catch::Contains("steps[0].shifted_gait.damping"));
  CHECK_THAT(problems_of(campaign({{{"id", "w"}, {"shifted_gait", wide["shifted_gait"]}, {"damped_gait", {}}}})),
             Catch::Contains("exactly one of"));
}

TEST_CASE("the shipped campaigns parse") {
  for (const char* robot : {"morf", "quad", "hexa"}) {
    const Campaign c = read_campaign_file(std::string(LOCOMOD_TEST_SOURCE_DIR) + "/jobs/" + robot + "/campaign.json", plugins());
    CHECK(c.name == robot);
    CHECK(c.steps.size() >= 4);
  }
  const Campaign wide =
      read_campaign_file(std::string(LOCOMOD_TEST_SOURCE_DIR) + "/jobs/morf/campaign-wide-stance.json", plugins());
  const CampaignStep* pipe = wide.find("pipe");
  REQUIRE(pipe);
  CHECK(pipe->after == std::vector<std::string>{"base-wide", "direction", "obstacle", "pipe-entry", "posture"});
}
