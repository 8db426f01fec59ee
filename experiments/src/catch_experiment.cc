// `objik run catch` (issue 6 §5, CONTRACT.md "catch"): seeded throws from
// 2-5 m at the catcher (catch_trial.h), in dynamic mode unless --mode says
// otherwise. catch.csv has one row per throw; catch_paths.csv the actual
// and the 300-ms-predicted paths of the first throws; the summary the
// CONTRACT.md catch metrics plus a few diagnostics.
#include "catch_experiment.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <stdexcept>

#include "catch_trial.h"
#include "commands.h"
#include "objik/exp/metrics.h"
#include "objik/sim/errors.h"

namespace objik::exp {
namespace {

// Throws whose paths go into catch_paths.csv.
constexpr int kPathThrows = 4;
// Default trials: about a minute on 2 cores in dynamic mode.
constexpr int kDefaultThrows = 40;

ik::IkMethod MethodOf(const std::string& method) {
  if (method == "ccd") return ik::IkMethod::kCcd;
  if (method == "fabrik") return ik::IkMethod::kFabrik;
  if (method == "dls") return ik::IkMethod::kDls;
  return ik::IkMethod::kAnalytic;
}

// The catcher's options for a run.
CatcherOptions CatcherFor(const RunConfig& config, sim::World* world) {
  CatcherOptions o;
  o.observer.noise_mm = config.obs_noise_mm;
  o.observer.rate_hz = config.obs_rate_hz;
  o.observer.latency_ms = config.latency_ms;
  o.sigma_m = 1e-3 * config.obs_noise_mm;
  o.fit_drag = config.air_drag;
  // dynamic mode: the joint drive feeds the target's velocity and
  // acceleration forward (joint_controls.h), so the arm follows a moving
  // target with under a step of lag and the proxy needs no lead
  (void)world;
  o.lead_s = 0;
  return o;
}

double Flag(bool b) { return b ? 1.0 : 0.0; }

void AddRow(const CatchTrialResult& r, CsvTable* table) {
  table->AddRow({static_cast<int64_t>(r.thrown.index),
                 r.object,
                 Flag(r.thrown.catchable),
                 r.thrown.flight_s,
                 r.speed_mps,
                 1e3 * r.thrown.clearance_m,
                 Flag(r.attempted),
                 Flag(r.aborted),
                 Flag(r.closed),
                 Flag(r.caught),
                 Flag(r.held),
                 r.thrown.catchable ? Flag(r.held) : NAN,
                 r.reaction_ms,
                 r.catch_after_s,
                 r.grab_s,
                 static_cast<int64_t>(r.arm),
                 static_cast<int64_t>(r.primitive),
                 r.margin_mm,
                 r.approach_cos,
                 r.palm_err_mm,
                 r.rel_speed_mps,
                 r.rel_speed_contact_mps,
                 r.deflection_mm,
                 r.proxy_err_mm,
                 r.axis_err_deg,
                 r.saturated_ms,
                 r.touch_before_ms,
                 r.touched,
                 r.hold_err_mm_max,
                 r.caught ? Flag(r.hold_arm_reached) : NAN,
                 r.pred_err_300ms_mm,
                 r.pred_bound_300ms_mm,
                 r.end_phase,
                 r.refused_by});
}

void AddPathRows(const CatchTrialResult& r, CsvTable* table) {
  if (r.path.empty()) return;
  const double t0 = r.path.front()[0];
  for (const auto& s : r.path) {
    const ik::Vec3 actual(s[1], s[2], s[3]);
    const ik::Vec3 p = r.has_fit300 ? r.fit300.PositionAt(s[0]) : ik::Vec3(NAN);
    table->AddRow({static_cast<int64_t>(r.thrown.index), s[0] - t0, actual.x,
                   actual.z, p.x, p.z, 1e3 * glm::length(p - actual)});
  }
}

// The CONTRACT.md metrics and the diagnostics over every throw.
void SetMetrics(const std::vector<CatchTrialResult>& rs, ResultSink* sink) {
  int catchable = 0, success = 0, uncatchable = 0, false_attempts = 0;
  int attempted = 0, caught = 0;
  std::map<std::string, int> refused;  // catchable throws, by reason
  std::vector<double> palm, pred, bound, reaction, rel, saturated;
  for (const CatchTrialResult& r : rs) {
    if (r.thrown.catchable) {
      ++catchable;
      if (!r.attempted) ++refused[r.refused_by];
      success += r.held ? 1 : 0;
      attempted += r.attempted ? 1 : 0;
      caught += r.caught ? 1 : 0;
      pred.push_back(r.pred_err_300ms_mm);
      bound.push_back(r.pred_bound_300ms_mm);
    } else {
      ++uncatchable;
      false_attempts += r.attempted ? 1 : 0;
    }
    if (r.closed) palm.push_back(r.palm_err_mm);
    if (r.closed) rel.push_back(r.rel_speed_contact_mps);  // the judged one
    if (r.attempted) reaction.push_back(r.reaction_ms);
    if (std::isfinite(r.saturated_ms)) saturated.push_back(r.saturated_ms);
  }
  auto ratio = [](int a, int b) {
    return b > 0 ? static_cast<double>(a) / b : NAN;
  };
  sink->SetMetric("throws", static_cast<double>(rs.size()));
  sink->SetMetric("catchable", catchable);
  sink->SetMetric("success_rate", ratio(success, catchable));
  sink->SetMetric("false_attempt_rate", ratio(false_attempts, uncatchable));
  sink->SetMetric("intercept_err_mm_p95", Percentile(palm, 95));
  sink->SetMetric("prediction_err_mm_p95_at_300ms", Percentile(pred, 95));
  sink->SetMetric("reaction_ms_p50", Percentile(reaction, 50));
  // the least-squares bound the prediction error is measured against
  // (issue 6 §3: within 1.2x), p95 over the same throws
  sink->SetMetric("prediction_bound_mm_p95_at_300ms", Percentile(bound, 95));
  // diagnostics (of catchable throws unless said)
  sink->SetMetric("attempt_fraction", ratio(attempted, catchable));
  sink->SetMetric("caught_fraction", ratio(caught, catchable));
  // why catchable throws were refused (CatchRefusalName), as fractions
  for (CatchRefusal why : {CatchRefusal::kUnseen, CatchRefusal::kTime,
                           CatchRefusal::kReach, CatchRefusal::kGrip,
                           CatchRefusal::kApproach, CatchRefusal::kUncertain}) {
    const std::string name = CatchRefusalName(why);
    sink->SetMetric("refused_" + name + "_fraction",
                    ratio(refused[name], catchable));
  }
  sink->SetMetric("intercept_err_mm_p50", Percentile(palm, 50));
  sink->SetMetric("rel_speed_mps_p95", Percentile(rel, 95));
  // dynamic mode: the catching arm's motors at their torque limit during
  // the GRAB, over the attempts
  if (!saturated.empty()) {
    sink->SetMetric("saturated_ms_p50", Percentile(saturated, 50));
  }
}

void AddPlots(ResultSink* sink) {
  sink->AddPlot({"heights",
                 "object height: actual vs predicted after 300 ms",
                 "paths",
                 "t_s",
                 {"actual_z_m", "predicted_z_m"},
                 PlotKind::kPoints});
  sink->AddPlot({"prediction_error",
                 "prediction error after 300 ms [mm]",
                 "paths",
                 "t_s",
                 {"pred_err_mm"},
                 PlotKind::kPoints});
  sink->AddPlot({"success_vs_flight",
                 "success (catchable throws) vs flight",
                 "",
                 "flight_s",
                 {"success"},
                 PlotKind::kPoints});
  sink->AddPlot({"intercept_error",
                 "palm vs contact at the closing [mm]",
                 "",
                 "",
                 {"palm_err_mm"},
                 PlotKind::kCdf});
}

class CatchExperiment final : public Experiment {
 public:
  std::string Name() const override { return "catch"; }
  int DefaultTrials() const override { return kDefaultThrows; }

