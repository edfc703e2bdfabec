#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/weight_set_io.h"
#include "evaluation_test_support.h"
#include "server/execution/rollout_task.h"
#include "server/execution/training_job.h"

using namespace locomod;

namespace {
const PluginRegistry& plugins() {
  static const PluginRegistry r = PluginRegistry::load_default();
  return r;
}
JobPaths home_paths(bool confined = false) { return {{LOCOMOD_TEST_SOURCE_DIR}, confined, ""}; }
std::vector<std::string> problems_of(const nlohmann::json& j, bool confined = false) {
  try {
    parse_job(j, "job.json", plugins(), home_paths(confined));
  } catch (const JobError& e) {
    return e.problems();
  }
  return {};
}
bool mentions(const std::vector<std::string>& problems, const std::string& field) {
  for (const std::string& p : problems)
    if (p.find("'" + field + "'") != std::string::npos) return true;
  return false;
}
}  // namespace

TEST_CASE("a job naming only the behaviour is complete, with the plugin's defaults") {
  const TrainingJob job = parse_job({{"behaviour", "base"}}, "job.json", plugins(), home_paths());
  const Behaviour& base = plugins().get("base");
  CHECK(job.robot == "morf");
  CHECK(job.iterations == 100);
  CHECK(job.rollouts == 8);
  CHECK(job.noise == base.noise_sigma);
  CHECK(job.rollout_seconds == base.rollout_seconds);
  CHECK(job.scene == base.scene);
  CHECK(job.params.size() == base.params.size());
  CHECK(job.learns_base());
}

TEST_CASE("a job on another robot starts from its stance, on its base, with its joints") {
  const TrainingJob base = parse_job({{"behaviour", "base"}, {"robot", "quad"}}, "job.json", plugins(), home_paths());
  CHECK(base.initial.robot == "quad");
  CHECK(base.initial.joint_groups == std::vector<std::string>{"BC", "CF", "FT"});
  REQUIRE(base.initial.weights.size() == 60);
  CHECK(base.initial.weights[0] == 0.0);
  CHECK(base.initial.weights[20] == 0.35);  // quad.json's stance weights
  CHECK(base.initial.weights[59] == -0.04);
  CHECK(base.learn == base.initial.joint_groups);
  const TrainingJob module = parse_job({{"behaviour", "posture"}, {"robot", "quad"}}, "job.json", plugins(), home_paths());
  CHECK(module.sources.at("base") == std::string(LOCOMOD_TEST_SOURCE_DIR) + "/weights/quad/base.json");
  CHECK(module.base.robot == "quad");
  CHECK(module.initial.weights == std::vector<double>(60, 0.0));
}

TEST_CASE("a job's robot must exist, be a name when submitted, and fit its weight sets") {
  CHECK_THAT(problems_of({{"behaviour", "base"}, {"robot", "nope"}})[0],
             Catch::Contains("'robot'") && Catch::Contains("nope.json"));
  CHECK_THAT(problems_of({{"behaviour", "base"}, {"robot", "../robots/morf.json"}}, true)[0],
             Catch::Contains("'robot'") && Catch::Contains("name of a robot"));
  CHECK(problems_of({{"behaviour", "posture"}, {"robot", "quad"}}, true).empty());  // as a server takes it
  const std::vector<std::string> p =
      problems_of({{"behaviour", "posture"}, {"robot", "quad"}, {"base", "weights/hexa/base.json"}});
  REQUIRE(p.size() == 1);
  CHECK_THAT(p[0], Catch::Contains("'base'") && Catch::Contains("robot 'hexa', not 'quad'"));
  CHECK_THAT(problems_of({{"behaviour", "base"}, {"robot", "quad"}, {"learn", {"hip"}}})[0],
             Catch::Contains("'learn'") && Catch::Contains("BC, CF, FT"));
}

TEST_CASE("every bad field of a job is reported at once, each by name") {
  const std::vector<std::string> p = problems_of({{"behaviour", "base"},
                                                  {"iterations", -3},
                                                  {"rollouts", "eight"},
                                                  {"noise", 1e9},
                                                  {"decay", 0},
                                                  {"colour", "red"},
                                                  {"params", {{"no_such_weight", 1}}}});
  CHECK(mentions(p, "iterations"));
  CHECK(mentions(p, "rollouts"));
  CHECK(mentions(p, "noise"));
  CHECK(mentions(p, "decay"));
  CHECK(mentions(p, "colour"));
  CHECK(mentions(p, "params"));
  CHECK(p.size() == 6);
}

