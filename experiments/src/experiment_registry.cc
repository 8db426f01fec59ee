// The experiment registry, RunConfig and ResultSink (experiment.h).
#include <algorithm>
#include <stdexcept>

#include "catch_experiment.h"
#include "ik_experiments.h"
#include "objik/exp/experiment.h"
#include "objik/exp/metrics.h"
#include "objik/exp/scenario.h"
#include "objik/sim/errors.h"

namespace objik::exp {

// ---------------------------------------------------------------------------
// The built-in drivers. To plug one in, declare its factory (e.g. in
// experiments/src/drivers.h) and add it here, e.g.
//   registry->Add(MakeReachExperiment());
// (objik_cli is a static library: self-registering globals in a driver's
// file would be dropped by the linker, so the list is explicit.)
const ExperimentRegistry& ExperimentRegistry::BuiltIn() {
  static const ExperimentRegistry* const registry = [] {
    auto* built_in = new ExperimentRegistry;
    built_in->Add(MakeReachExperiment());
    built_in->Add(MakeJitterExperiment());
    built_in->Add(MakeTrackExperiment());
    built_in->Add(MakeDemoExperiment());
    built_in->Add(MakeCatchExperiment());
    return built_in;
  }();
  return *registry;
}

const std::vector<std::string>& SuiteOrder() {
  static const std::vector<std::string> order = {"reach", "jitter", "track",
                                                 "catch", "demo"};
  return order;
}

const std::vector<std::string>& ModeNames() {
  static const std::vector<std::string> names = {"kinematic", "dynamic"};
  return names;
}

const std::vector<std::string>& MethodNames() {
  static const std::vector<std::string> names = {"analytic", "ccd", "fabrik",
                                                 "dls"};
  return names;
}

void ExperimentRegistry::Add(std::unique_ptr<Experiment> experiment) {
  if (experiment == nullptr || experiment->Name().empty()) {
    throw std::invalid_argument(
        "experiment registry: an experiment needs a name");
  }
  if (Find(experiment->Name()) != nullptr) {
    throw std::invalid_argument("experiment registry: '" + experiment->Name() +
                                "' is registered twice");
  }
  experiments_.push_back(std::move(experiment));
}

const Experiment* ExperimentRegistry::Find(const std::string& name) const {
  for (const auto& experiment : experiments_) {
    if (experiment->Name() == name) return experiment.get();
  }
  return nullptr;
}

std::vector<const Experiment*> ExperimentRegistry::Suite() const {
  std::vector<const Experiment*> suite;
  for (const std::string& name : SuiteOrder()) {
    if (const Experiment* experiment = Find(name)) suite.push_back(experiment);
  }
  for (const auto& experiment : experiments_) {
    if (std::find(suite.begin(), suite.end(), experiment.get()) ==
        suite.end()) {
      suite.push_back(experiment.get());
    }
  }
  return suite;
}

// ---------------------------------------------------------------------------
// RunConfig.

sim::DriveMode RunConfig::drive_mode() const {
  if (mode == "kinematic") return sim::DriveMode::kKinematic;
  if (mode == "dynamic") return sim::DriveMode::kDynamic;
  throw std::invalid_argument("--mode '" + mode +
                              "': expected kinematic or dynamic");
}

std::unique_ptr<sim::World> RunConfig::LoadWorld() const {
  sim::WorldOptions options;
  options.mode = drive_mode();
  options.air_drag = air_drag;
  std::unique_ptr<sim::World> world = sim::World::Load(scene, options);
  CheckExperimentWorld(*world, scene);
  return world;
}

void CheckExperimentWorld(sim::World& world, const std::string& path) {
  if (world.characters().empty()) {
    throw sim::SceneError("scene '" + path +
                          "': no character (a child of the world body with at "
                          "least " +
                          std::to_string(sim::kMinCharacterBodies) +
                          " bodies and no grip site); an experiment needs one");
  }
  if (world.objects().empty()) {
    throw sim::SceneError("scene '" + path +
                          "': no object (a body with <site name=\"grip...\">); "
                          "an experiment needs at least one");
  }
}

// ---------------------------------------------------------------------------
// ResultSink.

ResultSink::ResultSink(std::string experiment, std::ostream* err, bool progress)
    : experiment_(std::move(experiment)),
      err_(err),
      progress_enabled_(progress) {}

CsvTable* ResultSink::AddTable(std::vector<std::string> header,
                               const std::string& name) {
  for (const auto& [existing, table] : tables_) {
    if (existing == name) {
      throw std::invalid_argument(experiment_ + ": table '" + name +
                                  "' added twice");
    }
  }
  tables_.emplace_back(name, std::make_unique<CsvTable>(std::move(header)));
  return tables_.back().second.get();
}

void ResultSink::SetMetric(const std::string& key, double value) {
  metrics_.Set(key, value);
}

void ResultSink::SetConfig(const std::string& key, Value value) {
  config_.Set(key, std::move(value));
}

void ResultSink::AddTiming(const sim::StepTiming& timing) {
  timings_.push_back(timing);
}

void ResultSink::Step(sim::Stepper* stepper) {
  stepper->Step();
  timings_.push_back(stepper->timing());
}

void ResultSink::AddPlot(PlotSpec plot) { plots_.push_back(std::move(plot)); }

void ResultSink::ReportProgress(std::int64_t done, std::int64_t total) {
  if (!progress_enabled_) return;
  if (progress_ == nullptr) {
    progress_ = std::make_unique<Progress>("objik run " + experiment_, total,
                                           err_, true);
  }
  progress_->Update(done);
  if (done >= total) progress_->Finish();
}

void SetTimingMetrics(const std::vector<sim::StepTiming>& timings,
                      OrderedMap<double>* metrics) {
  std::vector<double> step, physics, ik, kinematics;
  for (const sim::StepTiming& timing : timings) {
    step.push_back(timing.total_us);
    physics.push_back(timing.physics_us);
    ik.push_back(timing.ik_us);
    kinematics.push_back(timing.kinematics_us);
  }
  metrics->Set("step_us_p50", Percentile(step, 50));
  metrics->Set("physics_us_p50", Percentile(physics, 50));
  metrics->Set("ik_us_p50", Percentile(ik, 50));
  metrics->Set("kinematics_us_p50", Percentile(kinematics, 50));
}

}  // namespace objik::exp
