// The experiments of `objik run` (CONTRACT.md, issue 5): the Experiment
// interface a driver implements, what a run writes into (ResultSink), the
// registry `objik run NAME | all` looks names up in, and the runner that
// turns a sink into EXPERIMENT.csv + EXPERIMENT.summary.json + REPORT.md.
//
// A driver is a class with Name(), DefaultTrials() and Run(); Run() loads
// its world with config.LoadWorld(), steps it with sink->Step(&stepper)
// (which records the StepTiming samples behind step_us_p50, physics_us_p50
// and ik_us_p50), adds CSV rows and sets its metrics. It is plugged in by
// one line in ExperimentRegistry::BuiltIn() (experiment_registry.cc).
#ifndef OBJIK_EXP_EXPERIMENT_H_
#define OBJIK_EXP_EXPERIMENT_H_

#include <cstdint>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "objik/exp/results_io.h"
#include "objik/sim/stepper.h"
#include "objik/sim/world.h"

namespace objik::exp {

// The experiment names of CONTRACT.md, in the order `objik run all` runs
// them.
const std::vector<std::string>& SuiteOrder();

// The values of `--mode` and `--method` (CONTRACT.md), without "all".
const std::vector<std::string>& ModeNames();
const std::vector<std::string>& MethodNames();

// The options of one run (`objik run` flags), resolved.
struct RunConfig {
  std::string experiment;                  // name, or "all" for the runner
  std::string scene;                       // MJCF file (--scene)
  std::int64_t seed = 1;                   // --seed
  int trials = 0;                          // --trials; 0 = DefaultTrials()
  std::string out_dir = "results/latest";  // --out
  std::string mode = "kinematic";          // kinematic | dynamic
  std::string method = "analytic";         // analytic | ccd | fabrik | dls
  bool progress = false;  // show progress (the CLI: stderr is a terminal)
  // --mode was given; without it an experiment may run in its own default
  // mode (catch: dynamic, the mode of issue 6's targets).
  bool mode_given = false;
  // What the catcher sees (catch; CONTRACT.md): position noise σ per axis
  // [mm], sampling rate [Hz] (0 = every physics step), delivery delay [ms].
  double obs_noise_mm = 0;
  double obs_rate_hz = 0;
  double latency_ms = 0;
  // --air-drag: the scene filled with air (sim::WorldOptions::air_drag).
  bool air_drag = false;

  // mode as the simulation's drive mode.
  sim::DriveMode drive_mode() const;
  // Loads `scene` into a fresh world in `drive_mode()`. Throws
  // sim::SceneError (naming the file) when it does not load, has no
  // character, or has no object with grip sites.
  std::unique_ptr<sim::World> LoadWorld() const;
};

// Checks that `world` (loaded from `path`) can host an experiment: at least
// one character and one object with grip sites. Throws sim::SceneError
// "scene 'PATH': ..." otherwise.
void CheckExperimentWorld(sim::World& world, const std::string& path);

// What a run produces; the runner writes it out once Run() returns.
class ResultSink {
 public:
  // A sink for `experiment`; progress lines go to `err` when `progress`.
  ResultSink(std::string experiment, std::ostream* err, bool progress);

  // Adds a CSV: "" is EXPERIMENT.csv (one row per trial or sample), any
  // other name EXPERIMENT_NAME.csv. Throws std::invalid_argument if it
  // already exists. The pointer stays valid for the sink's life.
  CsvTable* AddTable(std::vector<std::string> header,
                     const std::string& name = "");
  // Sets a metric of the summary (first set fixes its place in the order).
  void SetMetric(const std::string& key, double value);
  // Sets a config entry beyond mode, method and scene (e.g. "speed_mps").
  void SetConfig(const std::string& key, Value value);
  // Records one step's timing (for the *_us_p50 metrics).
  void AddTiming(const sim::StepTiming& timing);
  // Steps `stepper` once and records its timing.
  void Step(sim::Stepper* stepper);
  // Asks the report step for a plot of one of the tables.
  void AddPlot(PlotSpec plot);
  // Reports that `done` of `total` trials (or steps) are done.
  void ReportProgress(std::int64_t done, std::int64_t total);