TEST_CASE("scene ranges are lo-hi pairs, each bad one named, none also fixed in scene_params") {
  const TrainingJob job = parse_job({{"behaviour", "pipe"}, {"scene_ranges", {{"start_yaw", {-10, 10}}}}}, "job.json",
                                    plugins(), home_paths());
  REQUIRE(job.scene_ranges.count("start_yaw") == 1);
  CHECK(job.scene_ranges.at("start_yaw") == std::pair<double, double>(-10, 10));

  const std::vector<std::string> p = problems_of({{"behaviour", "pipe"},
                                                  {"scene_params", {{"start_y", 0.1}}},
                                                  {"scene_ranges",
                                                   {{"start_y", {-0.1, 0.1}},
                                                    {"start_yaw", {10, -10}},
                                                    {"approach", {0.1}},
                                                    {"friction", "low"}}}});
  CHECK(mentions(p, "scene_ranges.start_y"));
  CHECK(mentions(p, "scene_ranges.start_yaw"));
  CHECK(mentions(p, "scene_ranges.approach"));
  CHECK(mentions(p, "scene_ranges.friction"));
  CHECK(p.size() == 4);
  CHECK(mentions(problems_of({{"behaviour", "pipe"}, {"scene_ranges", {-1, 1}}}), "scene_ranges"));
}

TEST_CASE("a job's randomisation is read with its bounds, each bad field named with them") {
  const TrainingJob job = parse_job({{"behaviour", "pipe"},
                                     {"randomise",
                                      {{"start_xy_m", 0.05},
                                       {"start_yaw_deg", 10},
                                       {"friction_scale", {0.8, 1.2}},
                                       {"servo_latency_steps", {0, 2}}}}},
                                    "job.json", plugins(), home_paths());
  CHECK(job.randomise.start_xy_m == 0.05);
  CHECK(job.randomise.friction_scale == std::array<double, 2>{0.8, 1.2});
  CHECK(job.randomise.servo_latency_steps == std::array<int, 2>{0, 2});
  CHECK(job.randomise.mass_scale == std::array<double, 2>{1, 1});
  CHECK_FALSE(parse_job({{"behaviour", "pipe"}}, "job.json", plugins(), home_paths()).randomise.any());

  const std::vector<std::string> p = problems_of({{"behaviour", "pipe"},
                                                  {"randomise",
                                                   {{"start_xy_m", -0.1},
                                                    {"friction_scale", {1.2, 0.8}},
                                                    {"mass_scale", {0.9, 5}},
                                                    {"servo_latency_steps", {0, 1.5}},
                                                    {"gravity", 2}}}});
  CHECK(p.size() == 5);
  CHECK(mentions(p, "randomise.start_xy_m"));
  CHECK(mentions(p, "randomise.gravity"));
  CHECK(mentions(p, "randomise.servo_latency_steps"));
  bool bounds = false;
  for (const std::string& x : p)
    bounds |= x.find("'randomise.mass_scale': expected [lo, hi] with 0.5 <= lo <= hi <= 2") != std::string::npos;
  CHECK(bounds);
  CHECK(mentions(problems_of({{"behaviour", "pipe"}, {"randomise", {0.1}}}), "randomise"));
}

TEST_CASE("shared_world is read as a flag, kept through job.json, and named when it is not one") {
  const TrainingJob job = parse_job({{"behaviour", "pipe"}, {"shared_world", true}}, "job.json", plugins(), home_paths());
  CHECK(job.shared_world);
  CHECK(training_job_from_json(nlohmann::json::parse(to_json(job).dump()), plugins()).shared_world);
  const TrainingJob plain = parse_job({{"behaviour", "pipe"}}, "job.json", plugins(), home_paths());
  CHECK_FALSE(plain.shared_world);
  CHECK_FALSE(to_json(plain).contains("shared_world"));  // job.json of every other job as before
  CHECK(kept_weight_set(job) == "latest");
  CHECK(kept_weight_set(to_json(job)) == "latest");
  CHECK(kept_weight_set(plain) == "best_mean");
  const std::vector<std::string> p = problems_of({{"behaviour", "pipe"}, {"shared_world", 1}});
  REQUIRE(p.size() == 1);
  CHECK(p[0] == "field 'shared_world': expected true or false");
}

