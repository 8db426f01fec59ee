// ScenarioResult, the scenario lookup and RunScenario (scenario.h).
#include "objik/exp/scenario.h"

#include <filesystem>
#include <limits>

namespace objik::exp {

void ScenarioResult::Set(const std::string& key, double value) {
  for (auto& [existing, old] : measurements) {
    if (existing == key) {
      old = value;
      return;
    }
  }
  measurements.emplace_back(key, value);
}

double ScenarioResult::Get(const std::string& key) const {
  for (const auto& [existing, value] : measurements) {
    if (existing == key) return value;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

void ScenarioResult::Require(bool ok, const std::string& what) {
  if (ok) return;
  pass = false;
  if (!note.empty()) note += "; ";
  note += what;
}

const Scenario* FindScenario(const std::string& name) {
  for (const Scenario& scenario : DemoScenarios()) {
    if (scenario.name == name) return &scenario;
  }
  return nullptr;
}

ScenarioResult RunScenario(const Scenario& scenario,
                           const std::string& source_dir,
                           const std::function<void(sim::Stepper*)>& on_step) {
  namespace fs = std::filesystem;
  const std::string scene = (fs::path(source_dir) / scenario.scene).string();
  const std::string script = (fs::path(source_dir) / scenario.script).string();
  std::unique_ptr<sim::World> world = LoadScenarioWorld(scene);
  ScenarioRunner runner(world.get(), ReadScriptFile(script));
  ScenarioResult result;
  result.name = scenario.name;
  result.pass = true;
  sim::World* w = world.get();
  if (on_step) runner.SetAfterStep([&on_step, w] { on_step(&w->stepper()); });
  scenario.check(&runner, &result);
  // whatever the check left of the script still runs
  runner.RunUntil(runner.script().end_s);
  result.sim_s = runner.time();
  result.Require(!runner.unstable(),
                 "the simulation diverged (MuJoCo reset it)");
  return result;
}

}  // namespace objik::exp
