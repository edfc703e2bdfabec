// A training job: what a job file asks for, validated and resolved into everything a worker
// needs to run its rollouts.
#pragma once

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/plugin_registry.h"
#include "core/weight_set.h"
#include "sim/robot_config.h"
#include "sim/rollout_randomisation.h"

namespace locomod {

/// Every problem of a job file (or of a campaign, `kind`) at once: a server answers 400 listing
/// them all.
class JobError : public std::runtime_error {
 public:
  JobError(const std::string& origin, std::vector<std::string> problems, const std::string& kind = "job");
  const std::vector<std::string>& problems() const { return problems_; }

 private:
  std::vector<std::string> problems_;
};

/// Where the relative paths of a job file point, and whether they may leave those folders.
struct JobPaths {
  /// Searched in order. A job file: its folder, the working directory, LOCOMOD_HOME (as an eval
  /// plan). A submitted job: LOCOMOD_HOME only.
  std::vector<std::string> folders;
  /// A submitted job: relative paths that stay inside the kConfinedFolders of folders[0] (also
  /// after following links) and outside `hidden` (the server's data folder). A path that breaks
  /// this is answered as if it did not exist, so answers tell nothing about other files.
  bool confined = false;
  std::string hidden;
};

/// The folders of the tree a submitted job may read from.
inline const std::vector<std::string> kConfinedFolders = {"weights", "jobs", "environments"};

/// The file (with `want_folder`, the folder) a submitted request's relative path `p` names
/// under paths.folders[0], when it lies inside one of `roots` (folders of the tree such as
/// "weights" or "plans"), also after following links, and outside paths.hidden; "" when it
/// is absent or forbidden alike, so that an answer tells nothing about other files.
std::string confined_path(const std::string& p, const JobPaths& paths,
                          const std::vector<std::string>& roots = kConfinedFolders, bool want_folder = false);
/// A scene a request may name: a name from environments/, no path (workers on other hosts
/// resolve it in their own LOCOMOD_HOME).
bool is_scene_name(const std::string& s);
/// A robot a request may name: a robot under robots/ (letters, digits, '_', '-').
bool is_robot_name(const std::string& s);

/// Seeds on which every `every`-th iteration's mean candidate (the weights the iteration's
/// rollouts explore around) is scored apart from training, and the last iteration's always:
/// what a campaign keeps is then chosen by how it does off its training rollouts. A held-out
/// seed is a rollout's seed as an eval plan's seeds are, never one a training rollout uses.
struct HoldoutSet {
  std::vector<uint64_t> seeds;  // none: no held-out scoring
  int every = 1;
};

/// A validated job with its weight sets loaded: self-contained, so that it serialises to one
/// JSON document that any worker can run without the job's files.
struct TrainingJob {
  std::string name;              // for logs; defaults to the behaviour
  std::string behaviour;
  std::string kind;  // the behaviour's: "base" | "primitive" | "advanced"
  std::string robot = sim::kDefaultRobot;  // robot name, or (job files run locally) a robot file's path
  std::string scene;             // scene name or path
  std::map<std::string, double> scene_params;
  /// Scene parameters drawn anew for every rollout, uniformly from [lo, hi] (domain
  /// randomisation, e.g. of the start pose), so the learned gait must cope with all of them.
  std::map<std::string, std::pair<double, double>> scene_ranges;
  /// What else every rollout draws from its seed: start pose, friction, body mass and centre of
  /// mass, servo gains and latency (sim/rollout_randomisation.h). None by default.
  sim::RolloutRandomisation randomise;
  nlohmann::json param_overrides = nlohmann::json::object();  // the job's "params"
  std::vector<double> params;    // the plugin's parameter values, overrides applied
  WeightSet base;                // frozen base controller (module jobs)
  std::vector<WeightSet> modules;  // already-learned modules that stay active
  WeightSet initial;             // where the learned weight set starts
  /// The file each weight set was read from, by field ("base", "modules[0]", "initial"): what
  /// a relative path resolved to, for the log and job.json. Empty for weights given inline.
  std::map<std::string, std::string> sources;
  int iterations = 100;
  int rollouts = 8;
  double noise = 0;
  double decay = 0.995;
  double rollout_seconds = 0;
  uint64_t seed = 1;
  /// Joint groups whose weights PI^BB explores (names of the robot's joint_groups, all by
  /// default); the others keep their initial values.
  std::vector<std::string> learn;
  HoldoutSet holdout;
  /// Every candidate of an iteration meets the same world (scene draw, randomisation, start
  /// phase): common random numbers, so that PI^BB ranks the candidates by their weights rather
  /// than by their draws; the worlds still differ from one iteration to the next.
  bool shared_world = false;

  bool learns_base() const { return kind == "base"; }
  /// Whether iteration i's mean candidate is scored on the held-out seeds.
  bool holdout_due(int iteration) const;
  /// The seed of rollout k of iteration i: rollout_seed(seed, i, k), or k = 0 for every
  /// candidate with shared_world.
  uint64_t training_seed(int iteration, int k) const;
  /// The learned set holding `weights`: the behaviour, robot and joints of the initial set, the
  /// job's params, and (for a module) the base it was learned on. No provenance.
  WeightSet learned_set(const std::vector<double>& weights) const;
};

/// Validates a job file's JSON against the loaded plugins and loads its weight sets.
/// Throws JobError listing every bad field, each named.
TrainingJob parse_job(const nlohmann::json& j, const std::string& origin, const PluginRegistry& plugins,
                      const JobPaths& paths);
/// The weight set that stands for a job's result where another step or plan uses it
/// (a campaign's "@step", a plan's "job:<id>"), of a job file or resolved JSON: "best_holdout"
/// for a job with held-out seeds (chosen by how it does off its training rollouts); else
/// "latest" for a shared_world job (its iterations' means compare their worlds, not their
/// weights, so the best of them is the luckiest world); else "best_mean".
std::string kept_weight_set(const nlohmann::json& job);
/// The same for a parsed job.
std::string kept_weight_set(const TrainingJob& job);

/// Why the job's held-out seeds are not disjoint from its training seeds (rollout_seed(seed,
/// i, k) of every iteration i and rollout k), or "" when they are.
std::string holdout_overlap(const TrainingJob& job);

/// Reads and parses a job file; relative paths resolve against its folder, then LOCOMOD_HOME.
/// A non-empty `robot` (name or robot file) replaces the job's "robot".
TrainingJob read_job_file(const std::string& path, const PluginRegistry& plugins, const std::string& robot = "");

/// A weight set as a job field gives it (a path resolved like the job's, or a weight set inline),
/// for tools that build jobs (campaigns). Throws JobError naming `field`.
WeightSet read_weights_field(const nlohmann::json& value, const std::string& field, const std::string& origin,
                             const JobPaths& paths);

/// The resolved, self-contained form (weights inline) and back.
nlohmann::json to_json(const TrainingJob& job);
TrainingJob training_job_from_json(const nlohmann::json& j, const PluginRegistry& plugins);


}  // namespace locomod