TEST_CASE("held-out seeds are a list or a range, each at most once, never a training seed") {
  const TrainingJob list = parse_job({{"behaviour", "base"}, {"iterations", 10}, {"holdout", {{"seeds", {5, 9}}}}},
                                     "job.json", plugins(), home_paths());
  CHECK(list.holdout.seeds == std::vector<uint64_t>{5, 9});
  CHECK(list.holdout.every == 1);
  const TrainingJob range = parse_job(
      {{"behaviour", "base"}, {"holdout", {{"seeds", {{"from", 9001}, {"count", 3}}}, {"every", 5}}}}, "job.json",
      plugins(), home_paths());
  CHECK(range.holdout.seeds == std::vector<uint64_t>{9001, 9002, 9003});
  CHECK(range.holdout.every == 5);

  CHECK(mentions(problems_of({{"behaviour", "base"}, {"holdout", {{"seeds", {1, 1}}}}}), "holdout.seeds"));
  CHECK(mentions(problems_of({{"behaviour", "base"}, {"holdout", {{"seeds", nlohmann::json::array()}}}}),
                 "holdout.seeds"));
  CHECK(mentions(problems_of({{"behaviour", "base"}, {"holdout", {{"seeds", {-1}}}}}), "holdout.seeds"));
  CHECK(mentions(problems_of({{"behaviour", "base"}, {"holdout", {{"every", 2}}}}), "holdout.seeds"));  // missing
  CHECK(mentions(problems_of({{"behaviour", "base"}, {"iterations", 10}, {"holdout", {{"seeds", {1}}, {"every", 11}}}}),
                 "holdout.every"));
  CHECK(mentions(problems_of({{"behaviour", "base"}, {"holdout", {{"seeds", {1}}, {"on", 1}}}}), "holdout.on"));
  const std::vector<std::string> overlap = problems_of(
      {{"behaviour", "base"}, {"seed", 4}, {"holdout", {{"seeds", {7, rollout_seed(4, 99, 7)}}}}});
  REQUIRE(overlap.size() == 1);
  CHECK_THAT(overlap[0], Catch::Contains("'holdout.seeds'") && Catch::Contains("rollout 7 of iteration 99"));
}

TEST_CASE("a job may learn only some joint groups, by default all three") {
  CHECK(parse_job({{"behaviour", "direction"}}, "job.json", plugins(), home_paths()).learn ==
        std::vector<std::string>{"BC", "CF", "FT"});
  const TrainingJob bc =
      parse_job({{"behaviour", "direction"}, {"learn", {"BC"}}}, "job.json", plugins(), home_paths());
  CHECK(bc.learn == std::vector<std::string>{"BC"});
  CHECK(training_job_from_json(nlohmann::json::parse(to_json(bc).dump()), plugins()).learn == bc.learn);
  for (const nlohmann::json& bad : {nlohmann::json::array(), nlohmann::json{"BC", "BC"}, nlohmann::json{"knee"},
                                    nlohmann::json("BC"), nlohmann::json{1}})
    CHECK(mentions(problems_of({{"behaviour", "direction"}, {"learn", bad}}), "learn"));
}

TEST_CASE("an unknown behaviour names the plugins that did load") {
  const std::vector<std::string> p = problems_of({{"behaviour", "moonwalk"}});
  REQUIRE(p.size() == 1);
  CHECK_THAT(p[0], Catch::Contains("moonwalk") && Catch::Contains("obstacle"));
}

TEST_CASE("a frozen module whose recorded parameters its plugin lacks is refused with the job") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("locomod_test_job_params_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  WeightSet posture = test::module_weights("posture");
  posture.params = {{"no_such_param", 2.0}};
  const std::string file = (dir / "posture.json").string();
  write_weight_set(file, posture);
  const std::vector<std::string> p = problems_of({{"behaviour", "obstacle"}, {"modules", {file}}});
  REQUIRE(p.size() == 1);
  CHECK_THAT(p[0], Catch::Contains("'modules[0]'") && Catch::Contains("posture.json: params.no_such_param"));
  fs::remove_all(dir);
}