  // The experiment's name.
  const std::string& experiment() const { return experiment_; }
  // The tables, in the order added (name, table).
  const std::vector<std::pair<std::string, std::unique_ptr<CsvTable>>>& tables()
      const {
    return tables_;
  }
  // The metrics set by the driver.
  const OrderedMap<double>& metrics() const { return metrics_; }
  // The extra config entries.
  const OrderedMap<Value>& config() const { return config_; }
  // The recorded step timings.
  const std::vector<sim::StepTiming>& timings() const { return timings_; }
  // The plots asked for.
  const std::vector<PlotSpec>& plots() const { return plots_; }

 private:
  std::string experiment_;
  std::ostream* err_;
  bool progress_enabled_;
  std::unique_ptr<Progress> progress_;
  std::vector<std::pair<std::string, std::unique_ptr<CsvTable>>> tables_;
  OrderedMap<double> metrics_;
  OrderedMap<Value> config_;
  std::vector<sim::StepTiming> timings_;
  std::vector<PlotSpec> plots_;
};

// One experiment driver (reach, jitter, ...).
class Experiment {
 public:
  virtual ~Experiment() = default;
  // The name `objik run NAME` uses; also the file stem of its outputs.
  virtual std::string Name() const = 0;
  // Trials when --trials is not given (sized so `objik run all` takes a few
  // minutes on 2 cores).
  virtual int DefaultTrials() const = 0;
  // Runs config.trials trials, filling `sink`. Set-up problems throw
  // (sim::SceneError, std::runtime_error) with a one-line message.
  virtual void Run(const RunConfig& config, ResultSink* sink) const = 0;
};

// The experiments `objik run` knows, by name.
class ExperimentRegistry {
 public:
  // The registry of the built-in drivers (experiment_registry.cc).
  static const ExperimentRegistry& BuiltIn();

  // Adds an experiment. Throws std::invalid_argument on an empty or
  // repeated name.
  void Add(std::unique_ptr<Experiment> experiment);
  // The experiment called `name`, or nullptr.
  const Experiment* Find(const std::string& name) const;
  // Every registered experiment: those of SuiteOrder() first, in that
  // order, then the others in the order they were added.
  std::vector<const Experiment*> Suite() const;

 private:
  std::vector<std::unique_ptr<Experiment>> experiments_;
};

// The common metrics of every run from its step timings: step_us_p50,
// physics_us_p50, ik_us_p50 (NaN when there are none).
void SetTimingMetrics(const std::vector<sim::StepTiming>& timings,
                      OrderedMap<double>* metrics);

// Writes the outputs of a finished run into config.out_dir: every table
// (EXPERIMENT.csv, EXPERIMENT_NAME.csv), EXPERIMENT.gp when plots were
// asked for, and EXPERIMENT.summary.json (config: mode, method, scene (made
// relative to `source_dir` when inside it), then the sink's extras;
// metrics: the sink's, then the timing metrics). Returns the summary.
Summary WriteRunOutputs(const RunConfig& config, const ResultSink& sink,
                        const std::string& commit,
                        const std::string& source_dir);

// What `objik run` does: checks the scene (CheckExperimentWorld), runs
// `config.experiment` (or, for "all", the registry's Suite()), writes each
// run's outputs and then the report (WriteReport). Prints one line per run
// on `out`. Returns the exit code: 1 with a one-line message on `err` for
// an experiment that is not implemented, 2 for an unknown name. Throws
// what the scene set-up or a driver throws.
int RunExperiments(const ExperimentRegistry& registry, const RunConfig& config,
                   const std::string& source_dir, std::ostream& out,
                   std::ostream& err);

}  // namespace objik::exp

#endif  // OBJIK_EXP_EXPERIMENT_H_
