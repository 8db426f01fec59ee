// `objik run demo` (CONTRACT.md): every demo scenario once; demo.csv has one
// row per scenario, the summary NAME_pass plus each scenario's
// measurements (NAME_KEY) and pass_fraction.
#include <memory>

#include "objik/exp/experiment.h"
#include "objik/exp/scenario.h"

namespace objik::exp {
namespace {

class DemoExperiment final : public Experiment {
 public:
  std::string Name() const override { return "demo"; }
  int DefaultTrials() const override { return 1; }

  // --scene is ignored: each scenario has its own scene (scenes/demo/).
  void Run(const RunConfig& config, ResultSink* sink) const override {
    (void)config;
    CsvTable* table =
        sink->AddTable({"scenario", "pass", "sim_s", "grabbed", "palm_err_mm",
                        "drift_mm_max", "self_contacts_max", "note"});
    const std::vector<Scenario>& scenarios = DemoScenarios();
    int passed = 0;
    for (size_t i = 0; i < scenarios.size(); ++i) {
      const ScenarioResult result = RunScenario(
          scenarios[i], OBJIK_SOURCE_DIR,
          [sink](sim::Stepper* s) { sink->AddTiming(s->timing()); });
      passed += result.pass ? 1 : 0;
      // the two-hand scenario reports its right hand in the common columns,
      // the re-grip its first grip, the hand-over the giver's, the button
      // its fingertip (tip_err_mm) as the contact error
      auto get = [&result](const std::string& key) {
        for (const std::string& name :
             {key, "right_" + key, "first_" + key, "giver_" + key,
              key == "palm_err_mm" ? "tip_err_mm" : key}) {
          const double value = result.Get(name);
          if (value == value) return value;
        }
        return result.Get(key);
      };
      table->AddRow({result.name, result.pass ? 1 : 0, result.sim_s,
                     get("grabbed"), get("palm_err_mm"), get("drift_mm_max"),
                     result.Get("self_contacts_max"), result.note});
      sink->SetMetric(result.name + "_pass", result.pass ? 1 : 0);
      for (const auto& [key, value] : result.measurements) {
        sink->SetMetric(result.name + "_" + key, value);
      }
      sink->ReportProgress(static_cast<int64_t>(i + 1),
                           static_cast<int64_t>(scenarios.size()));
    }
    sink->SetMetric("pass_fraction",
                    scenarios.empty()
                        ? 0.0
                        : static_cast<double>(passed) /
                              static_cast<double>(scenarios.size()));
  }
};

}  // namespace

std::unique_ptr<Experiment> MakeDemoExperiment() {
  return std::make_unique<DemoExperiment>();
}

}  // namespace objik::exp