TEST_CASE("a confined job reads only the tree's weights, jobs and environments, and tells nothing else") {
  namespace fs = std::filesystem;
  const std::string absent = "no file 'x' under the server tree's weights/, jobs/ or environments/";
  const auto only_problem = [](const nlohmann::json& j, const JobPaths& paths) {
    try {
      parse_job(j, "job.json", plugins(), paths);
    } catch (const JobError& e) {
      REQUIRE(e.problems().size() == 1);
      return e.problems()[0];
    }
    FAIL("accepted");
    return std::string();
  };
  const auto base_at = [&](const std::string& path, const JobPaths& paths) {
    std::string p = only_problem({{"behaviour", "obstacle"}, {"base", path}}, paths);
    const size_t quote = p.find("no file '");
    REQUIRE(quote != std::string::npos);
    return p.replace(quote + 9, p.find("' under") - quote - 9, "x");  // the path as given, then the same words
  };
  const JobPaths home = home_paths(true);
  // Existing or not, outside the allowed folders or not: the same answer.
  for (const char* path : {"/etc/passwd", "../../etc/passwd", "weights/../CMakeLists.txt", "CMakeLists.txt",
                                 "core/types.h", "weights/none.json", "./weights/morf/base.json", "weights"}) {
    INFO(path);
    CHECK_THAT(base_at(path, home), Catch::Contains("field 'base': " + absent));
  }
  CHECK(mentions(problems_of({{"behaviour", "base"}, {"initial", "weights/none.json"}}), "initial"));

  // A tree whose data folder (the database, other jobs' weights) and a link out live inside it.
  const fs::path tree = fs::temp_directory_path() / ("locomod_test_confined_" + std::to_string(::getpid()));
  fs::remove_all(tree);
  fs::create_directories(tree / "weights" / "data" / "weights" / "j1");
  fs::create_directories(tree / "environments");
  const std::string committed = std::string(LOCOMOD_TEST_SOURCE_DIR) + "/weights/morf/base.json";
  fs::copy_file(committed, tree / "weights" / "base.json");
  fs::copy_file(committed, tree / "weights" / "data" / "weights" / "j1" / "latest.json");
  fs::create_symlink(LOCOMOD_TEST_SOURCE_DIR "/weights/morf/base.json", tree / "environments" / "linked.json");
  const JobPaths own{{tree.string()}, true, (tree / "weights" / "data").string()};
  CHECK(parse_job({{"behaviour", "obstacle"}, {"base", "weights/base.json"}}, "job.json", plugins(), own)
            .base.behaviour == "base");
  CHECK_THAT(base_at("weights/data/weights/j1/latest.json", own), Catch::Contains(absent));
  CHECK_THAT(base_at("environments/linked.json", own), Catch::Contains(absent));
  // An error about a file it may read names it as the tree does, not by its absolute path.
  std::ofstream(tree / "weights" / "broken.json") << "{";
  const std::string broken = only_problem({{"behaviour", "obstacle"}, {"base", "weights/broken.json"}}, own);
  CHECK_THAT(broken, Catch::Contains("not valid JSON"));
  CHECK(broken.find(tree.string()) == std::string::npos);
  fs::remove_all(tree);
}