  // --scene: the default (table) scene has no throws; catch.xml is used.
  void Run(const RunConfig& given, ResultSink* sink) const override {
    RunConfig config = given;
    if (!config.mode_given) config.mode = "dynamic";
    if (config.scene == DefaultScenePath()) {
      config.scene = std::string(OBJIK_SOURCE_DIR) + "/scenes/catch.xml";
      sink->SetConfig("scene", "scenes/catch.xml");
    }
    sink->SetConfig("mode", config.mode);
    sink->SetConfig("obs_noise_mm", config.obs_noise_mm);
    sink->SetConfig("obs_rate_hz", config.obs_rate_hz);
    sink->SetConfig("latency_ms", config.latency_ms);
    std::unique_ptr<sim::World> world = config.LoadWorld();
    const CatcherOptions options = CatcherFor(config, world.get());
    sink->SetConfig("lead_ms", 1e3 * options.lead_s);
    CatchTrials trials(world.get(), sim::ThrowOptions{},
                       static_cast<uint64_t>(config.seed), options,
                       MethodOf(config.method));
    CsvTable* table = sink->AddTable({"throw",
                                      "object",
                                      "catchable",
                                      "flight_s",
                                      "speed_mps",
                                      "clearance_mm",
                                      "attempted",
                                      "aborted",
                                      "closed",
                                      "caught",
                                      "held",
                                      "success",
                                      "reaction_ms",
                                      "catch_after_s",
                                      "grab_s",
                                      "arm",
                                      "primitive",
                                      "margin_mm",
                                      "approach_cos",
                                      "palm_err_mm",
                                      "rel_speed_mps",
                                      "rel_speed_contact_mps",
                                      "deflection_mm",
                                      "proxy_err_mm",
                                      "axis_err_deg",
                                      "saturated_ms",
                                      "touch_before_ms",
                                      "touched",
                                      "hold_err_mm_max",
                                      "hold_arm_reached",
                                      "pred_err_300ms_mm",
                                      "pred_bound_300ms_mm",
                                      "end_phase",
                                      "refused_by"});
    CsvTable* paths =
        sink->AddTable({"throw", "t_s", "actual_x_m", "actual_z_m",
                        "predicted_x_m", "predicted_z_m", "pred_err_mm"},
                       "paths");
    std::vector<CatchTrialResult> results;
    for (int i = 0; i < config.trials; ++i) {
      results.push_back(
          trials.RunNext([sink](sim::Stepper* s) { sink->Step(s); }));
      AddRow(results.back(), table);
      if (i < kPathThrows) AddPathRows(results.back(), paths);
      sink->ReportProgress(i + 1, config.trials);
    }
    SetMetrics(results, sink);
    AddPlots(sink);
  }
};

}  // namespace

std::unique_ptr<Experiment> MakeCatchExperiment() {
  return std::make_unique<CatchExperiment>();
}

}  // namespace objik::exp
