// locomod.train() and locomod.evaluate(): a job and a plan as `locomod train` and `locomod eval`
// run them, with progress told to a Python callback.
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <optional>

#include "python/bindings.h"
#include "python/shared_plugins.h"
#include "server/evaluation/plan_evaluation.h"
#include "server/execution/local_pool.h"
#include "server/execution/training_job.h"
#include "server/training/run_directory.h"
#include "server/training/training_loop.h"

namespace py = pybind11;

namespace locomod::python {
namespace {

using Progress = std::function<void(py::dict)>;

/// Writes the run folder (when there is one), keeps the curve and tells `progress` each iteration.
class PythonObserver : public TrainingObserver {
 public:
  PythonObserver(std::optional<RunDirectory>& dir, Progress progress) : dir_(dir), progress_(std::move(progress)) {}
  void iteration_done(const TrainingRun& run, const IterationRecord& r) override {
    if (dir_) dir_->iteration_done(run, r);
    curve.push_back(r.mean);
    if (!progress_) return;
    py::gil_scoped_acquire held;
    py::dict d;
    d["iteration"] = r.iteration;
    d["iterations"] = run.job().iterations;
    d["mean"] = r.mean;
    d["max"] = r.max;
    d["min"] = r.min;
    d["sigma"] = r.sigma;
    d["failures"] = r.failures;
    progress_(d);
  }
  std::vector<double> curve;

 private:
  std::optional<RunDirectory>& dir_;
  Progress progress_;
};

py::dict train(const std::string& job_file, const std::string& out, const std::string& robot, int workers,
               const Progress& progress) {
  const TrainingJob job = read_job_file(job_file, *shared_plugins(), robot);
  std::optional<RunDirectory> dir;
  if (!out.empty()) dir.emplace(out, job);
  PythonObserver observer(dir, progress);
  TrainingRun run(job.name, job);
  {
    py::gil_scoped_release free;
    LocalPool pool(shared_plugins(), workers);
    run_training(run, pool, observer);
  }
  py::dict result;
  result["name"] = job.name;
  result["curve"] = observer.curve;
  result["best_mean"] = run.best_mean();
  result["best_max"] = run.best_max();
  result["latest"] = run.latest();
  if (const std::optional<WeightSet> held = run.best_holdout()) result["best_holdout"] = *held;
  return result;
}

py::object evaluate(const std::string& plan_file, const std::string& out_given, const std::string& robot,
                    int workers) {
  const PlanFile file = read_plan_file(plan_file, robot, {});
  const std::string out = out_given.empty() ? "out/eval/" + file.plan.name : out_given;
  nlohmann::json report;
  {
    py::gil_scoped_release free;
    LocalPool pool(shared_plugins(), workers);
    report = evaluate_plan(file, out, pool, {}, [](const std::string&) {}, EvalLimits{}.recording_bytes).json;
  }
  py::dict result = to_python(report);
  result["out"] = out;
  return std::move(result);
}

}  // namespace

void bind_training(py::module_& m) {
  m.def("train", &train, py::arg("job"), py::arg("out") = "", py::arg("robot") = "", py::arg("workers") = 0,
        py::arg("progress") = Progress{},
        "Learns the job file's behaviour as `locomod train JOB` does (the same weights for the same seed).\n"
        "Returns {'name', 'curve' (mean reward per iteration), 'best_mean', 'best_max', 'latest'[, 'best_holdout']}\n"
        "as WeightSets; with `out` the run folder is written too. `progress(dict)` is called after each iteration.");
  m.def("evaluate", &evaluate, py::arg("plan"), py::arg("out") = "", py::arg("robot") = "", py::arg("workers") = 0,
        "Runs an evaluation plan as `locomod eval PLAN` does, writes its reports into `out` (default\n"
        "out/eval/<plan name>) and returns report.json's document, with 'out'.");
}

}  // namespace locomod::python