TEST_CASE("a job whose modules cannot run together is refused, each problem named") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("locomod_test_job_modules_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const WeightSet base = read_weight_set(std::string(LOCOMOD_TEST_SOURCE_DIR) + "/weights/morf/base.json");
  WeightSet posture = test::module_weights("posture");
  posture.learned_on = weight_fingerprint(base);
  const std::string on_base = (dir / "posture.json").string();
  write_weight_set(on_base, posture);

  // Twice the same module: every rollout failed on the taken name, the job ended 'done' with 0.
  std::vector<std::string> p = problems_of({{"behaviour", "obstacle"}, {"modules", {on_base, on_base}}});
  REQUIRE(p.size() == 1);
  CHECK_THAT(p[0], Catch::Contains("'modules[1]'") && Catch::Contains("a second 'posture' module") &&
                       Catch::Contains("modules[0]"));
  p = problems_of({{"behaviour", "obstacle"}, {"modules", std::vector<std::string>(2000, on_base)}});
  REQUIRE(p.size() == 1);
  CHECK_THAT(p[0], Catch::Contains("'modules'") && Catch::Contains("at most"));

  // The one problem of a job with `module` as its only frozen module.
  const auto module_problem = [&](const WeightSet& module) {
    const std::string file = (dir / "module.json").string();
    write_weight_set(file, module);
    const std::vector<std::string> all = problems_of({{"behaviour", "obstacle"}, {"modules", {file}}});
    REQUIRE(all.size() == 1);
    CHECK_THAT(all[0], Catch::Contains("'modules[0]'"));
    return all[0];
  };
  WeightSet elsewhere = posture;
  WeightSet other_base = base;
  other_base.weights[0] += 0.01;
  elsewhere.learned_on = weight_fingerprint(other_base);
  CHECK_THAT(module_problem(elsewhere), Catch::Contains("learned on another base"));
  WeightSet hexapod = posture;
  hexapod.robot = "other";
  CHECK_THAT(module_problem(hexapod), Catch::Contains("robot 'other'"));

  WeightSet foreign_base = base;
  foreign_base.robot = "other";
  write_weight_set((dir / "base.json").string(), foreign_base);
  CHECK(mentions(problems_of({{"behaviour", "obstacle"}, {"base", (dir / "base.json").string()}}), "base"));

  // The same module with the base it was learned on: accepted.
  CHECK(problems_of({{"behaviour", "obstacle"}, {"modules", {on_base}}}).empty());
  fs::remove_all(dir);
}

TEST_CASE("parameters and names a job cannot run with are refused at parsing") {
  // 1e308 is finite, but the reward overflows: every rollout failed and the job ended empty.
  CHECK(mentions(problems_of({{"behaviour", "base"}, {"params", {{"w_slip", 1e308}, {"w_distance", 1e308}}}}), "params"));
  CHECK(mentions(problems_of({{"behaviour", "base"}, {"name", std::string(201, 'n')}}), "name"));
  CHECK(problems_of({{"behaviour", "base"}, {"name", std::string(200, 'n')}}).empty());
}

TEST_CASE("a job's relative paths are looked up in its folders in order, the first match winning") {
  namespace fs = std::filesystem;
  const fs::path near = fs::temp_directory_path() / ("locomod_test_job_paths_" + std::to_string(::getpid()));
  fs::remove_all(near);
  fs::create_directories(near / "weights" / "morf");
  const JobPaths paths{{near.string(), LOCOMOD_TEST_SOURCE_DIR}, false, ""};
  const nlohmann::json j = {{"behaviour", "obstacle"}};  // base defaults to weights/morf/base.json
  const WeightSet committed = read_weight_set(std::string(LOCOMOD_TEST_SOURCE_DIR) + "/weights/morf/base.json");
  const TrainingJob from_home = parse_job(j, "job.json", plugins(), paths);
  CHECK(from_home.base.weights == committed.weights);  // only the later folder has it
  CHECK(from_home.sources.at("base") == std::string(LOCOMOD_TEST_SOURCE_DIR) + "/weights/morf/base.json");

  WeightSet mine = committed;
  mine.weights[0] = 0.5;
  write_weight_set((near / "weights" / "morf" / "base.json").string(), mine);
  const TrainingJob from_near = parse_job(j, "job.json", plugins(), paths);
  CHECK(from_near.base.weights == mine.weights);
  CHECK(from_near.sources.at("base") == (near / "weights" / "morf" / "base.json").string());
  fs::remove_all(near);
}

TEST_CASE("the resolved job is self-contained and reads back identically") {
  TrainingJob job = parse_job({{"behaviour", "obstacle"},
                               {"seed", 7},
                               {"params", {{"w_slip", 0.25}}},
                               {"scene_ranges", {{"plate_height", {0.03, 0.05}}}},
                               {"randomise", {{"start_yaw_deg", 5}, {"servo_gain_scale", {0.9, 1.1}}}},
                               {"holdout", {{"seeds", {11, 12}}, {"every", 4}}}},
                              "job.json", plugins(), home_paths());
  job.initial.weights[3] = 0.125;
  const TrainingJob back = training_job_from_json(nlohmann::json::parse(to_json(job).dump()), plugins());
  CHECK(back.seed == 7);
  REQUIRE(job.sources.count("base") == 1);
  CHECK(back.sources == job.sources);
  CHECK(back.params == job.params);
  CHECK(back.scene_ranges == job.scene_ranges);
  CHECK(back.randomise == job.randomise);
  CHECK(back.holdout.seeds == job.holdout.seeds);
  CHECK(back.holdout.every == 4);
  CHECK(back.initial.weights == job.initial.weights);
  CHECK(to_json(back) == to_json(job));
  // Jobs without them say nothing of either: their job.json stays as it was.
  const nlohmann::json plain = to_json(parse_job({{"behaviour", "base"}}, "job.json", plugins(), home_paths()));
  CHECK_FALSE(plain.contains("randomise"));
  CHECK_FALSE(plain.contains("holdout"));
}

TEST_CASE("every committed job file parses, and its weights are committed under its name") {
  namespace fs = std::filesystem;
  const fs::path home = LOCOMOD_TEST_SOURCE_DIR;
  int jobs = 0;
  for (const auto& entry : fs::directory_iterator(home / "jobs" / "morf")) {
    const nlohmann::json j = nlohmann::json::parse(std::ifstream(entry.path()));
    const std::string format = j.value("format", "");
    if (format == "locomod.weights" || format == "locomod.campaign") continue;  // a starting point, the chain
    INFO(entry.path());
    const TrainingJob job = read_job_file(entry.path().string(), plugins());
    CHECK(job.name == entry.path().stem().string());
    // jobs/morf/campaign.json's step `name` makes weights/morf/<name>.json (the set kept_weight_set names).
    const fs::path weights = home / "weights" / "morf" / (job.name + ".json");
    REQUIRE(fs::exists(weights));
    const nlohmann::json w = nlohmann::json::parse(std::ifstream(weights));
    CHECK(w.at("behaviour") == job.behaviour);
    CHECK(w.at("provenance").at("job") == job.name);
    CHECK(w.value("params", nlohmann::json::object()) == job.param_overrides);  // made by this job as it is
    ++jobs;
  }
  CHECK(jobs >= 12);
}

TEST_CASE("a job's weight fields take a weight set inline as well as a path") {
  const nlohmann::json base = to_json(read_weight_set(std::string(LOCOMOD_TEST_SOURCE_DIR) + "/weights/morf/base.json"));
  const TrainingJob job = parse_job({{"behaviour", "obstacle"}, {"base", base}}, "job.json", plugins(), home_paths(true));
  CHECK(job.base.weights == base["weights"].get<std::vector<double>>());
  CHECK(job.sources.at("base") == "inline weight set of job 'base'");
  CHECK(mentions(problems_of({{"behaviour", "obstacle"}, {"base", 3}}), "base"));
  nlohmann::json broken = base;
  broken.erase("weights");
  CHECK(mentions(problems_of({{"behaviour", "obstacle"}, {"modules", {broken}}}), "modules[0]"));
}

TEST_CASE("confined_path reads only inside the roots given, files or folders, and scene and robot names have no path") {
  const JobPaths paths = home_paths(true);
  CHECK(confined_path("weights/morf/base.json", paths) != "");
  CHECK(confined_path("plans/obstacle_height.json", paths) == "");  // not a root by default
  const std::vector<std::string> plans = {"plans"};
  CHECK(confined_path("plans/obstacle_height.json", paths, plans) != "");
  CHECK(confined_path("docs/server.md", paths, plans) == "");
  CHECK(confined_path("plans/../server.md", paths, plans) == "");
  CHECK(confined_path("plans", paths, plans, true) == "");  // the root itself is no entry of it
  CHECK(confined_path("weights/morf", paths, kConfinedFolders, true) != "");
  CHECK(confined_path("weights/morf", paths) == "");  // a folder is not a file
  CHECK(confined_path("/etc/passwd", paths) == "");
  const JobPaths hiding{{LOCOMOD_TEST_SOURCE_DIR}, true, std::string(LOCOMOD_TEST_SOURCE_DIR) + "/weights/morf"};
  CHECK(confined_path("weights/morf/base.json", hiding) == "");

  CHECK(is_scene_name("obstacle"));
  CHECK_FALSE(is_scene_name("environments/obstacle.json"));
  CHECK_FALSE(is_scene_name(".."));
  CHECK_FALSE(is_scene_name(""));
  CHECK(is_robot_name("morf"));
  CHECK(is_robot_name("quad_2-b"));
  CHECK_FALSE(is_robot_name("robots/morf.json"));
  CHECK_FALSE(is_robot_name(std::string(65, 'a')));
}
